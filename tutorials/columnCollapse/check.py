#!/usr/bin/python3
"""Post-processing and checks of a granular column collapse (Allrun).

Outputs (for scripts, e.g. a DEM comparison), in --out:
  front.csv    time,front,height,kineticEnergy,maxSpeed,area
               front  L(t) [m]: the first x (from the back wall) where
                      the depth h(x) = sum over the column of alpha dy
                      falls below hMin = d, one grain (linear between
                      cell centres)
               height max_x h(x) [m]; kineticEnergy per unit depth [J/m]
               (1/2 rho_bulk alpha |U|^2 summed); maxSpeed over cells with
               alpha > 0.5 [m/s]; area = sum alpha dx dy [m^2]
  profile.csv  x,h   the deposit h(x) at the last time [m]
  summary.csv  quantity,value: aspectRatio, L0, H0, cellSize, cells,
               finalFront (L_inf), runout (L_inf - L0), finalHeight
               (H_inf), runoutRatio ((L_inf - L0)/L0), heightRatio
               (H_inf/H0), finalHeightOverL0, stopTime, maxSpeedEnd,
               areaChange, surfaceTension, contactAngle, bondNumberGlobal
               (global_bond_number), and with the checks maxSlope

Checks (exit 1 on a failure):
  1. mass: |area(end)/area(0) - 1| < 1e-3 (MULES keeps alpha bounded and
     the column never reaches the open top)
  2. at rest: maxSpeed at the end < 2 % of sqrt(g H0), the free-fall
     velocity scale
  3. the deposit rests at the law's static friction: a layer whose free
     surface is steeper than atan(mu_s) flows, and the flow stops as soon
     as the surface is just below it, so the steepest surface slope
     -dh/dx where h > 2 d lies in [0.8, 1.05] mu_s (mu_s = mu_o of
     constant/law; 5 % for the slope of a VOF surface on the mesh)
  4. final height for a < 1.15: H_inf = H0 within 3 % (the failure does
     not reach the top of a low column: Lube et al., Phys. Rev. E 72
     (2005) 041301; Lajeunesse et al., Phys. Fluids 17 (2005) 103302)
  Checks 2-4 need a law with a static friction (smallPressure and creep
  off); with the generalized law (mu -> 0 as I -> 0, f_g at the surface)
  they are reported only.
Reported, not asserted: the runout (L_inf - L0)/L0 and H_inf/L0 against
the laws of Lube et al. 2005 (1.6 a for a < 2.3, 2.2 a^(2/3) beyond;
H_inf/L0 = a^(2/5) for a > 1.15) and Lajeunesse et al. 2005 (1.2 a for
a < 3, 1.9 a^(2/3) beyond). Their prefactors are material-dependent
(Balmforth & Kerswell, J. Fluid Mech. 538 (2005) 399) and come from grains
more frictional than mu_s = 0.32, so they bound no mu_s = 0.32 runout; they
are quoted as remembered from the papers (README).
Other modes:
  check.py --mesh COARSE FINE      runout change < 3 % on halving the cells
  check.py --compare SERIAL PAR    serial vs parallel: front history and
                                   final deposit within 1 % of L_inf
  check.py --outputs-only ...      the CSV files only (a run cut short)
  check.py --bond CSV RUN...       runs of one law at increasing sigma:
                                   CSV sigma,bondNumberGlobal,runout,
                                   runoutRatio,finalHeight; the runout
                                   must fall as Bo_g grows (cohesion)
"""
import argparse
import csv
import math
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tools"))
import foamFields  # noqa: E402

G = 9.81


def granular_property(case, key):
    return foamFields.read_dict_scalar(
        os.path.join(case, "constant", "transportProperties"), key)


def depth_profile(alpha, nx, ny, dx):
    """h(x) per cell column: blockMesh numbers cells x fastest."""
    return alpha.reshape(ny, nx).sum(axis=0)*dx


def front_position(x, h, h_min):
    """The end of the deposit that is connected to the back wall: the
    first x (from x = 0) where h falls below h_min, linear between cell
    centres (grains or VOF debris thrown ahead are not the front)."""
    below = np.nonzero(h < h_min)[0]
    if len(below) == 0:
        return float(x[-1])
    i = below[0]
    if i == 0:
        return 0.0
    return float(x[i - 1] + (x[i] - x[i - 1])*(h[i - 1] - h_min)
                 / (h[i - 1] - h[i]))


def switch_off(path, key):
    """True when the law file sets the switch KEY off (no, false, off)."""
    with open(path) as f:
        m = re.search(r"^\s*" + key + r"\s+(\w+)\s*;", f.read(), re.M)
    if not m:
        raise RuntimeError("%s: no switch '%s'" % (path, key))
    return m.group(1) in ("off", "no", "false", "n", "none")


def creeping_law(case):
    law = os.path.join(case, "constant", "law")
    return not (switch_off(law, "smallPressure") and switch_off(law, "creep"))


def law_coefficient(case, key):
    """A coefficient of constant/law, or of the granularCoefficients file
    it includes."""
    for name in ("law", "granularCoefficients"):
        try:
            return foamFields.read_dict_scalar(
                os.path.join(case, "constant", name), key)
        except (RuntimeError, OSError):
            continue
    raise RuntimeError("no coefficient '%s' in constant/law" % key)


def read_summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        return {r["quantity"]: float(r["value"]) for r in csv.DictReader(f)}


def read_front(folder):
    with open(os.path.join(folder, "front.csv")) as f:
        rows = list(csv.DictReader(f))
    return (np.array([float(r["time"]) for r in rows]),
            np.array([float(r["front"]) for r in rows]))


def scaling_laws(a):
    """(L_inf - L0)/L0 of Lube et al. 2005 and of Lajeunesse et al. 2005."""
    lube = 1.6*a if a < 2.3 else 2.2*a**(2.0/3.0)
    lajeunesse = 1.2*a if a < 3 else 1.9*a**(2.0/3.0)
    return lube, lajeunesse


def global_bond_number(sigma, theta_deg, d, rho_b, H0, g=G):
    """Bo_g = f_c_max/(p_mean d^2), f_c_max = 2 pi (d/2) sigma cos(theta)
    (equal spheres of the mean diameter d), p_mean = rho_b g H0/2 the mean
    hydrostatic pressure of the column at rest (physics.md: the global Bond
    number uses the mean pressure of the whole bed). The continuum's
    (analyse) and the DEM's (bin/demCollapse.py: its rho_b = phi rho_p and
    H0 = A0/L0, so rho_b H0 is the column's sphere mass per unit area and
    length)."""
    f_c_max = 2*math.pi*0.5*d*sigma*math.cos(theta_deg*math.pi/180)
    return f_c_max/(0.5*rho_b*g*H0*d*d)


def collapse_outputs(out, rows, x, L0, H0, cell_size, cells):
    """Write front.csv, profile.csv (the last row's h at x) and summary.csv
    of a collapse into out; rows: dicts of time, front, height,
    kineticEnergy, maxSpeed, area, h. The continuum's (analyse) and the
    DEM's (bin/demCollapse.py) outputs, so both have the same definitions.
    Returns the summary (dict)."""
    os.makedirs(out, exist_ok=True)
    keys = ["time", "front", "height", "kineticEnergy", "maxSpeed", "area"]
    with open(os.path.join(out, "front.csv"), "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join("%.8g" % r[k] for k in keys) + "\n")
    with open(os.path.join(out, "profile.csv"), "w") as f:
        f.write("x,h\n")
        for xi, hi in zip(x, rows[-1]["h"]):
            f.write("%.8g,%.8g\n" % (xi, hi))
    end = rows[-1]
    # stop: the first time after the kinetic energy's maximum when it is
    # below 1 % of that maximum
    ke = [r["kineticEnergy"] for r in rows]
    i_max = int(np.argmax(ke))
    stop = next((r["time"] for r in rows[i_max + 1:]
                 if r["kineticEnergy"] < 0.01*ke[i_max]), float("nan"))
    runout = end["front"] - L0
    summary = dict(
        aspectRatio=H0/L0, L0=L0, H0=H0, cellSize=cell_size, cells=cells,
        finalFront=end["front"], runout=runout, finalHeight=end["height"],
        runoutRatio=runout/L0, heightRatio=end["height"]/H0,
        finalHeightOverL0=end["height"]/L0, stopTime=stop,
        maxSpeedEnd=end["maxSpeed"],
        areaChange=end["area"]/rows[0]["area"] - 1)
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("quantity,value\n")
        for k, v in summary.items():
            f.write("%s,%.8g\n" % (k, v))
    return summary


def analyse(case, aspect, out, checks=True):
    geo = foamFields.read_geometry(case)
    nx, ny, dx = int(geo["NX"]), int(geo["NY"]), geo["DX"]
    L0, H0 = geo["L0"], geo["H0"]
    d = granular_property(case, "d")
    rho_b = granular_property(case, "rhoBulk")
    x = (np.arange(nx) + 0.5)*dx
    n = nx*ny

    rows = []
    times = foamFields.time_directories(case)
    for t in times:
        alpha = foamFields.read_field(case, t, "alpha.granular", n)
        if t == times[0] or not os.path.exists(os.path.join(case, t, "U")):
            U = np.zeros((n, 3))
        else:
            U = foamFields.read_field(case, t, "U", n)
        h = depth_profile(alpha, nx, ny, dx)
        speed2 = (U**2).sum(axis=1)
        granular = alpha > 0.5
        rows.append(dict(
            time=float(t), front=front_position(x, h, d), height=h.max(),
            kineticEnergy=0.5*rho_b*(alpha*speed2).sum()*dx*dx,
            maxSpeed=math.sqrt(speed2[granular].max()) if granular.any()
            else 0.0,
            area=alpha.sum()*dx*dx, h=h))

    summary = collapse_outputs(out, rows, x, L0, H0, dx, n)
    end = rows[-1]
    sigma = foamFields.read_dict_scalar(
        os.path.join(case, "constant", "sigma"), "sigma")
    theta = granular_property(case, "contactAngle")
    summary["bondNumberGlobal"] = global_bond_number(sigma, theta, d, rho_b,
                                                     H0)
    with open(os.path.join(out, "summary.csv"), "a") as f:
        f.write("surfaceTension,%.8g\n" % sigma)
        f.write("contactAngle,%.8g\n" % theta)
        f.write("bondNumberGlobal,%.8g\n" % summary["bondNumberGlobal"])

    a = H0/L0
    if not checks:
        print("outputs in %s (no checks)" % out)
        return 0
    if abs(a - aspect) > 1e-9*aspect:
        print("check: geometry gives a = %g, expected %g" % (a, aspect))
        return 1
    failures = 0

    def verdict(ok, text):
        nonlocal failures
        failures += 0 if ok else 1
        print("%s %s" % ("PASS" if ok else "FAIL", text))

    print("column collapse a = %g: L0 = %g m, H0 = %g m, %d cells of %g m"
          % (a, L0, H0, n, dx))
    print("  t_end = %g s, stop (KE < 1%% of its maximum) at t = %g s"
          % (end["time"], summary["stopTime"]))
    verdict(abs(summary["areaChange"]) < 1e-3,
            "mass: area change %.2e (limit 1e-3)" % summary["areaChange"])
    v_scale = math.sqrt(G*H0)
    static_law = not creeping_law(case)
    rest = ("at rest: max speed %.3g m/s = %.2g %% of sqrt(g H0)"
            % (end["maxSpeed"], 100*end["maxSpeed"]/v_scale))
    if static_law:
        verdict(end["maxSpeed"] < 0.02*v_scale, rest + " (limit 2 %)")
    else:
        print("REPORT " + rest)
    print("  global Bond number Bo_g = %.3g (sigma = %g N/m)"
          % (summary["bondNumberGlobal"], sigma))
    if not static_law:
        print("REPORT the law creeps (smallPressure or creep on: mu -> 0 as"
              " I -> 0 or at the surface): no rest state or static slope"
              " to assert")
    x_p, h_p = x, end["h"]
    slope = -np.gradient(h_p, x_p)
    thick = h_p > 2*d
    max_slope = float(slope[thick].max())
    mu_s = law_coefficient(case, "mu_o")
    summary["maxSlope"] = max_slope
    if static_law:
        verdict(0.8*mu_s <= max_slope <= 1.05*mu_s,
                "deposit slope: steepest -dh/dx = %.3f = %.2f mu_s (allowed"
                " 0.8 .. 1.05)" % (max_slope, max_slope/mu_s))
    else:
        print("REPORT deposit slope: steepest -dh/dx = %.3f = %.2f mu_o"
              % (max_slope, max_slope/mu_s))
    if a < 1.15 and not static_law:
        print("REPORT final height H_inf/H0 = %.4f (real grains: 1 for"
              " a < 1.15)" % summary["heightRatio"])
    elif a < 1.15:
        err = summary["heightRatio"] - 1
        verdict(abs(err) < 0.03,
                "final height H_inf/H0 = %.4f (1 for a < 1.15; limit 3 %%)"
                % summary["heightRatio"])
    else:
        print("REPORT final height H_inf/L0 = %.3f, Lube 2005 a^(2/5) ="
              " %.3f (%.2f of it)" % (summary["finalHeightOverL0"],
                                     a**0.4,
                                     summary["finalHeightOverL0"]/a**0.4))
    lube, laj = scaling_laws(a)
    print("REPORT runout (L_inf - L0)/L0 = %.3f: %.2f of Lube 2005 (%.2f),"
          " %.2f of Lajeunesse 2005 (%.2f)"
          % (summary["runoutRatio"], summary["runoutRatio"]/lube, lube,
             summary["runoutRatio"]/laj, laj))
    with open(os.path.join(out, "summary.csv"), "a") as f:
        f.write("maxSlope,%.8g\n" % max_slope)
    print("check: %d failure(s); outputs in %s" % (failures, out))
    return 1 if failures else 0


def mesh_study(coarse, fine):
    c, f = read_summary(coarse), read_summary(fine)
    change = abs(c["runout"] - f["runout"])/f["runout"]
    front = abs(c["finalFront"] - f["finalFront"])/f["finalFront"]
    height = abs(c["finalHeight"] - f["finalHeight"])/f["finalHeight"]
    print("mesh study a = %g: dx %g -> %g m" % (c["aspectRatio"],
                                               c["cellSize"], f["cellSize"]))
    print("  runout L_inf - L0: %.5f -> %.5f m (change %.2f %%)"
          % (c["runout"], f["runout"], 100*change))
    print("  front L_inf: change %.2f %%, final height: change %.2f %%"
          % (100*front, 100*height))
    ok = change < 0.03
    print("%s runout change %.2f %% (limit 3 %%)"
          % ("PASS" if ok else "FAIL", 100*change))
    return 0 if ok else 1


def compare(serial, parallel):
    ts, fs = read_front(serial)
    tp, fp = read_front(parallel)
    if len(ts) < 3 or len(ts) != len(tp) or np.max(np.abs(ts - tp)) > 1e-9:
        print("FAIL serial and parallel wrote different times (or fewer"
              " than 3): %d and %d" % (len(ts), len(tp)))
        return 1
    s, p = read_summary(serial), read_summary(parallel)
    diff = np.max(np.abs(fs - fp))/s["finalFront"]
    dh = abs(s["finalHeight"] - p["finalHeight"])/s["finalHeight"]
    ok = diff < 0.01 and dh < 0.01
    print("%s serial vs parallel: front history max difference %.2e of"
          " L_inf, final height %.2e (limit 1e-2)"
          % ("PASS" if ok else "FAIL", diff, dh))
    return 0 if ok else 1


def bond_study(csv_path, folders):
    rows = sorted((read_summary(f) for f in folders),
                  key=lambda r: r["bondNumberGlobal"])
    with open(csv_path, "w") as f:
        f.write("bondNumberGlobal,runout,runoutRatio,finalHeight\n")
        for r in rows:
            f.write("%.6g,%.6g,%.6g,%.6g\n" % (
                r["bondNumberGlobal"], r["runout"], r["runoutRatio"],
                r["finalHeight"]))
    print("runout against the global Bond number (a = %g):"
          % rows[0]["aspectRatio"])
    for r in rows:
        print("  Bo_g %7.3f  (L_inf - L0)/L0 %.3f  H_inf %.4f m"
              % (r["bondNumberGlobal"], r["runoutRatio"], r["finalHeight"]))
    ok = all(b["runout"] < a["runout"] for a, b in zip(rows, rows[1:]))
    print("%s the runout falls as Bo_g grows" % ("PASS" if ok else "FAIL"))
    return 0 if ok else 1


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", nargs="?", default=".")
    ap.add_argument("--aspect", type=float)
    ap.add_argument("--out")
    ap.add_argument("--outputs-only", action="store_true",
                    help="write the CSV files, assert nothing")
    ap.add_argument("--mesh", nargs=2, metavar=("COARSE", "FINE"))
    ap.add_argument("--compare", nargs=2, metavar=("SERIAL", "PARALLEL"))
    ap.add_argument("--bond", nargs="+", metavar=("CSV", "RUN"))
    args = ap.parse_args()
    if args.mesh:
        return mesh_study(*args.mesh)
    if args.compare:
        return compare(*args.compare)
    if args.bond:
        return bond_study(args.bond[0], args.bond[1:])
    if args.aspect is None or args.out is None:
        ap.error("give --aspect and --out (or --mesh / --compare)")
    return analyse(args.case, args.aspect, args.out,
                   not args.outputs_only)


if __name__ == "__main__":
    sys.exit(main())
