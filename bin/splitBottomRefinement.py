#!/usr/bin/python3
"""The continuum cell of a DEM run at several cell sizes: does W converge?

For one coarse-grained DEM run (cg.h5), the continuum cell of
splitBottomComparison.py (granularFoam pseudo time; valid at any Omega) with
the given coefficient dictionary, local and/or nonlocal (A: --nonlocal-A or
the dictionary's nonlocalA), at each cell size; the erf fit per height over
the run's analysis region (demCore bandfit). Writes in DIR
  refinement.csv        model,cellSize,z,W,R_c   (the erf fit per height)
  refinementChange.csv  model,coarse,fine,maxRelChangeW,zAtMax,maxAbsChangeRc_d,heights
(the finer mesh's W and R_c interpolated linearly in z onto the DEM run's
fitted heights inside both meshes' ranges) and prints, per halving, the
largest relative change of W and the wall time of each run.

Usage:
  splitBottomRefinement.py CG.h5 --coefficients FILE --out DIR
      [--cell-sizes 0.002 0.001 0.0005] [--models nonlocal local]
      [--nonlocal-A A] [--xi-max XI] [--creep off|on]
"""
import argparse
import csv
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from splitBottomComparison import band, continuum_band, dem_run, demcore_exe, run  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("cg")
    ap.add_argument("--coefficients", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--cell-sizes", type=float, nargs="+", default=[0.002, 0.001, 0.0005])
    ap.add_argument("--models", nargs="+", choices=("local", "nonlocal"), default=["nonlocal"])
    ap.add_argument("--nonlocal-A", type=float, default=None)
    ap.add_argument("--xi-max", type=float, default=None)
    ap.add_argument("--creep", choices=("off", "on"), default="off")
    ap.add_argument("--solver", choices=("transient", "steady"), default="transient")
    args = ap.parse_args()
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    dem = dem_run(args.cg)
    d = dem["d"]
    dem_bf = os.path.join(out, "dem_bandfit.csv")
    run([demcore_exe(), "bandfit", args.cg, "-o", dem_bf], os.path.join(out, "log.bandfit.dem"))
    zd = band(dem_bf)[0]
    fits, rows, changes = {}, [], []
    for model in args.models:
        nl = None if model == "local" else {"A": args.nonlocal_A, "xiMax": args.xi_max}
        for dx in args.cell_sizes:
            work = os.path.join(out, "%s_%g" % (model, dx))
            _, bf, wall = continuum_band(dem, work, args.coefficients, args.creep == "on",
                                         dx, nl, args.solver == "steady")
            fits[model, dx] = band(bf)
            z, rc, w = fits[model, dx]
            rows += [(model, dx, a, b, c) for a, b, c in zip(z, w, rc)]
            print("splitBottomRefinement: %s, %g mm: %d heights, %.0f s wall"
                  % (model, dx*1e3, len(z), wall), flush=True)
        for a, b in zip(args.cell_sizes, args.cell_sizes[1:]):
            (za, rca, wa), (zb, rcb, wb) = fits[model, a], fits[model, b]
            keep = zd[(zd >= max(za.min(), zb.min())) & (zd <= min(za.max(), zb.max()))]
            rel = np.abs(np.interp(keep, zb, wb) - np.interp(keep, za, wa))/np.interp(keep, za, wa)
            drc = np.abs(np.interp(keep, zb, rcb) - np.interp(keep, za, rca))/d
            k = int(np.argmax(rel))
            changes.append((model, a, b, rel[k], keep[k], drc.max(), len(keep)))
            print("splitBottomRefinement: %s %g -> %g mm: max |dW|/W %.1f %% (z = %.1f mm), "
                  "max |dR_c| %.2f d over %d heights"
                  % (model, a*1e3, b*1e3, 100*rel[k], keep[k]*1e3, drc.max(), len(keep)))
    with open(os.path.join(out, "refinement.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["model", "cellSize", "z", "W", "R_c"])
        w.writerows([[m, "%g" % dx, "%.9g" % z, "%.9g" % ww, "%.9g" % rc]
                     for m, dx, z, ww, rc in rows])
    with open(os.path.join(out, "refinementChange.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["model", "coarse", "fine", "maxRelChangeW", "zAtMax",
                    "maxAbsChangeRc_d", "heights"])
        w.writerows([[m, "%g" % a, "%g" % b, "%.6g" % r, "%.6g" % z, "%.4g" % c, n]
                     for m, a, b, r, z, c, n in changes])
    print("splitBottomRefinement: wrote refinement.csv, refinementChange.csv in %s" % out)


if __name__ == "__main__":
    main()
