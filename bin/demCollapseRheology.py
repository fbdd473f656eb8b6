#!/usr/bin/python3
"""The local rheology of the DEM column collapse: does the collapse's DEM
obey the friction law that the split-bottom cell calibrated? A coarse-graining
(CG) of the collapse slab on a Cartesian (x, z) grid, ensemble-averaged over
realisations (transferComparison --dem-seeds) at each snapshot time, gives
mu = tau/p, I, p* and pg* per grid node; the law's mu at the same (I, p*,
pg*) for each coefficient dictionary is then set beside the DEM's, binned in
pg* (the small-pressure correction f_g) and in I.

    bin/demCollapseRheology.py RUN [RUN ...] [--t-start 0.06] [--t-end 0.4]
        [--coefficients NAME=FILE ...] [--width W] [--out DIR]

RUN: demCore run folders of the same collapse configuration with other seeds
(their snapshots at the same times). Outputs in --out (default
RUN1/../rheology): bins.csv (pgStarLo,pgStarHi,samples,I,muDem,muDemSem,
mu_<NAME>...: means over the samples of each pg* bin; muDemSem the standard
error of the mean over the snapshot times, which are independent draws of
the ensemble's noise), binsI.csv (the same binned in I), summary.csv
(quantity,value: samples, snapshots, realisations, and per dictionary
meanRatio_<NAME> = mean of mu_DEM/mu_law over the samples and
surfaceRatio_<NAME>, the same over pg* < 3, flowingRatio_<NAME> over
I >= FLOWING_I = 0.01; the bed: basalSlipRatio,
basalFriction, basalFraction, basalLaw_<NAME> (basal_columns);
diluteFlowingFraction), rheology.png.

The CG (the definitions of demCore cg, Cartesian): a 2-D Gaussian kernel
phi(x, z) of width w (default the mean diameter d: a transient flow has no
time window to average over, and at w = d/2 the noise of |s| doubled the
DEM's mu), cut at 3 w and renormalised
to unit mass, averaged over the periodic depth W (1/W). Density rho = sum
m phi / W over the free particles; momentum j = sum m v phi / W; velocity
V = j/rho; kinetic stress sum m v v phi / W - rho V V; contact stress sum
f_c (x) b_c integral_0^1 phi(x_i - (1 - s) b_c) ds / W over every contact
(3-point Gauss-Legendre on the branch b_c = x_i - x_j, or x_i - the contact
point for a wall; f_c the force on i): compressive positive. The ensemble:
rho, j, sum m v v phi and the contact stress are averaged over the
realisations at each time BEFORE V, the kinetic stress and the gradients
are formed, so V is the ensemble's mean flow and the kinetic stress holds
the fluctuations about it. p = tr(sigma)/3, s the deviator, and
mu = tau/p with tau = -(s:D')/sqrt(2 D':D'), the part of s coaxial with the
strain rate (compressive positive, a viscous deviator is s = -2 eta D',
for which tau = sqrt(s:s/2) = eta sqrt(2 D':D'): the shear stress that the
continuum's law sets, and linear in s, so the ensemble's noise does not
bias it up as it does |s|); the paper's shear rate gammaDot = sqrt(D':D'/2)
(D' the deviator of sym(grad V), central differences on the grid; half the
engineering rate in simple shear); I = gammaDot d/sqrt(p/rho_p), p* =
p d/k, pg* = p/(rho_p d g) (physics.md). A node is a sample where the
ensemble's solid fraction rho/rho_p exceeds --min-fraction (0.4: the dense
material the law describes), I lies in [1e-3, 1], and it lies 2 w from the
back and end walls and 1.5 d above the bed's highest fixed sphere.
CHOICE: the coaxial tau, not the physics note's sqrt(s:s/2) (the split-
bottom's steady shear, where they agree): in the collapse the static
anisotropy of the heap and the extension along x give s parts that no
strain rate of the law's kind goes with; both are reported (muDemFullMean
in summary.csv, the mean of sqrt(s:s/2)/p) with the coaxiality, the mean
of -(s:D')/(|s| |D'|) over the samples (1 when coaxial).
"""
import argparse
import csv
import math
import os
import sys

import h5py
import numpy as np

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "tutorials", "tools"))
sys.path.insert(0, os.path.join(TOP, "bin"))
import paperRheology  # noqa: E402
from demCollapse import parameter  # noqa: E402

GAUSS_S = (0.5 - 0.5*math.sqrt(0.6), 0.5, 0.5 + 0.5*math.sqrt(0.6))
GAUSS_W = (5.0/18.0, 8.0/18.0, 5.0/18.0)
# I from which the ensemble's strain rate stands clear of its noise: below,
# the grains' fluctuations in D' (uncorrelated with s) lower the coaxial
# tau and raise |D'|, so mu_DEM there is biased low (flowingRatio_<NAME>)
FLOWING_I = 0.01


class Grid:
    """Nodes x0 + i h, z0 + k h (i < nx, k < nz)."""

    def __init__(self, x0, z0, h, nx, nz):
        self.x0, self.z0, self.h, self.nx, self.nz = x0, z0, h, nx, nz
        self.x = x0 + h*np.arange(nx)
        self.z = z0 + h*np.arange(nz)


def deposit(grid, points, values, w, cutoff=3.0):
    """sum_n values_n phi(node - points_n) on the grid: points (n, 2) as
    (x, z), values (n, k); phi the 2-D Gaussian of width w cut at cutoff w
    and renormalised to unit mass. Returns (nx, nz, k)."""
    out = np.zeros((grid.nx, grid.nz, values.shape[1]))
    m = int(math.ceil(cutoff*w/grid.h))
    norm = 1.0/(2*math.pi*w*w*(1.0 - math.exp(-0.5*cutoff*cutoff)))
    ix0 = np.rint((points[:, 0] - grid.x0)/grid.h).astype(int)
    iz0 = np.rint((points[:, 1] - grid.z0)/grid.h).astype(int)
    for ox in range(-m, m + 1):
        ix = ix0 + ox
        for oz in range(-m, m + 1):
            iz = iz0 + oz
            r2 = ((grid.x0 + ix*grid.h - points[:, 0])**2
                  + (grid.z0 + iz*grid.h - points[:, 1])**2)
            ok = ((ix >= 0) & (ix < grid.nx) & (iz >= 0) & (iz < grid.nz)
                  & (r2 <= (cutoff*w)**2))
            if ok.any():
                wt = norm*np.exp(-0.5*r2[ok]/(w*w))
                np.add.at(out, (ix[ok], iz[ok]), wt[:, None]*values[ok])
    return out


def snapshot_fields(grid, x, v, m, free, ci, force, branch, w, W):
    """The CG sums of one snapshot: rho, j (3), sum m v v phi (9), contact
    stress (9), each / W (per unit volume)."""
    xz = np.stack([x[free, 0], x[free, 2]], axis=1)
    mv = m[free, None]*v[free]
    vals = np.concatenate([m[free, None], mv,
                           (mv[:, :, None]*v[free][:, None, :]).reshape(-1, 9)],
                          axis=1)
    kin = deposit(grid, xz, vals, w)/W
    fb = (force[:, :, None]*branch[:, None, :]).reshape(-1, 9)
    contact = np.zeros((grid.nx, grid.nz, 9))
    xi = x[ci]
    for s, gw in zip(GAUSS_S, GAUSS_W):
        pts = xi - (1.0 - s)*branch
        contact += gw*deposit(grid, np.stack([pts[:, 0], pts[:, 2]], axis=1),
                              fb, w)
    return kin[..., 0], kin[..., 1:4], kin[..., 4:13], contact/W


def read_coefficients(path):
    """A granularCoefficients dictionary as paperRheology's dict (every key
    of the law; a missing one is an error that names the file and key)."""
    return paperRheology.read_coefficients(path, "demCollapseRheology")


def load_runs(runs, t_start, t_end):
    """Per run: the material, and the snapshots in [t_start, t_end]."""
    out = []
    for run in runs:
        path = run if run.endswith(".h5") else os.path.join(run,
                                                            "snapshots.h5")
        f = h5py.File(path, "r")
        if parameter(f, "geometry.type") != "collapse":
            raise SystemExit("demCollapseRheology: %s: not a collapse run"
                             % path)
        names = [n for n in sorted(f["snapshots"].keys())
                 if t_start - 1e-9 <= f["snapshots"][n].attrs["time"]
                 <= t_end + 1e-9]
        out.append((path, f, names))
    times = [[round(float(f["snapshots"][n].attrs["time"]), 6) for n in names]
             for _, f, names in out]
    if not times[0] or any(t != times[0] for t in times):
        raise SystemExit("demCollapseRheology: the runs' snapshots in [%g, %g]"
                         " s differ in number or time (%s): give runs of the "
                         "same configuration" % (t_start, t_end, ", ".join(
                             "%d" % len(t) for t in times)))
    return out, times[0]


def ensemble_samples(runs, times, w_arg, min_fraction, i_range=(1e-3, 1.0)):
    """Every sample node of every snapshot time: arrays of mu, I, pStar,
    pgStar, the coaxiality, the time index, and the material."""
    f0 = runs[0][1]
    d, rho_p, k_n, g, W, LX = (float(parameter(f0, key)) for key in (
        "particles.meanDiameter", "particles.density",
        "contact.normalStiffness", "physics.gravity", "geometry.slabDepth",
        "geometry.slabLength"))
    kind = f0["particles/kind"][()]
    radius = f0["particles/radius"][()]
    w = w_arg or d
    free = kind == 0
    x_first = f0["snapshots"][runs[0][2][0]]["position"][()]
    bed_top = float(np.max(x_first[~free, 2] + radius[~free]))
    top = float(np.max(x_first[free, 2] + radius[free])) + 2*d
    h = 0.5*w
    grid = Grid(0.0, bed_top - 2*d, h, int(LX/h) + 1,
                int((top - bed_top + 2*d)/h) + 1)
    basal = {k: [] for k in ("slip", "friction", "I", "pStar", "pgStar",
                             "fraction", "dilute")}
    samples = {k: [] for k in ("mu", "muFull", "I", "pStar", "pgStar", "coaxial",
                               "time", "x", "z")}
    # per run, read once: the free particles and the masses
    per_run = [(f, names, f["particles/kind"][()] == 0,
                f["particles/mass"][()]) for _, f, names in runs]
    for it, _ in enumerate(times):
        acc = None
        for f, names, free_r, m in per_run:
            s = f["snapshots"][names[it]]
            fields = snapshot_fields(
                grid, s["position"][()], s["velocity"][()], m, free_r,
                s["contact_i"][()], s["contact_force"][()],
                s["contact_branch"][()], w, W)
            acc = fields if acc is None else tuple(
                a + b for a, b in zip(acc, fields))
        rho, j, mvv, contact = (a/len(runs) for a in acc)
        with np.errstate(invalid="ignore", divide="ignore"):
            V = j/rho[..., None]
            V[~np.isfinite(V)] = 0.0
        kin = mvv.reshape(grid.nx, grid.nz, 3, 3) - rho[..., None, None]*(
            V[..., :, None]*V[..., None, :])
        sigma = kin + contact.reshape(grid.nx, grid.nz, 3, 3)
        sigma = 0.5*(sigma + np.swapaxes(sigma, -1, -2))
        p = np.trace(sigma, axis1=-2, axis2=-1)/3.0
        dev = sigma - p[..., None, None]*np.eye(3)
        # grad V in the (x, z) plane: central differences (y: periodic, 0)
        G = np.zeros((grid.nx, grid.nz, 3, 3))
        G[1:-1, :, :, 0] = (V[2:] - V[:-2])/(2*h)
        G[:, 1:-1, :, 2] = (V[:, 2:] - V[:, :-2])/(2*h)
        D = 0.5*(G + np.swapaxes(G, -1, -2))
        D -= (np.trace(D, axis1=-2, axis2=-1)/3.0)[..., None, None]*np.eye(3)
        gdot = np.sqrt(0.5*np.einsum("...ij,...ij", D, D))
        tau = np.sqrt(0.5*np.einsum("...ij,...ij", dev, dev))
        sD = np.einsum("...ij,...ij", dev, D)
        with np.errstate(invalid="ignore", divide="ignore"):
            I = gdot*d/np.sqrt(p/rho_p)
            # compressive positive: a viscous deviator is s = -2 eta D'
            coax = -sD/np.sqrt(np.einsum("...ij,...ij", dev, dev)
                               * np.einsum("...ij,...ij", D, D))
            tau_coax = -sD/np.sqrt(2.0*np.einsum("...ij,...ij", D, D))
        X, Z = np.meshgrid(grid.x, grid.z, indexing="ij")
        basal_columns(basal, grid, rho/rho_p, V, sigma, I, p, X, bed_top, d,
                      w, LX, rho_p, g, k_n)
        ok = ((rho/rho_p > min_fraction) & (p > 0) & np.isfinite(I)
              & (I >= i_range[0]) & (I <= i_range[1])
              & (X >= 2*w) & (X <= LX - 2*w) & (Z >= bed_top + 1.5*d))
        ok[0, :] = ok[-1, :] = False
        ok[:, 0] = ok[:, -1] = False
        samples["mu"].append((tau_coax/p)[ok])
        samples["muFull"].append((tau/p)[ok])
        samples["I"].append(I[ok])
        samples["pStar"].append((p*d/k_n)[ok])
        samples["pgStar"].append((p/(rho_p*d*g))[ok])
        samples["coaxial"].append(coax[ok])
        samples["time"].append(np.full(int(ok.sum()), it))
        samples["x"].append(X[ok])
        samples["z"].append(Z[ok])
    material = dict(d=d, rho_p=rho_p, k=k_n, g=g, W=W, w=w, h=h,
                    bed_top=bed_top)
    material["basal"] = {k: np.array(v) for k, v in basal.items()}
    return {k: np.concatenate(v) for k, v in samples.items()}, material


def basal_columns(basal, grid, nu, V, sigma, I, p, X, bed_top, d, w, LX,
                  rho_p, g, k_n, u_min=0.05, nu_surface=0.3):
    """The bed under the flow, per grid column (x 2 w from the walls) whose
    material moves: the node row nearest bed_top + d/2 (the first layer of
    free spheres; V is the free spheres' velocity, the bed's fixed ones
    carry no momentum or mass in rho) against the column's highest node
    with solid fraction above nu_surface, moving faster than u_min [m/s]
    along x. Appends the slip ratio u_bed/u_surface, the basal friction
    |sigma_xz|/sigma_zz, I, p*, pg* and the solid fraction there; 'dilute':
    per snapshot, the share of the moving material's mass (|V_x| > u_min)
    at a solid fraction below 0.4, the part that the law's samples leave
    out."""
    kb = int(round((bed_top + 0.5*d - grid.z0)/grid.h))
    moving = np.abs(V[..., 0]) > u_min
    mass = nu*moving
    total = float(mass.sum())
    if total > 0:
        basal["dilute"].append(float((mass*(nu < 0.4)).sum())/total)
    for i in range(grid.nx):
        if not (2*w <= grid.x[i] <= LX - 2*w):
            continue
        above = np.nonzero(nu[i] > nu_surface)[0]
        if above.size == 0 or above[-1] < kb + 2:
            continue
        top = above[-1]
        u_s = V[i, top, 0]
        if abs(u_s) < u_min or sigma[i, kb, 2, 2] <= 0 or p[i, kb] <= 0:
            continue
        basal["slip"].append(V[i, kb, 0]/u_s)
        basal["friction"].append(abs(sigma[i, kb, 0, 2])/sigma[i, kb, 2, 2])
        basal["I"].append(I[i, kb])
        basal["pStar"].append(p[i, kb]*d/k_n)
        basal["pgStar"].append(p[i, kb]/(rho_p*d*g))
        basal["fraction"].append(nu[i, kb])


def law(samples, c):
    """The dry law's mu (every correction on, Bo = 0) at each sample."""
    return np.array([paperRheology.friction(I, ps, pg, 0.0, c=c)
                     for I, ps, pg in zip(samples["I"], samples["pStar"],
                                          samples["pgStar"])])


def binned(samples, key, edges, laws, n_times):
    """Rows per bin of samples[key]: lo, hi, samples, mean I, mean mu_DEM,
    its standard error over the snapshot times (the mean per time, then
    sd/sqrt(times with samples)), mean law mu per dictionary."""
    rows = []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (samples[key] >= lo) & (samples[key] < hi)
        n = int(sel.sum())
        if n < 10:
            continue
        at = [sel & (samples["time"] == t) for t in range(n_times)]
        per_time = [samples["mu"][a].mean() for a in at if a.any()]
        sem = (float(np.std(per_time, ddof=1))/math.sqrt(len(per_time))
               if len(per_time) > 1 else float("nan"))
        rows.append([lo, hi, n, float(samples["I"][sel].mean()),
                     float(samples["mu"][sel].mean()), sem]
                    + [float(v[sel].mean()) for v in laws])
    return rows


def write_rows(path, head, rows):
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for r in rows:
            f.write(",".join("%d" % v if isinstance(v, int) else "%.8g" % v
                             for v in r) + "\n")


def plot(path, rows_pg, rows_i, names, title):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("demCollapseRheology: no matplotlib: %s not drawn" % path)
        return
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, rows, label in ((axes[0], rows_pg, "pg* = p/(rho_p d g)"),
                            (axes[1], rows_i, "I")):
        xc = [math.sqrt(r[0]*r[1]) for r in rows]
        ax.errorbar(xc, [r[4] for r in rows], yerr=[r[5] for r in rows],
                    fmt="ko", label="DEM collapse (CG)")
        for k, (name, style) in enumerate(zip(names, ("C0s--", "C3^-.",
                                                      "C2v:", "C1d-"))):
            ax.plot(xc, [r[6 + k] for r in rows], style,
                    label="law, %s" % name)
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("mu = tau/p (bin mean)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--t-start", type=float, default=0.06)
    ap.add_argument("--t-end", type=float, default=0.4)
    ap.add_argument("--coefficients", action="append", default=None,
                    metavar="NAME=FILE")
    ap.add_argument("--width", type=float, default=None,
                    help="kernel width w [m] (default the mean diameter)")
    ap.add_argument("--min-fraction", type=float, default=0.4)
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    if not (args.t_end > args.t_start >= 0):
        raise SystemExit("demCollapseRheology: --t-start %g --t-end %g: need "
                         "0 <= start < end" % (args.t_start, args.t_end))
    coefficients = []
    for item in args.coefficients or ["appendix=" + os.path.join(
            TOP, "tutorials", "granularCoefficients")]:
        name, sep, path = item.partition("=")
        if not sep or not os.path.isfile(path):
            raise SystemExit("demCollapseRheology: --coefficients '%s': give "
                             "NAME=FILE with an existing file" % item)
        coefficients.append((name, read_coefficients(path)))
    runs, times = load_runs(args.runs, args.t_start, args.t_end)
    samples, mat = ensemble_samples(runs, times, args.width,
                                    args.min_fraction)
    if samples["mu"].size < 10:
        raise SystemExit("demCollapseRheology: %d samples: no dense flowing "
                         "material in the window" % samples["mu"].size)
    laws = [law(samples, c) for _, c in coefficients]
    names = [n for n, _ in coefficients]
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(
        args.runs[0].rstrip("/"))), "rheology")
    os.makedirs(out, exist_ok=True)
    head = ["lo", "hi", "samples", "I", "muDem", "muDemSem"] + [
        "mu_" + n for n in names]
    pg_edges = np.array([0.25, 0.5, 1, 2, 3, 5, 8, 12, 20, 40])
    i_edges = np.array([1e-3, 3e-3, 0.01, 0.03, 0.1, 0.3, 1.0])
    rows_pg = binned(samples, "pgStar", pg_edges, laws, len(times))
    rows_i = binned(samples, "I", i_edges, laws, len(times))
    write_rows(os.path.join(out, "bins.csv"),
               ["pgStarLo", "pgStarHi"] + head[2:], rows_pg)
    write_rows(os.path.join(out, "binsI.csv"), ["ILo", "IHi"] + head[2:],
               rows_i)
    summary = dict(samples=samples["mu"].size, snapshots=len(times),
                   realisations=len(runs), kernelWidth=mat["w"],
                   coaxialRatio=float(np.nanmean(samples["coaxial"])),
                   muDemMean=float(samples["mu"].mean()),
                   muDemFullMean=float(samples["muFull"].mean()))
    surface = samples["pgStar"] < 3.0
    flowing = samples["I"] >= FLOWING_I
    for name, mu_law in zip(names, laws):
        ratio = samples["mu"]/mu_law
        summary["meanRatio_" + name] = float(ratio.mean())
        summary["surfaceRatio_" + name] = (float(ratio[surface].mean())
                                           if surface.any() else float("nan"))
        summary["flowingRatio_" + name] = (float(ratio[flowing].mean())
                                           if flowing.any() else float("nan"))
    b = mat["basal"]
    summary["diluteFlowingFraction"] = (float(b["dilute"].mean())
                                        if b["dilute"].size else float("nan"))
    summary["basalColumns"] = b["slip"].size
    if b["slip"].size:
        summary["basalSlipRatio"] = float(np.median(b["slip"]))
        summary["basalFriction"] = float(np.median(b["friction"]))
        summary["basalFraction"] = float(np.median(b["fraction"]))
        finite = np.isfinite(b["I"]) & (b["I"] > 0)
        for name, c in coefficients:
            summary["basalLaw_" + name] = float(np.median(
                law(dict(I=b["I"][finite], pStar=b["pStar"][finite],
                         pgStar=b["pgStar"][finite]), c)))
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("quantity,value\n")
        for k, v in summary.items():
            f.write("%s,%.8g\n" % (k, v))
    plot(os.path.join(out, "rheology.png"), rows_pg, rows_i, names,
         "DEM collapse, %d realisations, t = %g-%g s: local mu against the "
         "law" % (len(runs), args.t_start, args.t_end))
    print("demCollapseRheology: %d samples (%d times x %d realisations), "
          "w = %.3g m, coaxiality %.3f" % (summary["samples"], len(times),
                                            len(runs), mat["w"],
                                            summary["coaxialRatio"]))
    print("  %-12s %7s %8s %8s %8s " % ("pg* bin", "n", "I", "mu DEM", "sem")
          + " ".join("%10s" % n for n in names))
    for r in rows_pg:
        print("  %5.2g-%-5.2g %7d %8.3g %8.4f %8.4f " % tuple(r[:6])
              + " ".join("%10.4f" % v for v in r[6:]))
    print("  %-12s %7s %8s %8s %8s" % ("I bin", "n", "I", "mu DEM", "sem"))
    for r in rows_i:
        print("  %5.2g-%-5.2g %7d %8.3g %8.4f %8.4f " % tuple(r[:6])
              + " ".join("%10.4f" % v for v in r[6:]))
    for name in names:
        print("  mean mu_DEM/mu_law (%s): %.3f; at pg* < 3: %.3f; at I >= "
              "%g: %.3f" % (name, summary["meanRatio_" + name],
                            summary["surfaceRatio_" + name], FLOWING_I,
                            summary["flowingRatio_" + name]))
    if b["slip"].size:
        print("  the bed under the moving material (%d columns x times): "
              "slip u_bed/u_surface %.2f (median), basal friction "
              "|sigma_xz|/sigma_zz %.3f, solid fraction %.2f there; the law "
              "there: %s" % (b["slip"].size, summary["basalSlipRatio"],
                             summary["basalFriction"],
                             summary["basalFraction"], ", ".join(
                                 "%s %.3f" % (n, summary["basalLaw_" + n])
                                 for n in names)))
    print("  the moving material's mass at solid fraction < 0.4: %.1f %%"
          % (100*summary["diluteFlowingFraction"]))
    print("demCollapseRheology: %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
