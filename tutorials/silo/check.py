#!/usr/bin/python3
"""Post-processing and checks of the slot silo (Allrun).

    check.py CASE --out DIR [--wall-time S] [--outputs-only]
    check.py --beverloo CSV RUN...      the Beverloo fit over the widths
    check.py --mesh COARSE FINE         Q on DX and DX/2
    check.py CASE --outlet T0 T1        the outlet's alpha, fall speed, flux

Outputs in DIR (the spec's, bin/siloDischarge.py's definitions):
  discharge.csv  time,massInside,fillHeight: massInside [kg/m] = the sum of
                 alpha rho_b V/DZ over the cells above the floor (cell
                 centre y > 0; the receiving region below is not inside), fillHeight =
                 massInside/(rho_b W_s)
  summary.csv    quantity,value: discharge_rate's keys (dischargeRate,
                 dischargeRateError, rateFirstHalf, rateSecondHalf,
                 flatness, windowStart, windowEnd, windowSamples,
                 outletWidth, m0), and siloWidth, fillHeight (H0), rhoBulk,
                 meanDiameter, particleDensity, normalStiffness, endTime,
                 snapshotInterval, wallTime, cellSize, cells, beverlooC
                 (C at k = 0, check 6), beverlooC15 (at k = 1.5),
                 massBalance, fillEnd
  mass.csv       time,inside,below,outflow,balance: the mass balance (below)

Checks (exit 1 on a failure):
  1. The fill starts with rho_b W_s H0 per metre (H0 on a cell face):
     |m(0)/(rho_b W_s H0) - 1| < 1e-6.
  2. Mass: inside + below the floor + out through the outlet = initial, to
     1 % of the initial mass at every sample. The outflow is the time
     integral of the outlet patch's volume flux of granular phase (a
     surfaceFieldValue function object, sum of alpha phi, every step),
     independent of the cell sums.
  3. The material leaves: at least 5 % discharged (the rate's window opens)
     and the rate is positive.
  4. Flat rate while the fill is high (Beverloo; Hagen 1852): the slopes
     of the two halves of the window differ by less than 15 % of Q
     (|flatness| < 0.15).
  5. Slower than a fluid: Q below Torricelli's rate of an inviscid liquid
     of density rho_b draining through the slot under the initial head,
     Q_T = rho_b D sqrt(2 g H0) (no contraction), the analytic upper bound
     of a material without friction.
  6. Q of the order of Beverloo's: C = Q/(rho_b sqrt(g) (D - k d)^(3/2))
     at k = 0 lies in [0.3, 3]. CHOICE k = 0: Beverloo's k d is the empty
     annulus of grains at the orifice's edge, a length the continuum does
     not have (its sweep fits k = 0 within errors: README); C at k = 1.5
     is reported (beverlooC15). The range is an order of magnitude around
     the C of real grains: C varies by up to a factor of 2 between materials about
     C ~ 0.6 (Nedderman, Statics and Kinematics of Granular Materials,
     1992, as quoted by Madrid, Darias & Pugnaloni, Powders & Grains
     2017, arXiv:1611.05277), k ~ 1.5; the free-fall arch with the
     velocity profile v(x) = sqrt(g D) sqrt(1 - (2x/D)^2) of Janda, Zuriguel & Maza (Phys.
     Rev. Lett. 108 (2012) 248001) at the bulk density gives C = pi/4. The
     continuum silo of Staron, Lagree & Popinet (Phys. Fluids 24 (2012)
     103301) recovers Beverloo's scaling with mu(I) and moves towards the
     viscous clepsydra as the friction is lowered; the project's law (mu_o
     0.16, f_g and f_q lower it further at the outlet) sits at the fast
     end (C = 1.41 +- 0.02, k = -0.2 over D = 8-20 mm: tutorials/README.md).
  7-10. With the dilatant granular phase (Allrun -dilatancy on): the solids'
     balance, the clip, the outlet's dilation and no dilation without shear
     (dilatant_checks below). Check 2 then counts the solids, rho_p alpha
     phi, and the solver's record of their outflow.
"""
import argparse
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
import foamFields  # noqa: E402

G = 9.81
BEVERLOO_K = 0.0
REPORTED_K = 1.5
C_RANGE = (0.3, 3.0)
FLATNESS_LIMIT = 0.15
MASS_LIMIT = 0.01
SOLIDS_CLIP_LIMIT = 0.01


def project_bin():
    top = os.environ.get("GRANULAR_PROJECT",
                         os.path.join(HERE, "..", ".."))
    return os.path.join(top, "bin")


sys.path.insert(0, project_bin())
import siloDischarge  # noqa: E402


def outlet_flux(case):
    """(times, volume flux of granular phase out of the outlet [m^3/s])
    from the surfaceFieldValue function object outletFlux (every step)."""
    base = os.path.join(case, "postProcessing", "outletFlux")
    if not os.path.isdir(base):
        raise RuntimeError("no %s: the controlDict's function object "
                           "outletFlux did not run" % base)
    t, q = [], []
    for start in sorted(os.listdir(base), key=float):
        with open(os.path.join(base, start, "surfaceFieldValue.dat")) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                a, b = line.split()[:2]
                t.append(float(a))
                q.append(float(b))
    return np.array(t), np.array(q)


def dilatant(case):
    """True when the run had the dilatant granular phase on (the solver
    writes alphaSolid = alpha phi and postProcessing/dilatancy)."""
    return os.path.isdir(os.path.join(case, "postProcessing", "dilatancy"))


def solids_log(case):
    """The dilatant phase's solids balance (granularInterFoam,
    postProcessing/dilatancy/<start>/solids.dat): arrays time, mass,
    discharged, clipped, balance [kg of the one-cell-thick mesh]."""
    base = os.path.join(case, "postProcessing", "dilatancy")
    rows = []
    for start in sorted(os.listdir(base), key=float):
        with open(os.path.join(base, start, "solids.dat")) as f:
            for line in f:
                if line.startswith("#") or not line.strip():
                    continue
                rows.append([float(x) for x in line.split()[:5]])
    if not rows:
        raise RuntimeError("%s: no rows in solids.dat" % base)
    a = np.array(rows)
    return a[:, 0], a[:, 1], a[:, 2], a[:, 3], a[:, 4]


def dilatant_checks(case, mat, geo, verdict):
    """Checks 7-10, with the dilatant granular phase on (-dilatancy on):
      7. The solids' transport conserves their mass: the solver's balance
         (mass + discharged - clipped)/mass(0) - 1 (solids.dat, every step)
         within 1e-9: the flux c moves with is the one rhoPhi carries and
         the boundary's outflow is that flux.
      8. The clip c >= 0 (dilatantGranularPhase.H) adds less than 1 % of
         the initial mass (SOLIDS_CLIP_LIMIT).
      9. The outlet dilates: the mean solid fraction alpha phi of the
         first cell row over the slot (t = 0.1 s .. the end) is below 0.8
         of the fill's phi_0 = rho_b/rho_p (the DEM's is 0.57-0.65 of its
         settled one at 11-20 mm, README) and above the law's phi_min
         (dilatancyCoefficients). Without dilation (or with the option off
         in the solver) the slot runs full at phi_0 and this fails.
     10. Dilation needs shear: the flat bottom's stagnant corners (the
         cells within 0.1 W_s of a side wall and 3 cells of the floor, the
         dead zones of a flat-bottomed silo) keep phi within 1 % of phi_0
         at the last written time (a rate law without gammaDot, or one
         driven by the pressure alone, dilates them: p is lowest at the
         walls' tops, not there). (The fill's top corners are no such
         test: the no-slip walls shear them from the start, and they
         dilate to phi_max, 4 % below the DEM's fill of 0.67, by 0.02 s.)"""
    _, _, _, _, bal = solids_log(case)
    worst = float(np.max(np.abs(bal)))
    verdict(worst < 1e-9, "solids' transport: |(mass + discharged - clipped)"
            "/mass(0) - 1| <= %.1e at every step (limit 1e-9)" % worst)
    ts, mass, _, clip, _ = solids_log(case)
    frac = clip[-1]/mass[0]
    verdict(frac < SOLIDS_CLIP_LIMIT, "the clip c >= 0 added %.2e of the"
            " initial solids (limit %g)" % (frac, SOLIDS_CLIP_LIMIT))
    phi0 = mat["RHO_BULK"]/mat["RHO_PARTICLE"]
    coeffs = foamFields.read_dict_scalars(
        os.path.join(case, "constant", "dilatancyCoefficients"))
    times = [float(t) for t in foamFields.time_directories(case)]
    o = outlet_state(case, 0.1, max(times))
    sf = o["solidFraction"]
    verdict(coeffs["phi_min"] < sf < 0.8*phi0, "the outlet dilates: solid"
            " fraction %.3f over the slot (t = 0.1 .. %g s) = %.2f phi_0"
            " (allowed phi_min %.3f .. 0.8 phi_0 = %.3f)"
            % (sf, max(times), sf/phi0, coeffs["phi_min"], 0.8*phi0))
    C = foamFields.read_field(case, "0", "C")
    n = len(C)
    DX, W = geo["DX"], geo["WS"]
    dead = ((C[:, 0] < 0.1*W) | (C[:, 0] > 0.9*W)) & (C[:, 1] > 0) & \
        (C[:, 1] < 3*DX)
    last = [t for t in foamFields.time_directories(case)
            if os.path.exists(os.path.join(case, t, "solidFraction"))][-1]
    phi = foamFields.read_field(case, last, "solidFraction", n)[dead]
    dev = float(np.max(np.abs(phi/phi0 - 1)))
    verdict(dev < 0.01, "no dilation without shear: phi in the stagnant"
            " corners (%d cells) at t = %s s within %.2e of phi_0 (limit"
            " 0.01)" % (int(dead.sum()), last, dev))


def outlet_state(case, t0, t1):
    """The continuum's state in the outlet, averaged over the written times
    t0 <= t <= t1: the cells of the first row above the floor over the slot
    (centre |x - W_s/2| < D/2, 0 < y < DX). Returns granularFraction (the
    mean alpha: 1 where the slot runs full of material at rho_b),
    meanFallSpeed (the mean of -U_y [m/s]) and outletFlux (sum rho_b alpha
    (-U_y) DX [kg/(m s)] over the row, against dischargeRate). As
    bin/demSilo.py's outlet_state for the DEM: the DEM's solid fraction
    there over its bulk one is the dilation the incompressible VOF lacks."""
    geo = foamFields.read_geometry(case)
    mat = foamFields.read_dict_scalars(os.path.join(case, "constant", "material"))
    W, D, DX = geo["WS"], geo["D"], geo["DX"]
    rho_b = mat["RHO_BULK"]
    rho_p = mat["RHO_PARTICLE"]
    dil = dilatant(case)
    C = foamFields.read_field(case, "0", "C")
    n = len(C)
    row = (np.abs(C[:, 0] - 0.5*W) < 0.5*D) & (C[:, 1] > 0.0) & (C[:, 1] < DX)
    if not row.any():
        raise RuntimeError("%s: no cell centre over the slot in 0 < y < DX" % case)
    frac, speed, flux, solid = [], [], [], []
    for name in foamFields.time_directories(case):
        t = float(name)
        if t < t0 or t > t1 or not os.path.exists(os.path.join(case, name, "U")):
            continue
        alpha = foamFields.read_field(case, name, "alpha.granular", n)[row]
        U = foamFields.read_field(case, name, "U", n)[row]
        # the cells' solid fraction: alpha phi (dilatant), alpha rho_b/rho_p
        c = (foamFields.read_field(case, name, "alphaSolid", n)[row]
             if dil and os.path.exists(os.path.join(case, name, "alphaSolid"))
             else alpha*rho_b/rho_p)
        frac.append(float(alpha.mean()))
        speed.append(float(-U[:, 1].mean()))
        solid.append(float(c.mean()))
        flux.append(float((rho_p*c*(-U[:, 1])).sum()*DX))
    if not frac:
        raise RuntimeError("%s: no written time in t = %g .. %g s" % (case, t0, t1))
    return dict(granularFraction=float(np.mean(frac)),
                solidFraction=float(np.mean(solid)),
                meanFallSpeed=float(np.mean(speed)),
                outletFlux=float(np.mean(flux)), samples=len(frac))


def analyse(case, out, wall, checks):
    geo = foamFields.read_dict_scalars(os.path.join(case, "system",
                                                    "geometry"))
    mat = foamFields.read_dict_scalars(os.path.join(case, "constant",
                                                    "material"))
    W, D, H0, DZ = geo["WS"], geo["D"], geo["H0"], geo["DZ"]
    rho_b, d = mat["RHO_BULK"], mat["D_PARTICLE"]
    cy = foamFields.read_field(case, "0", "C")[:, 1]
    n = len(cy)
    area = foamFields.read_field(case, "0", "V", n)/DZ
    above = cy > 0.0
    times = foamFields.time_directories(case)
    # the mass per metre: rho_b alpha (incompressible phase), or with the
    # dilatant phase rho_p alpha phi (alphaSolid) [kg/m^3] times the area
    dil = dilatant(case)
    rho_p = mat["RHO_PARTICLE"]
    t, inside, below = [], [], []
    for name in times:
        if dil and os.path.exists(os.path.join(case, name, "alphaSolid")):
            rho = rho_p*foamFields.read_field(case, name, "alphaSolid", n)
        else:
            # (the start: c = alpha rho_b/rho_p, the solver writes no 0/)
            rho = rho_b*foamFields.read_field(case, name, "alpha.granular", n)
        t.append(float(name))
        inside.append(float((rho*area)[above].sum()))
        below.append(float((rho*area)[~above].sum()))
    t, inside, below = np.array(t), np.array(inside), np.array(below)
    fill = inside/(rho_b*W)
    siloDischarge.write_discharge(out, list(t), list(inside), list(fill))

    m_initial = rho_b*W*H0
    clipped = np.zeros_like(t)
    if dil:
        # the solver's own record of the solids' outflow through the
        # boundary (the flux it moved c with) and of the clip c >= 0
        ts, _, disc, clip, _ = solids_log(case)
        outflow = np.interp(t, np.concatenate([[0.0], ts]),
                            np.concatenate([[0.0], disc]))/DZ
        clipped = np.interp(t, np.concatenate([[0.0], ts]),
                            np.concatenate([[0.0], clip]))/DZ
    else:
        # the outflow: sum over the outlet faces of alpha phi [m^3/s], each
        # step's value times its step (the value written at the step's end)
        tf, qf = outlet_flux(case)
        dt = np.diff(np.concatenate([[0.0], tf]))
        cum = np.concatenate([[0.0], np.cumsum(qf*dt)])*rho_b/DZ
        tcum = np.concatenate([[0.0], tf])
        outflow = np.interp(t, tcum, cum)
    # the balance with what the clip c >= 0 added counted as a change of
    # the solids (balance), and the clipped mass alone (clippedMass)
    balance = (inside + below + outflow)/m_initial - 1.0
    with open(os.path.join(out, "mass.csv"), "w") as f:
        f.write("time,inside,below,outflow,balance\n")
        for row in zip(t, inside, below, outflow, balance):
            f.write("%.8g,%.8g,%.8g,%.8g,%.6g\n" % row)

    try:
        s = siloDischarge.discharge_rate(list(t), list(inside), D, H0)
    except siloDischarge.DischargeError as e:
        print("FAIL discharge rate: %s" % e)
        return 1
    q = s["dischargeRate"]
    c_bev = q/(rho_b*math.sqrt(G)*(D - BEVERLOO_K*d)**1.5)
    c_15 = q/(rho_b*math.sqrt(G)*max(D - REPORTED_K*d, 1e-12)**1.5)
    s.update(siloWidth=W, fillHeight=H0, rhoBulk=rho_b, meanDiameter=d,
             particleDensity=mat["RHO_PARTICLE"],
             normalStiffness=mat["K_NORMAL"], endTime=t[-1],
             snapshotInterval=geo["WRITE_INTERVAL"], wallTime=wall,
             cellSize=geo["DX"], cells=n, beverlooC=c_bev,
             beverlooC15=c_15,
             massBalance=float(np.max(np.abs(balance))), fillEnd=fill[-1],
             clippedMass=float(clipped[-1]/m_initial),
             dilatancy=1.0 if dil else 0.0)
    siloDischarge.write_summary(out, s)

    print("slot silo: W_s = %g m, D = %g m, H0 = %g m, %d cells (%g m),"
          " rho_b = %g kg/m^3, d = %g m, %g s simulated, %g s wall"
          % (W, D, H0, n, geo["DX"], rho_b, d, t[-1], wall))
    print("  Q = %.4g +- %.2g kg/(m s) over t = %.3g .. %.3g s (%d samples),"
          " halves %.4g / %.4g, flatness %+.3f; fill at the end %.4g m"
          % (q, s["dischargeRateError"], s["windowStart"], s["windowEnd"],
             s["windowSamples"], s["rateFirstHalf"], s["rateSecondHalf"],
             s["flatness"], fill[-1]))
    print("  Beverloo C at k = %g: %.3f, at k = %g: %.3f"
          % (BEVERLOO_K, c_bev, REPORTED_K, c_15))
    print("  mass balance: max |inside + below + out - initial|/initial ="
          " %.2e%s" % (float(np.max(np.abs(balance))),
                       "; the clip c >= 0 added %.2e of the initial mass"
                       % (clipped[-1]/m_initial) if dil else ""))
    if not checks:
        print("outputs in %s (no checks)" % out)
        return 0
    passed = []

    def verdict(ok, text):
        passed.append(bool(ok))
        print(("PASS " if ok else "FAIL ") + text)

    e0 = inside[0]/m_initial - 1.0
    verdict(abs(e0) < 1e-6, "initial fill %.6g kg/m = rho_b W_s H0 %.6g"
            " (relative %.1e, limit 1e-6)" % (inside[0], m_initial, e0))
    worst = float(np.max(np.abs(balance)))
    verdict(worst < MASS_LIMIT, "mass: inside + below + out through the"
            " outlet = initial within %.2e (limit %g); out at the end"
            " %.4g kg/m" % (worst, MASS_LIMIT, outflow[-1]))
    verdict(q > 0 and inside[-1] < 0.95*inside[0],
            "the silo discharges: %.1f %% out at t = %g s"
            % (100*(1 - inside[-1]/inside[0]), t[-1]))
    verdict(abs(s["flatness"]) < FLATNESS_LIMIT,
            "flat rate: |flatness| = %.3f (limit %g)"
            % (abs(s["flatness"]), FLATNESS_LIMIT))
    q_t = rho_b*D*math.sqrt(2*G*H0)
    verdict(q < q_t, "slower than a fluid: Q = %.3g of Torricelli's"
            " rho_b D sqrt(2 g H0) = %.4g kg/(m s) (limit 1)" % (q/q_t, q_t))
    verdict(C_RANGE[0] <= c_bev <= C_RANGE[1],
            "Q = %.4g kg/(m s) of Beverloo's order: C = %.3f at k = %g"
            " (allowed %g .. %g)" % (q, c_bev, BEVERLOO_K, *C_RANGE))
    if dil:
        dilatant_checks(case, mat, geo, verdict)
    failures = passed.count(False)
    print("check: %d failure(s); outputs in %s" % (failures, out))
    return 1 if failures else 0


def beverloo(csv_path, folders):
    rows = sorted((siloDischarge.read_summary(f) for f in folders),
                  key=lambda r: r["outletWidth"])
    with open(csv_path, "w") as f:
        f.write("outletWidth,dischargeRate,dischargeRateError,flatness,"
                "wallTime\n")
        for r in rows:
            f.write("%.6g,%.6g,%.4g,%.4g,%.4g\n" % (
                r["outletWidth"], r["dischargeRate"],
                r["dischargeRateError"], r["flatness"], r["wallTime"]))
    D = [r["outletWidth"] for r in rows]
    Q = [r["dischargeRate"] for r in rows]
    print("slot silo, Q against the outlet width:")
    for r in rows:
        print("  D %5.1f mm (D/d %4.1f)  Q %.4g +- %.2g kg/(m s)  flatness"
              " %+.3f  wall %.0f s" % (
                  1e3*r["outletWidth"], r["outletWidth"]/r["meanDiameter"],
                  r["dischargeRate"], r["dischargeRateError"], r["flatness"],
                  r["wallTime"]))
    try:
        b = siloDischarge.beverloo_fit(D, Q, rows[0]["meanDiameter"],
                                       rows[0]["rhoBulk"])
    except siloDischarge.DischargeError as e:
        print("FAIL Beverloo fit: %s" % e)
        return 1
    print("Beverloo: C = %.4g +- %.2g, k = %.3g +- %.2g (%d widths)"
          % (b["C"], b["CError"], b["k"], b["kError"], b["widths"]))
    with open(csv_path, "a") as f:
        f.write("# Beverloo C = %.6g +- %.3g, k = %.6g +- %.3g\n"
                % (b["C"], b["CError"], b["k"], b["kError"]))
    ok = all(b2 > a2 for a2, b2 in zip(Q, Q[1:]))
    print("%s Q grows with D" % ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


def mesh_study(coarse, fine):
    c = siloDischarge.read_summary(coarse)
    f = siloDischarge.read_summary(fine)
    change = (c["dischargeRate"] - f["dischargeRate"])/f["dischargeRate"]
    print("mesh study D = %g m: cells %g -> %g m (%d -> %d cells)"
          % (c["outletWidth"], c["cellSize"], f["cellSize"], c["cells"],
             f["cells"]))
    print("  Q %.4g +- %.2g -> %.4g +- %.2g kg/(m s): change %+.2f %%;"
          " wall %.0f -> %.0f s" % (
              c["dischargeRate"], c["dischargeRateError"],
              f["dischargeRate"], f["dischargeRateError"], 100*change,
              c["wallTime"], f["wallTime"]))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--out")
    ap.add_argument("--wall-time", type=float, default=float("nan"))
    ap.add_argument("--outputs-only", action="store_true")
    ap.add_argument("--beverloo", nargs="+", metavar=("CSV", "RUN"))
    ap.add_argument("--mesh", nargs=2, metavar=("COARSE", "FINE"))
    ap.add_argument("--outlet", nargs=2, type=float, metavar=("T0", "T1"),
                    help="print the outlet's granular fraction, fall speed "
                         "and flux averaged over T0 <= t <= T1")
    a = ap.parse_args()
    if a.outlet:
        o = outlet_state(a.case, *a.outlet)
        print("continuum silo outlet (the first cell row over the slot, t = "
              "%g .. %g s, %d times): alpha %.3f, solid fraction %.3f, mean"
              " fall speed %.3f m/s, flux %.3f kg/(m s)"
              % (a.outlet[0], a.outlet[1], o["samples"],
                 o["granularFraction"], o["solidFraction"],
                 o["meanFallSpeed"], o["outletFlux"]))
        return 0
    if a.beverloo:
        return beverloo(a.beverloo[0], a.beverloo[1:])
    if a.mesh:
        return mesh_study(*a.mesh)
    if not a.out:
        ap.error("give --out (or --beverloo / --mesh)")
    os.makedirs(a.out, exist_ok=True)
    return analyse(a.case, a.out, a.wall_time, not a.outputs_only)


if __name__ == "__main__":
    sys.exit(main())
