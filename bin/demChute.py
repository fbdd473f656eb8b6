#!/usr/bin/python3
"""The DEM's rheology in a steady inclined-chute flow (demCore runs of a
geometry.type = "chute" configuration, issue 14): the flow's profiles in
layers parallel to the bed, the local friction mu = tau/p and inertial
number I of the bulk, the law beside them, and the bed's slip.

    bin/demChute.py analyse RUN [RUN ...] [--t-start T] [--coefficients NAME=FILE ...] [--out DIR]
    bin/demChute.py fit DIR [DIR ...] --coefficients FILE --out DIR [--max-acceleration A]
    bin/demChute.py run --out DIR [--angles 10,11,12,13,14] [--seeds 1,2,3] [--jobs 2]
                        [--law NAME=FILE ...] [--coefficients FILE] [--t-start 4]

run: the DEM of demCore/cases/chute.toml (or --config) at each angle and
seed (DIR/theta<A>.seed<S>, resumed from its checkpoint), then analyse per
angle (DIR/theta<A>, against each --law) and, with --coefficients, fit
(DIR/fit).

analyse: RUN are realisations of one chute (the same configuration, other
seeds). Layers of height d/2 (d the mean diameter) from the floor z = 0;
every snapshot from --t-start (default: the first snapshot) on, averaged
over the snapshots and the realisations (ensemble and time average of a
steady flow), per layer:
  phi    the solid fraction of the free grains: each sphere cut exactly by
         the layer's planes (the volume of its segment)
  u      the downslope velocity: the segment-volume-weighted mean of v_x
  sigma  the stress, compressive positive: the contact part
         sum_c f_c (x) b_c times the fraction of the branch's z-extent in
         the layer, over the layer's volume (the exact line integral of a
         box kernel in z; the bed's fixed spheres and the floor are the
         j of their contacts), plus the kinetic part, the segment mass
         times (v - u)(v - u) with u the layer's mean velocity in the same
         snapshot
  p      tr(sigma)/3; tau = -sigma_xz, the downslope shear stress the
         material above a layer exerts on it (compressive positive, the
         flow along +x: sigma_xz < 0); mu = tau/p
  gammaDot  the paper's, half the engineering rate: |du/dz|/2 (central
         differences over one d), I = gammaDot d/sqrt(p/rho_p), p* = p d/k,
         pg* = p/(rho_p d g) (physics note, sections 1 and 2)
In a steady flow the momentum balance fixes sigma_xz/sigma_zz = tan(theta)
and sigma_zz = rho_p g cos(theta) * integral of phi above: both are printed
(weightRatio, stressRatioOverTan) as checks of the coarse-graining and of
the steadiness, with accelerationRatio, the free mass's mean downslope
acceleration over the window (a straight line through <v_x>(t)) over
g sin(theta): a flow that accelerates is not steady, and its mu is not
the law's.

The bulk: the layers at least 2 d above the bed's top (the mean top of its
spheres, z_b) and at least 2 d below the surface (where phi falls below
0.3), with phi > 0.4. Its means of mu, I, pg*, and the law's mu (every dry
correction on) at each layer's (I, p*, pg*) for each dictionary given.
The bed: the slip speed u_b, the downslope speed of the first layer of
grains (the layer d/2 thick whose base is z_b), over the surface speed u_s
(the mean over the top d of the bulk), and basalFriction sigma_xz/sigma_zz
at z_b; slipLength b, Navier's: a straight line u = u_w + s (z - z_b)
through the layers within 2 d above z_b, b = u_w/s (so the continuum's bed
at z_b slips with u_w = b du/dz). The spread: each realisation's bulk means
separately, their sd
(the realisation-to-realisation error of one run), with the ensemble's
standard error sd/sqrt(N).

The law's speed: at each layer the I where the law's mu equals tan(theta)
at the DEM's p* and pg* (none where tan(theta) exceeds the law's mu at
I -> infinity), du/dz = 2 I sqrt(p/rho_p)/d, integrated upwards from the
DEM's speed of the first layer: the velocity profile the law predicts for
this chute given its pressure and its slip (u_law_<name>; at the surface
surfaceSpeedLaw_<name>, with surfaceSpeedOverLaw_<name> = DEM/law; nan
where some layer below has no steady I; speedOverLawAtLawTop_<name> the
DEM's over the law's at the highest layer that has one, lawTopDepthOverD_
<name> its depth below the surface in d).

Outputs in --out (default RUN/chute): profile.csv (z, phi, u, sigma_xx,
sigma_yy, sigma_zz, sigma_xz, weight, p, mu, gammaDot, I, pStar, pgStar,
bulk, mu_law_<name>, u_law_<name>), summary.csv (quantity,value),
realisations.npz (each realisation's layer I, p*, pg*, mu and bulk mask:
the fit's per-realisation refits).

fit: DIR are analyse outputs of chutes at several angles; a chute whose
accelerationRatio exceeds --max-acceleration (default 0.03) is left out
(it is not steady: at 15 deg the layer of chute.toml speeds up at 30 % of
g sin(theta)), and the fit says so. The law's high-I
branch mu_I = mu_o + (mu_inf - mu_o)/(1 + I_o/I) (paper Eq. (mu(I))) is
fitted to the bulk layers of all of them, mu_inf and I_o free, every other
coefficient (mu_o, f_g, f_q, f_p) the dictionary's: least squares of
ln(mu_DEM/mu_law). Errors: the realisations (each angle's per-realisation
profiles, refitted one realisation index at a time: the sd of those fits
over sqrt(N)) and the fit's own (the Jacobian's covariance scaled by the
residual); the larger is reported. Writes DIR/highInertia.csv and
DIR/granularCoefficients (the dictionary with mu_inf and I_o replaced and
their errors in comments) and DIR/bedSlip, the bed's Navier slip length
over the same steady chutes (write_bed_slip; bin/transferComparison's
collapse bed reads it: tutorials/bedSlip is the shipped one).
"""
import argparse
import csv
import math
import os
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tutorials", "tools"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import paperRheology  # noqa: E402
from demCollapse import parameter  # noqa: E402

def read_coefficients(path):
    """A granularCoefficients dictionary as paperRheology's dict."""
    return paperRheology.read_coefficients(path, "demChute")


def segment_volume(z, r, lo, hi):
    """Volume of the spheres (centres z, radii r) between the planes lo and
    hi: pi (r^2 s - s^3/3) between s = max(lo - z, -r), min(hi - z, r)."""
    a = np.clip(lo - z, -r, r)
    b = np.clip(hi - z, -r, r)
    prim = lambda s: math.pi*(r*r*s - s**3/3.0)  # noqa: E731
    return np.maximum(prim(b) - prim(a), 0.0)


def line_fraction(z1, z2, lo, hi):
    """Fraction of each segment z1 -> z2 inside [lo, hi) (a horizontal
    segment counts whole where it lies)."""
    zmin, zmax = np.minimum(z1, z2), np.maximum(z1, z2)
    length = zmax - zmin
    inside = np.clip(np.minimum(zmax, hi) - np.maximum(zmin, lo), 0.0, None)
    with np.errstate(invalid="ignore", divide="ignore"):
        f = np.where(length > 1e-14, inside/np.where(length > 1e-14, length, 1.0),
                     ((zmin >= lo) & (zmin < hi)).astype(float))
    return f


class Layers:
    def __init__(self, dz, n):
        self.dz, self.n = dz, n
        self.lo = np.arange(n)*dz
        self.z = self.lo + 0.5*dz


def snapshot_layers(layers, s, radius, mass, free, area):
    """Per layer: solid fraction, mass, momentum, kinetic stress (3 x 3,
    about the layer's mean velocity in this snapshot), contact stress
    (3 x 3), all per unit volume of the layer; and the mean v_x."""
    x = s["position"][()]
    v = s["velocity"][()]
    n, dz = layers.n, layers.dz
    vol_layer = area*dz
    zf, rf, vf, mf = x[free, 2], radius[free], v[free], mass[free]
    seg = np.array([segment_volume(zf, rf, lo, lo + dz) for lo in layers.lo])  # [n, Nf]
    frac = seg/(4.0/3.0*math.pi*rf**3)[None, :]
    solid = seg.sum(axis=1)/vol_layer
    mom = (frac*mf[None, :]) @ vf/vol_layer          # [n, 3]
    massL = (frac*mf[None, :]).sum(axis=1)/vol_layer
    second = np.einsum("kp,pa,pb->kab", frac*mf[None, :], vf, vf)/vol_layer
    # the kinetic stress about this snapshot's mean speed of the layer: an
    # average of second moments over a window in which the flow still
    # speeds up would add the drift's variance (a mean speed growing by
    # 0.1 m/s in the window: about 1 % of p in these chutes)
    with np.errstate(invalid="ignore", divide="ignore"):
        vel = mom/massL[:, None]
    vel[~np.isfinite(vel)] = 0.0
    kinetic = second - massL[:, None, None]*vel[:, :, None]*vel[:, None, :]
    ci = s["contact_i"][()]
    force = s["contact_force"][()]
    branch = s["contact_branch"][()]
    z1 = x[ci, 2]
    z2 = z1 - branch[:, 2]
    fb = force[:, :, None]*branch[:, None, :]           # [C, 3, 3]
    contact = np.zeros((n, 3, 3))
    top = max(z1.max(), z2.max()) if ci.size else 0.0
    for k in range(n):
        if layers.lo[k] > top:
            break
        w = line_fraction(z1, z2, layers.lo[k], layers.lo[k] + dz)
        if w.any():
            contact[k] = np.einsum("c,cab->ab", w, fb)/vol_layer
    return solid, massL, mom, kinetic, contact, float((mf*vf[:, 0]).sum()/mf.sum())


def analyse_runs(runs, t_start, dz_fraction=0.5):
    """Ensemble profiles and per-realisation profiles of the chute runs."""
    files = [h5py.File(os.path.join(r, "snapshots.h5"), "r") for r in runs]
    f0 = files[0]
    d = float(parameter(f0, "particles.meanDiameter"))
    rho_p = float(parameter(f0, "particles.density"))
    g = float(parameter(f0, "physics.gravity"))
    k_n = float(parameter(f0, "contact.normalStiffness"))
    theta = math.radians(float(parameter(f0, "geometry.inclination")))
    lx = float(parameter(f0, "geometry.boxLengthX"))
    ly = float(parameter(f0, "geometry.boxLengthY"))
    h_fill = float(parameter(f0, "geometry.fillHeight"))
    if parameter(f0, "geometry.type") != "chute":
        raise SystemExit("demChute: %s is a geometry.type = \"%s\" run, not a "
                         "chute" % (runs[0], parameter(f0, "geometry.type")))
    for r, f in zip(runs[1:], files[1:]):
        for key in ("geometry.inclination", "geometry.boxLengthX",
                    "geometry.boxLengthY", "particles.meanDiameter"):
            if abs(float(parameter(f, key)) - float(parameter(f0, key))) > 1e-12:
                raise SystemExit("demChute: %s has %s = %s, %s has %s: the "
                                 "realisations of one chute must share it" % (
                                     r, key, parameter(f, key), runs[0],
                                     parameter(f0, key)))
    layers = Layers(dz_fraction*d, int(math.ceil(1.6*h_fill/(dz_fraction*d))))
    area = lx*ly
    per_run = []
    for r, f in zip(runs, files):
        kind = f["particles/kind"][()]
        radius = f["particles/radius"][()]
        mass = f["particles/mass"][()]
        free = kind == 0
        names = [n for n in sorted(f["snapshots"].keys())
                 if f["snapshots"][n].attrs["time"] >= t_start - 1e-9]
        if len(names) < 2:
            raise SystemExit("demChute: %s has %d snapshots at t >= %g s (need "
                             "2 or more; lower --t-start)" % (r, len(names), t_start))
        acc = None
        times, means = [], []
        for n in names:
            s = f["snapshots"][n]
            out = snapshot_layers(layers, s, radius, mass, free, area)
            times.append(float(s.attrs["time"]))
            means.append(out[5])
            acc = out[:5] if acc is None else tuple(a + b for a, b in zip(acc, out[:5]))
        acc = tuple(a/len(names) for a in acc)
        bed = kind == 1
        z_bed = float(np.mean(f["snapshots"][names[0]]["position"][()][bed, 2]
                              + radius[bed])) if bed.any() else 0.0
        slope = np.polyfit(times, means, 1)[0]
        per_run.append({"acc": acc, "zBed": z_bed, "acceleration": slope,
                        "times": times, "meanVx": means, "run": r})
    material = dict(d=d, rho_p=rho_p, g=g, k_n=k_n, theta=theta, layers=layers)
    return per_run, material


def profiles(acc, material, z_bed):
    """Profiles from summed layer moments acc."""
    solid, massL, mom, kinetic, contact = acc
    d, rho_p, g = material["d"], material["rho_p"], material["g"]
    theta, layers = material["theta"], material["layers"]
    with np.errstate(invalid="ignore", divide="ignore"):
        vel = mom/massL[:, None]
    vel[~np.isfinite(vel)] = 0.0
    sigma = contact + kinetic
    sigma = 0.5*(sigma + np.swapaxes(sigma, 1, 2))
    p = np.trace(sigma, axis1=1, axis2=2)/3.0
    u = vel[:, 0]
    dudz = np.zeros_like(u)
    dudz[1:-1] = (u[2:] - u[:-2])/(2.0*layers.dz)
    gdot = 0.5*np.abs(dudz)
    # the weight above each layer's centre: rho_p g cos(theta) int phi dz
    above = np.cumsum(solid[::-1])[::-1]*layers.dz - 0.5*solid*layers.dz
    weight = rho_p*g*math.cos(theta)*above
    with np.errstate(invalid="ignore", divide="ignore"):
        mu = -sigma[:, 0, 2]/p
        inertial = gdot*d/np.sqrt(p/rho_p)
    present = np.where(solid > 0.3)[0]
    z_surface = layers.lo[present[-1]] + layers.dz if present.size else 0.0
    bulk = ((layers.z > z_bed + 2.0*d) & (layers.z < z_surface - 2.0*d)
            & (solid > 0.4) & (p > 0) & np.isfinite(inertial) & (inertial > 0))
    bulk[0] = bulk[-1] = False
    return dict(z=layers.z, phi=solid, u=u, sigma=sigma, p=p, mu=mu,
                gammaDot=gdot, I=inertial, pStar=p*d/material["k_n"],
                pgStar=p/(rho_p*d*g), weight=weight, bulk=bulk,
                zSurface=z_surface)


def law_mu(prof, c):
    return np.array([paperRheology.friction(I, ps, pg, 0.0, c=c)
                     if b else float("nan")
                     for I, ps, pg, b in zip(prof["I"], prof["pStar"],
                                             prof["pgStar"], prof["bulk"])])


def law_inertial_number(c, tan_theta, p_star, pg_star):
    """The I at which the law's mu (dry, every correction) equals
    tan(theta) at this pressure: mu grows with I, so one root or none (nan:
    tan(theta) at or above the law's mu at I -> infinity, where the law
    lets the layer accelerate)."""
    from scipy.optimize import brentq
    f = lambda q: paperRheology.friction(math.exp(q), p_star, pg_star, 0.0, c=c) - tan_theta  # noqa: E731
    lo, hi = math.log(1e-9), math.log(1e3)
    if not f(lo) < 0.0 < f(hi):
        return float("nan")
    return math.exp(brentq(f, lo, hi, xtol=1e-12))


def law_speed(prof, c, theta, z_bed, d, rho_p):
    """The downslope speed the law gives in the DEM's chute: at every layer
    from the first one above the bed to the surface, the I of
    law_inertial_number at the DEM's p* and pg*, du/dz = 2 I sqrt(p/rho_p)/d
    (the paper's gammaDot is half du/dz), integrated upwards (trapezoids)
    from the DEM's speed of the first layer (its slip on the bed)."""
    z, u = prof["z"], prof["u"]
    out = np.full(z.size, float("nan"))
    first = np.where((z > z_bed) & (prof["phi"] > 0.3))[0]
    if first.size == 0:
        return out
    k0 = int(first[0])
    top = np.where(prof["phi"] > 0.3)[0][-1]
    dudz = np.full(z.size, float("nan"))
    for k in range(k0, top + 1):
        if prof["p"][k] > 0:
            I = law_inertial_number(c, math.tan(theta), prof["pStar"][k], prof["pgStar"][k])
            dudz[k] = 2.0*I*math.sqrt(prof["p"][k]/rho_p)/d
    out[k0] = u[k0]
    for k in range(k0 + 1, top + 1):
        out[k] = out[k - 1] + 0.5*(dudz[k - 1] + dudz[k])*(z[k] - z[k - 1])
    return out


def bulk_means(prof):
    b = prof["bulk"]
    return dict(mu=float(np.mean(prof["mu"][b])), I=float(np.mean(prof["I"][b])),
                pgStar=float(np.mean(prof["pgStar"][b])),
                phi=float(np.mean(prof["phi"][b])))


def surface_band(prof, d):
    """The layers whose centres lie 2-3 d below the surface: where the
    surface speed is read (the top of the bulk)."""
    z = prof["z"]
    return (z > prof["zSurface"] - 3.0*d) & (z < prof["zSurface"] - 2.0*d)


def basal(prof, z_bed, d):
    """Slip speed of the first layer of grains over the surface speed, and
    sigma_xz/sigma_zz at the bed's top."""
    z = prof["z"]
    first = (z > z_bed) & (z < z_bed + 0.5*d + 1e-12)
    b = np.where(prof["bulk"])[0]
    top = surface_band(prof, d)
    u_b = float(np.mean(prof["u"][first])) if first.any() else float("nan")
    u_s = float(np.mean(prof["u"][top])) if top.any() else float(prof["u"][b[-1]])
    k = int(np.argmin(np.abs(z - z_bed)))
    s = prof["sigma"]
    return u_b, u_s, float(-s[k, 0, 2]/s[k, 2, 2])


def slip_length(prof, z_bed, d):
    """Navier's slip length of the bed: a straight line through u(z) over
    the layers whose centres lie within 2 d above the bed's top z_b,
    u = u_w + s (z - z_b); b = u_w/s (the continuum's partial slip: the
    wall speed u_w = b du/dz). Returns (b, u_w, s)."""
    z = prof["z"]
    sel = (z > z_bed) & (z < z_bed + 2.0*d) & (prof["phi"] > 0.3)
    if sel.sum() < 3:
        return float("nan"), float("nan"), float("nan")
    s, u_w = np.polyfit(z[sel] - z_bed, prof["u"][sel], 1)
    return float(u_w/s), float(u_w), float(s)


def mean_sd(values):
    v = np.asarray(values, dtype=float)
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else float("nan")


def cell_text(value):
    if isinstance(value, str):
        return value
    return "%.8g" % value if isinstance(value, float) else str(value)


def write_csv(path, head, rows):
    with open(path, "w") as f:
        f.write(",".join(head) + "\n")
        for row in rows:
            f.write(",".join(cell_text(v) for v in row) + "\n")


def command_analyse(args):
    per_run, material = analyse_runs(args.runs, args.t_start)
    d, theta, layers = material["d"], material["theta"], material["layers"]
    laws = []
    for item in args.coefficients or []:
        name, _, path = item.partition("=")
        if not path:
            raise SystemExit("demChute: --coefficients %s: expected NAME=FILE" % item)
        laws.append((name, read_coefficients(path)))
    n = len(per_run)
    ensemble = tuple(sum(r["acc"][i] for r in per_run)/n for i in range(5))
    z_bed = float(np.mean([r["zBed"] for r in per_run]))
    prof = profiles(ensemble, material, z_bed)
    if not prof["bulk"].any():
        raise SystemExit("demChute: %s: no bulk layer (the flow is thinner than "
                         "4 d, or stopped): nothing written" % args.runs[0])
    out = args.out or os.path.join(args.runs[0], "chute")
    os.makedirs(out, exist_ok=True)
    mu_laws = [(name, law_mu(prof, c)) for name, c in laws]
    u_laws = [(name, law_speed(prof, c, theta, z_bed, d, material["rho_p"]))
              for name, c in laws]
    head = ["z", "phi", "u", "sigma_xx", "sigma_yy", "sigma_zz", "sigma_xz",
            "weight", "p", "mu", "gammaDot", "I", "pStar", "pgStar", "bulk"] + [
                "mu_law_" + name for name, _ in mu_laws] + ["u_law_" + name for name, _ in u_laws]
    rows = []
    for k in range(layers.n):
        s = prof["sigma"][k]
        rows.append([float(prof["z"][k]), float(prof["phi"][k]), float(prof["u"][k]),
                     float(s[0, 0]), float(s[1, 1]), float(s[2, 2]), float(s[0, 2]),
                     float(prof["weight"][k]), float(prof["p"][k]), float(prof["mu"][k]),
                     float(prof["gammaDot"][k]), float(prof["I"][k]),
                     float(prof["pStar"][k]), float(prof["pgStar"][k]),
                     int(prof["bulk"][k])] + [float(m[k]) for _, m in mu_laws]
                    + [float(q[k]) for _, q in u_laws])
    write_csv(os.path.join(out, "profile.csv"), head, rows)
    bm = bulk_means(prof)
    b = prof["bulk"]
    per = [profiles(r["acc"], material, r["zBed"]) for r in per_run]
    per_bulk = [bulk_means(q) for q in per if q["bulk"].any()]
    mu_mean, mu_sd = mean_sd([q["mu"] for q in per_bulk])
    i_mean, i_sd = mean_sd([q["I"] for q in per_bulk])
    u_b, u_s, friction = basal(prof, z_bed, d)
    slips = [basal(q, r["zBed"], d) for q, r in zip(per, per_run)]
    slip_mean, slip_sd = mean_sd([a/b_ for a, b_, _ in slips])
    b_slip, u_w, shear_bed = slip_length(prof, z_bed, d)
    b_mean, b_sd = mean_sd([slip_length(q, r["zBed"], d)[0] for q, r in zip(per, per_run)])
    g_sin = material["g"]*math.sin(theta)
    acc_mean, acc_sd = mean_sd([r["acceleration"]/g_sin for r in per_run])
    summary = [
        ("inclination", math.degrees(theta)), ("tanTheta", math.tan(theta)),
        ("realisations", n), ("tStart", args.t_start),
        ("snapshots", len(per_run[0]["times"])),
        ("meanDiameter", d), ("bedTop", z_bed), ("surface", prof["zSurface"]),
        ("flowDepthOverD", (prof["zSurface"] - z_bed)/d),
        ("bulkLayers", int(b.sum())),
        ("muBulk", bm["mu"]), ("muBulkSd", mu_sd), ("muBulkSem", mu_sd/math.sqrt(n)),
        ("IBulk", bm["I"]), ("IBulkSd", i_sd), ("IBulkSem", i_sd/math.sqrt(n)),
        ("pgStarBulk", bm["pgStar"]), ("phiBulk", bm["phi"]),
        ("stressRatioOverTan", float(np.mean(-prof["sigma"][b, 0, 2]
                                             / prof["sigma"][b, 2, 2]))/math.tan(theta)),
        ("weightRatio", float(np.mean(prof["sigma"][b, 2, 2]/prof["weight"][b]))),
        ("normalStressRatioXX", float(np.mean(prof["sigma"][b, 0, 0]/prof["sigma"][b, 2, 2]))),
        ("accelerationRatio", acc_mean), ("accelerationRatioSd", acc_sd),
        ("slipSpeed", u_b), ("surfaceSpeed", u_s), ("slipRatio", u_b/u_s),
        ("slipRatioSd", slip_sd), ("basalFriction", friction),
        ("slipLength", b_slip), ("slipLengthOverD", b_slip/d),
        ("slipLengthSd", b_sd), ("slipLengthSem", b_sd/math.sqrt(n)),
        ("wallSpeed", u_w), ("bedShearRate", shear_bed),
    ]
    z = prof["z"]
    top = surface_band(prof, d)
    for (name, m), (_, q) in zip(mu_laws, u_laws):
        summary.append(("muLaw_" + name, float(np.nanmean(m[b]))))
        summary.append(("muOverLaw_" + name, float(np.nanmean(prof["mu"][b]/m[b]))))
        # nan where the law has no steady flow at this angle and pressure
        u_top = float(np.mean(q[top])) if top.any() else float("nan")
        summary.append(("surfaceSpeedLaw_" + name, u_top))
        summary.append(("surfaceSpeedOverLaw_" + name, u_s/u_top))
        # the highest layer where the law has a steady I: the DEM's speed
        # over the law's there, and its depth below the surface (above it
        # tan(theta) exceeds the law's largest mu at that pg*)
        ok = np.where(np.isfinite(q) & (z > z_bed))[0]
        k_top = int(ok[-1]) if ok.size else -1
        summary.append(("lawTopDepthOverD_" + name,
                        (prof["zSurface"] - z[k_top])/d if k_top >= 0 else float("nan")))
        summary.append(("speedOverLawAtLawTop_" + name,
                        float(prof["u"][k_top]/q[k_top]) if k_top >= 0 else float("nan")))
    write_csv(os.path.join(out, "summary.csv"), ["quantity", "value"],
              [(k, float(v) if not isinstance(v, int) else v) for k, v in summary])
    # the per-realisation bulk layers, for the fit's error
    np.savez(os.path.join(out, "realisations.npz"),
             **{"r%d_%s" % (i, key): q[key] for i, q in enumerate(per)
                for key in ("I", "pStar", "pgStar", "mu", "bulk")})
    print("demChute: theta = %.2f deg (tan %.4f), %d realisation(s): bulk mu = %.4f "
          "+- %.4f (sd), I = %.4f +- %.4f, pg* %.1f, phi %.3f; sigma_xz/sigma_zz / tan = "
          "%.3f, sigma_zz / weight = %.3f, acceleration / g sin = %.4f; slip u_b/u_s = "
          "%.3f, slip length %.3f d (sd %.3f d)" % (
              math.degrees(theta), math.tan(theta), n, bm["mu"], mu_sd, bm["I"], i_sd,
              bm["pgStar"], bm["phi"], dict(summary)["stressRatioOverTan"],
              dict(summary)["weightRatio"], acc_mean, u_b/u_s, b_slip/d, b_sd/d))
    table = dict(summary)
    for name, m in mu_laws:
        print("demChute:   law %s: mu = %.4f, mu_DEM/mu_law = %.3f; surface speed %.4f m/s "
              "(DEM %.4f, the law's from the DEM's slip and pressure); u_DEM/u_law %.3f at the "
              "highest layer with a steady law, %.1f d below the surface" % (
                  name, float(np.nanmean(m[b])), float(np.nanmean(prof["mu"][b]/m[b])),
                  table["surfaceSpeedLaw_" + name], u_s,
                  table["speedOverLawAtLawTop_" + name], table["lawTopDepthOverD_" + name]))
    print("demChute: wrote %s/profile.csv, summary.csv" % out)


def chute_config(template, theta, seed, path):
    """TEMPLATE's text with geometry.inclination = THETA and run.seed = SEED
    (the template must set the first and not the second)."""
    import re
    with open(template) as f:
        text = f.read()
    text, n = re.subn(r"^inclination\s*=.*$", "inclination = %r" % float(theta), text,
                      flags=re.M)
    if n != 1:
        raise SystemExit("demChute: %s: needs one line 'inclination = ...' in "
                         "[geometry] (found %d)" % (template, n))
    if re.search(r"^seed\s*=", text, flags=re.M):
        raise SystemExit("demChute: %s sets run.seed already; --seeds makes the "
                         "realisations" % template)
    text, n = re.subn(r"^\[run\][^\n]*\n", lambda m: m.group(0) + "seed = %d\n" % seed,
                      text, count=1, flags=re.M)
    if n != 1:
        raise SystemExit("demChute: %s: no [run] table" % template)
    with open(path, "w") as f:
        f.write(text)
    return path


def parse_list(text, kind, name, lo, hi):
    try:
        values = [kind(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise SystemExit("demChute: %s %s: expected a comma-separated list" % (name, text))
    bad = [v for v in values if not lo <= v <= hi]
    if not values or bad:
        raise SystemExit("demChute: %s %s: each value must lie in [%g, %g]" % (
            name, text, lo, hi))
    return values


def command_run(args):
    """The DEM runs (resumed where a run folder holds a checkpoint), two
    at a time, then analyse per angle and fit."""
    import subprocess
    import time
    angles = parse_list(args.angles, float, "--angles", 0.1, 44.9)
    seeds = parse_list(args.seeds, int, "--seeds", 1, 2**31)
    build = os.environ.get("GRANULAR_BUILD", os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "build"))
    demcore = args.demcore or os.path.join(build, "demCore", "demCore")
    if not os.access(demcore, os.X_OK):
        raise SystemExit("demChute: no demCore program at %s: run ./Allwmake first" % demcore)
    os.makedirs(args.out, exist_ok=True)
    tasks = []
    for a in angles:
        for sd in seeds:
            name = "theta%g.seed%d" % (a, sd)
            cfg = chute_config(args.config, a, sd, os.path.join(args.out, name + ".toml"))
            tasks.append((name, cfg, os.path.join(args.out, name)))
    running, t0 = [], time.time()
    while tasks or running:
        while tasks and len(running) < args.jobs:
            name, cfg, d = tasks.pop(0)
            log = open(d + ".log", "w")
            running.append((name, subprocess.Popen([demcore, "run", cfg, "-d", d, "--log"],
                                                   stdout=log, stderr=subprocess.STDOUT),
                            log, time.time()))
        time.sleep(1.0)
        for item in list(running):
            name, proc, log, start = item
            if proc.poll() is None:
                continue
            log.close()
            running.remove(item)
            if proc.returncode != 0:
                raise SystemExit("demChute: the DEM run %s failed (exit %d): see %s.log" % (
                    name, proc.returncode, os.path.join(args.out, name)))
            print("demChute: DEM %s done in %.0f s wall" % (name, time.time() - start),
                  flush=True)
    print("demChute: DEM runs done in %.0f s wall" % (time.time() - t0))
    outs = []
    for a in angles:
        out = os.path.join(args.out, "theta%g" % a)
        command_analyse(argparse.Namespace(
            runs=[os.path.join(args.out, "theta%g.seed%d" % (a, sd)) for sd in seeds],
            t_start=args.t_start, coefficients=args.law, out=out))
        outs.append(out)
    if args.coefficients:
        command_fit(argparse.Namespace(dirs=outs, coefficients=args.coefficients,
                                       out=os.path.join(args.out, "fit"),
                                       max_acceleration=args.max_acceleration,
                                       free=args.free))


# the coefficients the fit may free: (log-scaled, lower bound, upper bound);
# a bound None is set from the dictionary (mu_inf above mu_o)
FREE = {"mu_inf": (False, None, 2.0), "I_o": (True, 1e-4, 10.0),
        "aPrime": (False, 0.0, 0.99), "pgStar_o": (True, 1e-2, 100.0)}


def fit_branch(data, c, free, start):
    """Least squares of ln(mu_DEM/mu_law) over the layers DATA (I, p*, pg*,
    mu) with the coefficients FREE (keys of FREE) free from START; returns
    their values, their covariance from the Jacobian scaled by the
    residual, and the residuals."""
    from scipy.optimize import least_squares
    I, ps, pg, mu = data
    logs = [FREE[k][0] for k in free]
    lo = [math.log(FREE[k][1]) if FREE[k][0] else
          (c["mu_o"] + 1e-3 if FREE[k][1] is None else FREE[k][1]) for k in free]
    hi = [math.log(FREE[k][2]) if FREE[k][0] else FREE[k][2] for k in free]

    def values(q):
        return [math.exp(v) if lg else v for v, lg in zip(q, logs)]

    def residual(q):
        cc = dict(c, **dict(zip(free, values(q))))
        return np.log(mu) - np.log([paperRheology.friction(a, b, e, 0.0, c=cc)
                                    for a, b, e in zip(I, ps, pg)])
    x0 = [min(max(math.log(v) if lg else v, a + 1e-9), b - 1e-9)
          for v, lg, a, b in zip(start, logs, lo, hi)]
    r = least_squares(residual, x0, bounds=(lo, hi))
    dof = max(1, len(mu) - len(free))
    s2 = float((r.fun**2).sum())/dof
    try:
        cov = np.linalg.inv(r.jac.T @ r.jac)*s2
    except np.linalg.LinAlgError:
        cov = np.full((len(free), len(free)), float("nan"))
    got = values(r.x)
    # the covariance of the fit's variables (ln v for the log-scaled) to v's
    jac = np.diag([v if lg else 1.0 for v, lg in zip(got, logs)])
    return got, jac @ cov @ jac, r.fun


def write_bed_slip(path, chutes, command):
    """The rough bed's Navier slip length b (u_w = b du/dn) over the steady
    chutes, as an OpenFOAM dictionary: `chutes` is one (inclination,
    slipLength, slipLengthSd, meanDiameter) per angle (analyse's summary:
    each angle's realisations pooled). b is the mean over the angles and
    its error the sd over the angles over sqrt(N): CHOICE, the angles'
    spread (0.86-1.11 mm at 10-12 deg) exceeds each angle's realisation
    error, so it is the spread of the slip over the flows, not a seed's
    noise, that the one b of a continuum's bed carries. b is written to
    three digits (its error is several per cent). Needs two or more angles
    and one grain diameter. Returns (b, error)."""
    if len(chutes) < 2:
        raise SystemExit("demChute: fit: the bed's slip needs two or more steady chutes (%d)"
                         % len(chutes))
    diameters = sorted(set(c[3] for c in chutes))
    if len(diameters) != 1:
        raise SystemExit("demChute: fit: the chutes' meanDiameter differ (%s): one bed slip "
                         "is for one grain" % ", ".join("%g" % v for v in diameters))
    d = diameters[0]
    b = np.array([c[1] for c in chutes])
    mean, sd = float(b.mean()), float(b.std(ddof=1))
    err = sd/math.sqrt(len(b))
    angles = " ".join("%g" % c[0] for c in chutes)
    with open(path, "w") as f:
        f.write("""/*--------------------------------*- C++ -*----------------------------------*\\
    granularRheology: the rough bed's slip, measured in DEM chutes
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      bedSlip;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Navier's slip length b of demCore's rough bed of fixed grains (u_w = b
// du/dn at the bed's top): a straight line through the first 2 d of each
// steady chute's speed profile, each angle's realisations pooled. b: the
// mean over the angles; error: their sd over sqrt(N).
// Written by: %s

slipLength          %.3g;   // [m] +- %.2g
slipLengthError     %.2g;
slipLengthSdAngles  %.2g;   // the spread over the angles
slipLengthOverD     %.3g;
meanDiameter        %.6g;   // [m] the grains' d the slip was measured with
angles              (%s);   // [deg]
perAngle            (%s);   // [m] each angle's b
perAngleSd          (%s);   // [m] each angle's sd over its realisations

// ************************************************************************* //
""" % (command, mean, err, err, sd, mean/d, d, angles,
                " ".join("%.4g" % v for v in b), " ".join("%.2g" % c[2] for c in chutes)))
    return mean, err


def command_fit(args):
    c = read_coefficients(args.coefficients)
    free = [k for k in args.free.split(",") if k]
    bad = [k for k in free if k not in FREE]
    if not free or bad or len(set(free)) != len(free):
        raise SystemExit("demChute: fit: --free %s: allowed %s, each once" % (
            args.free, ", ".join(FREE)))
    layers, per_index = [], {}
    angles = []
    used = []
    slips = []
    for d in args.dirs:
        with open(os.path.join(d, "profile.csv")) as f:
            rows = list(csv.DictReader(f))
        with open(os.path.join(d, "summary.csv")) as f:
            summ = {r["quantity"]: float(r["value"]) for r in csv.DictReader(f)}
        angles.append((summ["inclination"], summ["accelerationRatio"]))
        if abs(summ["accelerationRatio"]) > args.max_acceleration:
            print("demChute: fit: %s left out: its mean acceleration is %.3f g sin(theta) "
                  "(> --max-acceleration %g): not a steady flow" % (
                      d, summ["accelerationRatio"], args.max_acceleration))
            continue
        used.append(d)
        if "slipLength" in summ:
            slips.append((summ["inclination"], summ["slipLength"],
                          summ.get("slipLengthSd", float("nan")), summ["meanDiameter"]))
        for r in rows:
            if int(r["bulk"]):
                layers.append([float(r[k]) for k in ("I", "pStar", "pgStar", "mu")])
        z = np.load(os.path.join(d, "realisations.npz"))
        i = 0
        while "r%d_I" % i in z:
            b = z["r%d_bulk" % i].astype(bool) & (z["r%d_mu" % i] > 0)
            per_index.setdefault(i, []).extend(
                np.stack([z["r%d_%s" % (i, k)][b] for k in ("I", "pStar", "pgStar", "mu")],
                         axis=1).tolist())
            i += 1
    if len(layers) < len(free) + 1:
        raise SystemExit("demChute: fit: %d bulk layers in the steady chutes of %s (need "
                         "%d or more)" % (len(layers), ", ".join(args.dirs), len(free) + 1))
    data = np.array(layers).T
    before = np.log(data[3]) - np.log([paperRheology.friction(a, b, e, 0.0, c=c)
                                        for a, b, e in data[:3].T])
    best, cov, after = fit_branch(data, c, free, [c[k] for k in free])
    fits = []
    for i in sorted(per_index):
        if len(per_index[i]) >= len(free) + 1:
            fits.append(fit_branch(np.array(per_index[i]).T, c, free, best)[0])
    n = len(fits)
    if n >= 2:
        f = np.array(fits)
        sd = f.std(axis=0, ddof=1)
        sem = sd/math.sqrt(n)
    else:
        sem = sd = np.full(len(free), float("nan"))
    jac_err = np.sqrt(np.diag(cov))
    err = np.fmax(np.nan_to_num(sem, nan=0.0), jac_err)
    os.makedirs(args.out, exist_ok=True)
    nan = float("nan")
    rows = [(k, v, e) for k, v, e in zip(free, best, err)]
    rows += [(k + "RealisationSd", v, nan) for k, v in zip(free, sd)]
    rows += [(k + "RealisationSem", v, nan) for k, v in zip(free, sem)]
    rows += [(k + "JacobianError", v, nan) for k, v in zip(free, jac_err)]
    for a in range(len(free)):
        for b in range(a + 1, len(free)):
            rows.append(("correlation_%s_%s" % (free[a], free[b]),
                         cov[a, b]/math.sqrt(cov[a, a]*cov[b, b]), nan))
    rms_before = float(np.sqrt(np.mean(before**2)))
    rms_after = float(np.sqrt(np.mean(after**2)))
    rows += [("layers", len(layers), nan), ("angles", len(used), nan), ("realisations", n, nan),
             ("rmsLogResidualBefore", rms_before, nan), ("rmsLogResidualAfter", rms_after, nan),
             ("meanMuOverLawBefore", float(np.mean(np.exp(before))), nan),
             ("meanMuOverLawAfter", float(np.mean(np.exp(after))), nan)]
    for a, acc in angles:
        rows.append(("accelerationRatio_theta%g" % a, acc, nan))
    write_csv(os.path.join(args.out, "highInertia.csv"), ["quantity", "value", "error"],
              [(k, float(v), float(e)) for k, v, e in rows])
    import re
    with open(args.coefficients) as f:
        text = f.read()
    for key, value, e in zip(free, best, err):
        text, k = re.subn(r"^(\s*%s\s+)[^;\n]+;[^\n]*$" % key,
                          lambda m, v=value, e=e: "%s%.6g;%s// +- %.2g, bin/demChute.py fit "
                          "(chute, %d angles, %d realisations)" % (
                              m.group(1), v, " "*max(1, 11 - len("%.6g;" % v)), e,
                              len(used), n), text, flags=re.M)
        if k != 1:
            raise SystemExit("demChute: fit: %s: no single line '%s value;'" % (
                args.coefficients, key))
    with open(os.path.join(args.out, "granularCoefficients"), "w") as f:
        f.write(text)
    print("demChute: fit over %d bulk layers of %d chutes: %s (realisations: sd %s over %d; "
          "Jacobian %s); rms ln(mu_DEM/mu_law) %.4f -> %.4f" % (
              len(layers), len(used),
              ", ".join("%s = %.4f +- %.4f" % (k, v, e) for k, v, e in zip(free, best, err)),
              " / ".join("%.4f" % v for v in sd), n, " / ".join("%.4f" % v for v in jac_err),
              rms_before, rms_after))
    written = "highInertia.csv, granularCoefficients"
    if len(slips) == len(used) and len(slips) >= 2:
        b, e = write_bed_slip(os.path.join(args.out, "bedSlip"), slips,
                              "bin/demChute.py fit " + " ".join(args.dirs))
        print("demChute: the bed's slip length over %d steady chutes: %.4g +- %.2g m (%.3f d)"
              % (len(slips), b, e, b/slips[0][3]))
        written += ", bedSlip"
    else:
        print("demChute: fit: no bedSlip written: %d of the %d steady chutes have a slipLength "
              "(analyse them again) and two or more are needed" % (len(slips), len(used)))
    print("demChute: wrote %s/%s" % (args.out, written))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    a = sub.add_parser("analyse")
    a.add_argument("runs", nargs="+")
    a.add_argument("--t-start", type=float, default=0.0)
    a.add_argument("--coefficients", action="append")
    a.add_argument("--out")
    f = sub.add_parser("fit")
    f.add_argument("dirs", nargs="+")
    f.add_argument("--coefficients", required=True)
    f.add_argument("--out", required=True)
    f.add_argument("--max-acceleration", type=float, default=0.03,
                   help="leave out chutes whose mean acceleration exceeds this fraction of "
                        "g sin(theta) (default 0.03)")
    f.add_argument("--free", default="mu_inf,I_o",
                   help="the coefficients fitted (of %s; default mu_inf,I_o)" % ", ".join(FREE))
    r = sub.add_parser("run")
    r.add_argument("--angles", default="10,11,12,13,14")
    r.add_argument("--seeds", default="1,2,3")
    r.add_argument("--config", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "demCore", "cases", "chute.toml"))
    r.add_argument("--out", required=True)
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--t-start", type=float, default=4.0)
    r.add_argument("--demcore")
    r.add_argument("--law", action="append", help="NAME=FILE, the law beside the DEM")
    r.add_argument("--coefficients", help="the dictionary whose mu_inf, I_o the fit replaces")
    r.add_argument("--max-acceleration", type=float, default=0.03)
    r.add_argument("--free", default="mu_inf,I_o")
    args = ap.parse_args(argv)
    {"analyse": command_analyse, "fit": command_fit, "run": command_run}[args.command](args)


if __name__ == "__main__":
    main()
