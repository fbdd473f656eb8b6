#!/usr/bin/python3
"""The bed's slip in a continuum column collapse (a tutorials/columnCollapse
case as bin/transferComparison sets it up), measured as
bin/demCollapseRheology.py measures the DEM's, so that the two compare:

    bin/collapseBedSlip.py CASE [--t-start 0.06] [--t-end 0.4] [--u-min 0.05]

Per written time in [t-start, t-end] and per column of cells (x at least
2 d from the back and the end wall, d the granular phase's diameter), whose
highest cell with alpha > 0.3 moves faster than --u-min [m/s] along x: the
first cell row's u_x (its centre DX/2 above the bed, as the DEM's first
layer of free grains lies d/2 above the bed's top) over that surface cell's
u_x. Prints the median over columns and times (the DEM's statistic) and
writes CASE/bedSlip.csv (time, x, ratio). With a no-slip bed the ratio is
the shear of the first half cell; with partialSlip (transferComparison
--bed-slip-length) the bed itself moves.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tutorials", "tools"))
import foamFields  # noqa: E402


def column_ratios(U, alpha, nx, ny, dx, lx, d, u_min, nu_surface=0.3):
    """(x, u_first/u_surface) of each moving column of one time's fields
    (cells numbered x fastest, as blockMesh numbers one block)."""
    ux = U[:, 0].reshape(ny, nx)
    a = alpha.reshape(ny, nx)
    out = []
    for i in range(nx):
        x = (i + 0.5)*dx
        if not (2*d <= x <= lx - 2*d):
            continue
        rows = np.nonzero(a[:, i] > nu_surface)[0]
        if rows.size == 0 or rows[-1] < 2:
            continue
        u_s = ux[rows[-1], i]
        if abs(u_s) < u_min:
            continue
        out.append((x, ux[0, i]/u_s))
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case")
    ap.add_argument("--t-start", type=float, default=0.06)
    ap.add_argument("--t-end", type=float, default=0.4)
    ap.add_argument("--u-min", type=float, default=0.05)
    args = ap.parse_args(argv)
    g = foamFields.read_geometry(args.case)
    for key in ("NX", "NY", "DX", "LX"):
        if key not in g:
            raise SystemExit("collapseBedSlip: %s/system/geometry has no %s" % (args.case, key))
    nx, ny, dx = int(g["NX"]), int(g["NY"]), g["DX"]
    d = foamFields.read_dict_scalar(os.path.join(args.case, "constant", "transportProperties"), "d")
    rows = []
    for t in foamFields.time_directories(args.case):
        if not args.t_start - 1e-9 <= float(t) <= args.t_end + 1e-9:
            continue
        U = foamFields.read_field(args.case, t, "U", nx*ny)
        alpha = foamFields.read_field(args.case, t, "alpha.granular", nx*ny)
        rows += [(float(t), x, r) for x, r in column_ratios(U, alpha, nx, ny, dx, g["LX"], d,
                                                             args.u_min)]
    if not rows:
        raise SystemExit("collapseBedSlip: %s: no moving column in %g-%g s" % (
            args.case, args.t_start, args.t_end))
    with open(os.path.join(args.case, "bedSlip.csv"), "w") as f:
        f.write("time,x,ratio\n")
        for r in rows:
            f.write("%.6g,%.6g,%.6g\n" % r)
    ratios = np.array([r[2] for r in rows])
    print("collapseBedSlip: %s: u_first/u_surface median %.3f (quartiles %.3f, %.3f) over %d "
          "columns x times, %g-%g s" % (args.case, float(np.median(ratios)),
                                        float(np.percentile(ratios, 25)),
                                        float(np.percentile(ratios, 75)), len(rows),
                                        args.t_start, args.t_end))


if __name__ == "__main__":
    main()
