#!/usr/bin/python3
"""slidingLayer check: the layer's deceleration against its momentum balance.

    check.py CASE --out DIR --mu MU --U0 U0 [--expect-ratio R] [--tol 0.03]

The layer is uniform in x, so its x momentum changes only by the bed's shear
stress: d/dt sum(rho U dy) = -tau_bed. A Coulomb material on a no-slip bed
carries tau_bed = mu p_bed, p_bed = g (m_granular + m_air) (the open top is at
p = 0), so the granular phase's mean velocity
    <U>(t) = sum(alpha U dy)/sum(alpha dy)
falls at the rate a = R mu g (m_granular + m_air)/m_granular, R = 1, until it
stops at t = U0/a. With interFoam's alpha-weighted face viscosity at the bed
(wallStress blended) the bed stress is alpha_bed mu p_bed instead: R = the
bed cell's alpha (0.4 for a 2 mm layer in a 5 mm cell).
Asserted: the slope of <U>(t) fitted over U0 > <U> > 0.2 U0 within tol of
-a, and the time at which <U> first falls below 0.02 U0 within tol (plus one
write interval) of 0.98 U0/a. Writes DIR/velocity.csv (t, U_mean) and
DIR/summary.csv (quantity,value).
"""
import argparse
import csv
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tools"))
import foamFields  # noqa: E402

G = 9.81


def rho_air(case):
    text = open(os.path.join(case, "constant", "transportProperties")).read()
    air = text[text.index("\nair"):]
    return float(re.search(r"rho\s+([0-9.eE+-]+);", air).group(1))


def rho_granular(case):
    text = open(os.path.join(case, "constant", "transportProperties")).read()
    return float(re.search(r"\n    rho\s+([0-9.eE+-]+);", text).group(1))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--out", required=True)
    ap.add_argument("--mu", type=float, required=True)
    ap.add_argument("--U0", type=float, required=True)
    ap.add_argument("--expect-ratio", type=float, default=1.0)
    ap.add_argument("--tol", type=float, default=0.03)
    a = ap.parse_args()
    geo = foamFields.read_geometry(a.case)
    dy = geo["DX"]
    n_cells = int(geo["NY"])
    times = [t for t in foamFields.time_directories(a.case) if t != "0"]
    rows = []
    alpha0 = None
    for t in times:
        alpha = foamFields.read_field(a.case, t, "alpha.granular", n_cells)
        U = foamFields.read_field(a.case, t, "U", n_cells)[:, 0]
        if alpha0 is None:
            alpha0 = alpha
        m = sum(alpha)
        rows.append((float(t), sum(al*u for al, u in zip(alpha, U))/m))
    rows.insert(0, (0.0, a.U0))
    mg = rho_granular(a.case)*sum(alpha0)*dy
    ma = rho_air(a.case)*sum(1 - al for al in alpha0)*dy
    # the bed carries the air's weight too; the air's momentum (dragged
    # along or not) is below 1e-3 of the layer's (constant/transportProperties)
    accel = a.expect_ratio*a.mu*G*(mg + ma)/mg
    fit = [(t, u) for t, u in rows if 0.2*a.U0 < u < a.U0 and t > 0]
    if len(fit) < 4:
        print("slidingLayer: FAIL: %d samples with U0 > <U> > 0.2 U0"
              % len(fit))
        return 1
    n = len(fit)
    st = sum(t for t, _ in fit)/n
    su = sum(u for _, u in fit)/n
    slope = (sum((t - st)*(u - su) for t, u in fit)
             / sum((t - st)**2 for t, _ in fit))
    t_stop = next((t for t, u in rows if u < 0.02*a.U0), float("nan"))
    t_expect = 0.98*a.U0/accel
    dt_write = geo["WRITE_INTERVAL"]
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "velocity.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["t", "U_mean"])
        w.writerows(rows)
    summary = [("h", sum(alpha0)*dy), ("alphaBed", alpha0[0]),
               ("deceleration", -slope), ("expected", accel),
               ("ratioToMuG", -slope/(a.mu*G*(mg + ma)/mg)),
               ("stopTime", t_stop), ("expectedStopTime", t_expect)]
    with open(os.path.join(a.out, "summary.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["quantity", "value"])
        w.writerows(summary)
    err = -slope/accel - 1
    ok_slope = abs(err) <= a.tol
    ok_stop = abs(t_stop - t_expect) <= a.tol*t_expect + dt_write
    print("slidingLayer h = %.4g m (alpha at the bed %.3f): deceleration "
          "%.5g m/s^2, expected %.5g (%+.2f %%, tol %.0f %%): %s"
          % (summary[0][1], alpha0[0], -slope, accel, 100*err, 100*a.tol,
             "ok" if ok_slope else "FAIL"))
    print("slidingLayer stop time %.4g s, expected %.4g s: %s"
          % (t_stop, t_expect, "ok" if ok_stop else "FAIL"))
    return 0 if ok_slope and ok_stop else 1


if __name__ == "__main__":
    sys.exit(main())
