#!/usr/bin/python3
"""Discharge of a flat-bottomed slot silo, the one definition that the DEM
(bin/demSilo.py) and the continuum (tutorials/silo) both use (issue 14).

    bin/siloDischarge.py rate DISCHARGE.csv --outlet-width D [--out DIR]
        [--start-fraction 0.05] [--min-fill-over-width 2]
    bin/siloDischarge.py beverloo RATES.csv --diameter d --rho-bulk RHO
        [--g 9.81]

Quantities (per unit length of the slot, i.e. per metre of slab depth):
  massInside m(t) [kg/m]: the granular mass above the silo's floor (z > 0),
      per metre of depth. DISCHARGE.csv has the columns time,massInside and
      optionally fillHeight (the mean height of the material, m/(rho_b W)).
  dischargeRate Q [kg/(m s)]: minus the least-squares slope of m(t) over the
      window in which the flow is established and the fill is high:
        from the first sample with m <= (1 - startFraction) m0 (the first
        5 % discharged: the start transient, when the outlet opens),
        to the last sample with m >= m0 * minFillOverWidth * D / H0, i.e.
        while the mean fill height H0 m/m0 is at least minFillOverWidth
        outlet widths (default 2: Beverloo's regime is a fill above about
        the outlet width; CHOICE: twice that, so the end of the window stays
        clear of the emptying regime). m0 is the first sample's mass and
        H0 the initial mean fill height (--fill-height).
  dischargeRateError: the standard error of that slope from the fit's
      residuals, times sqrt((1 + r1)/(1 - r1)) with r1 the lag-1
      autocorrelation of the residuals (clipped to [0, 0.95]): neighbouring
      samples of a discharge are correlated (the DEM's flux fluctuates on
      the time of a few grains' passage), so the white-noise error alone is
      too small.
  rateFirstHalf, rateSecondHalf, flatness: the slopes over the two halves
      of the window and flatness = (second - first)/Q: a rate that does not
      depend on the fill has |flatness| small (Beverloo; the issue's "flat in
      time while the fill is high").

Beverloo's law for a slot of width D (2-D, per unit length):
      Q = C rho_b sqrt(g) (D - k d)^(3/2)
  fitted as Q^(2/3) = s (D - k d), a straight line in D: slope s =
  (C rho_b sqrt(g))^(2/3), intercept -s k d, so C = s^(3/2)/(rho_b sqrt g)
  and k = -intercept/(s d). Unweighted least squares; the errors of C and k
  follow from the line's covariance by the delta method. RATES.csv has the
  columns outletWidth,dischargeRate (others ignored). At least three widths.

`rate` writes DIR/summary.csv (quantity,value: dischargeRate,
dischargeRateError, rateFirstHalf, rateSecondHalf, flatness, windowStart,
windowEnd, windowSamples, outletWidth, m0) and prints it; `beverloo` prints
`Beverloo: C = ... +- ..., k = ... +- ...`.
"""
import argparse
import csv
import math
import os
import sys


class DischargeError(Exception):
    pass


def read_discharge(path):
    """time and massInside columns of DISCHARGE.csv (sorted by time)."""
    try:
        with open(path) as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise DischargeError("cannot read '%s': %s" % (path, e))
    if not rows or "time" not in rows[0] or "massInside" not in rows[0]:
        raise DischargeError("'%s': need the columns time,massInside (found %s)"
                             % (path, ",".join(rows[0].keys()) if rows else "no rows"))
    data = sorted((float(r["time"]), float(r["massInside"])) for r in rows)
    return [t for t, _ in data], [m for _, m in data]


def line_fit(x, y):
    """Least-squares y = a + b x: (a, b, residuals, cov(a,b) matrix)."""
    n = len(x)
    if n < 3:
        raise DischargeError("a line fit needs at least 3 points, got %d" % n)
    mx, my = sum(x)/n, sum(y)/n
    sxx = sum((xi - mx)**2 for xi in x)
    if sxx <= 0.0:
        raise DischargeError("a line fit needs at least two distinct x")
    sxy = sum((xi - mx)*(yi - my) for xi, yi in zip(x, y))
    b = sxy/sxx
    a = my - b*mx
    res = [yi - a - b*xi for xi, yi in zip(x, y)]
    s2 = sum(r*r for r in res)/(n - 2)
    var_b = s2/sxx
    var_a = s2*(1.0/n + mx*mx/sxx)
    cov_ab = -mx*s2/sxx
    return a, b, res, [[var_a, cov_ab], [cov_ab, var_b]]


def lag1_autocorrelation(res):
    n = len(res)
    c0 = sum(r*r for r in res)
    if n < 3 or c0 <= 0.0:
        return 0.0
    return sum(res[i]*res[i + 1] for i in range(n - 1))/c0


def discharge_rate(times, mass, outlet_width, fill_height=None,
                   start_fraction=0.05, min_fill_over_width=2.0):
    """The rate and its window (see the module's text). fill_height H0 is
    the initial mean fill height [m]; needed for the window's end."""
    if len(times) != len(mass) or len(times) < 5:
        raise DischargeError("need at least 5 samples of (time, massInside)")
    if not outlet_width > 0.0:
        raise DischargeError("outlet width %g m: must be > 0" % outlet_width)
    if fill_height is None or not fill_height > 0.0:
        raise DischargeError("initial fill height %s: must be > 0" % fill_height)
    m0 = mass[0]
    if not m0 > 0.0:
        raise DischargeError("the first sample's massInside %g must be > 0" % m0)
    m_start = (1.0 - start_fraction)*m0
    m_end = m0*min_fill_over_width*outlet_width/fill_height
    if m_end >= m_start:
        raise DischargeError(
            "fill height %g m is below %g outlet widths (%g m) plus the start "
            "transient: no window in which the fill is high"
            % (fill_height, min_fill_over_width, outlet_width))
    i0 = next((i for i, m in enumerate(mass) if m <= m_start), None)
    if i0 is None:
        raise DischargeError("the silo never discharged %g %% of its mass"
                             % (100*start_fraction))
    i1 = max((i for i, m in enumerate(mass) if m >= m_end), default=-1)
    t, m = times[i0:i1 + 1], mass[i0:i1 + 1]
    if len(t) < 6:
        raise DischargeError("only %d samples between %g and %g kg/m: write "
                             "snapshots more often" % (len(t), m_start, m_end))
    _, b, res, cov = line_fit(t, m)
    r1 = min(0.95, max(0.0, lag1_autocorrelation(res)))
    err = math.sqrt(cov[1][1])*math.sqrt((1.0 + r1)/(1.0 - r1))
    half = len(t)//2
    q1 = -line_fit(t[:half + 1], m[:half + 1])[1]
    q2 = -line_fit(t[half:], m[half:])[1]
    q = -b
    return dict(dischargeRate=q, dischargeRateError=err, rateFirstHalf=q1,
                rateSecondHalf=q2, flatness=(q2 - q1)/q if q != 0 else float("nan"),
                windowStart=t[0], windowEnd=t[-1], windowSamples=len(t),
                outletWidth=outlet_width, m0=m0)


def beverloo_fit(widths, rates, diameter, rho_bulk, g=9.81):
    """C, k and their errors from Q^(2/3) = s (D - k d) (see the module)."""
    if len(widths) < 3:
        raise DischargeError("Beverloo's fit needs at least three outlet widths, got %d"
                             % len(widths))
    if any(q <= 0.0 for q in rates):
        raise DischargeError("every discharge rate must be > 0: %s" % rates)
    y = [q**(2.0/3.0) for q in rates]
    a, s, _, cov = line_fit(widths, y)
    if s <= 0.0:
        raise DischargeError("the rate does not grow with the outlet width (slope %g)" % s)
    scale = rho_bulk*math.sqrt(g)
    C = s**1.5/scale
    k = -a/(s*diameter)
    dC_ds = 1.5*s**0.5/scale
    dk_da, dk_ds = -1.0/(s*diameter), a/(s*s*diameter)
    var_C = dC_ds**2*cov[1][1]
    var_k = dk_da**2*cov[0][0] + dk_ds**2*cov[1][1] + 2*dk_da*dk_ds*cov[0][1]
    return dict(C=C, CError=math.sqrt(max(var_C, 0.0)), k=k,
                kError=math.sqrt(max(var_k, 0.0)), slope=s, intercept=a,
                widths=len(widths))


def write_summary(out, summary):
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "summary.csv"), "w") as f:
        f.write("quantity,value\n")
        for k, v in summary.items():
            f.write("%s,%.8g\n" % (k, v))


def read_summary(folder):
    """folder/summary.csv (quantity,value) as a dict of floats: what
    write_summary wrote."""
    with open(os.path.join(folder, "summary.csv")) as f:
        return {r["quantity"]: float(r["value"]) for r in csv.DictReader(f)}


def write_discharge(out, times, mass, fill_height=None):
    """DISCHARGE.csv in out: time,massInside[,fillHeight]."""
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "discharge.csv"), "w") as f:
        f.write("time,massInside" + (",fillHeight" if fill_height else "") + "\n")
        for i, (t, m) in enumerate(zip(times, mass)):
            f.write("%.8g,%.8g" % (t, m))
            if fill_height:
                f.write(",%.8g" % fill_height[i])
            f.write("\n")


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("rate")
    r.add_argument("discharge")
    r.add_argument("--outlet-width", type=float, required=True)
    r.add_argument("--fill-height", type=float, required=True,
                   help="initial mean fill height H0 [m]")
    r.add_argument("--out")
    r.add_argument("--start-fraction", type=float, default=0.05)
    r.add_argument("--min-fill-over-width", type=float, default=2.0)
    b = sub.add_parser("beverloo")
    b.add_argument("rates")
    b.add_argument("--diameter", type=float, required=True)
    b.add_argument("--rho-bulk", type=float, required=True)
    b.add_argument("--g", type=float, default=9.81)
    a = ap.parse_args(argv)
    try:
        if a.command == "rate":
            t, m = read_discharge(a.discharge)
            s = discharge_rate(t, m, a.outlet_width, a.fill_height,
                               a.start_fraction, a.min_fill_over_width)
            if a.out:
                write_summary(a.out, s)
            for k, v in s.items():
                print("%s,%.8g" % (k, v))
        else:
            with open(a.rates) as f:
                rows = list(csv.DictReader(f))
            D = [float(x["outletWidth"]) for x in rows]
            Q = [float(x["dischargeRate"]) for x in rows]
            s = beverloo_fit(D, Q, a.diameter, a.rho_bulk, a.g)
            print("Beverloo: C = %.4g +- %.2g, k = %.3g +- %.2g (%d widths)"
                  % (s["C"], s["CError"], s["k"], s["kError"], s["widths"]))
    except (DischargeError, OSError, KeyError, ValueError) as e:
        print("siloDischarge: ERROR: %s" % e, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
