#!/usr/bin/python3
"""Unit test of bin/siloDischarge.py against hand computations:

1. A discharge at a constant rate Q0 = 2.5 kg/(m s) from m0 = 10 kg/m
   (H0 = 0.1 m, D = 0.01 m), sampled every 0.01 s with a 0.05 s start at
   rest: the window runs from m <= 9.5 (t >= 0.25) to m >= 10*2*0.01/0.1 = 2
   (t <= 3.25); the fitted rate is Q0 exactly, flatness 0, error ~0.
2. A rate that halves in the window's second half: the first and second
   half slopes are the two rates, flatness = (1.25 - 2.5)/Q < 0.
3. Beverloo: rates made with C = 0.9, k = 1.4, d = 2e-3, rho_b = 1200,
   g = 9.81 at D = 8, 12, 16, 20 mm are fitted back to C and k exactly.
4. Bad input: a fill below two outlet widths, fewer than 3 widths.
Exit 1 on a failure.
"""
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(os.path.dirname(os.path.dirname(HERE)), "bin")]
import siloDischarge as sd  # noqa: E402
from transferChecks import check, finish  # noqa: E402


# 1. constant rate, flow starts at t = 0.05
Q0, m0 = 2.5, 10.0
t = [0.01*i for i in range(420)]
m = [max(0.0, m0 - Q0*max(0.0, ti - 0.05)) for ti in t]
s = sd.discharge_rate(t, m, 0.01, 0.1)
check(abs(s["dischargeRate"] - Q0) < 1e-9, "constant rate: Q = %.12g (2.5)" % s["dischargeRate"])
check(abs(s["windowStart"] - 0.25) < 1e-9 and abs(s["windowEnd"] - 3.25) < 1e-9,
      "window %.4g..%.4g s (0.25..3.25: 5 %% discharged to a fill of 2 D)"
      % (s["windowStart"], s["windowEnd"]))
check(abs(s["flatness"]) < 1e-9 and s["dischargeRateError"] < 1e-9,
      "flat: flatness %.3g, error %.3g" % (s["flatness"], s["dischargeRateError"]))

# 2. the rate halves at t = tb: the window ends at te = tb + (m(tb) - 2)/1.25
#    with m(tb) = 10 - 2.5 (tb - 0.05); its middle (0.25 + te)/2 = tb gives
#    tb = 2.25, te = 4.25 (401 samples, the halves meet at sample 200)
m2 = []
t = [0.01*i for i in range(460)]
for ti in t:
    if ti <= 0.05:
        m2.append(m0)
    elif ti <= 2.25:
        m2.append(m0 - Q0*(ti - 0.05))
    else:
        m2.append(m0 - Q0*2.2 - 0.5*Q0*(ti - 2.25))
s2 = sd.discharge_rate(t, m2, 0.01, 0.1)
check(abs(s2["rateFirstHalf"] - Q0) < 1e-6, "first half rate %.6g (2.5)" % s2["rateFirstHalf"])
check(abs(s2["rateSecondHalf"] - 0.5*Q0) < 1e-6,
      "second half rate %.6g (1.25)" % s2["rateSecondHalf"])
check(s2["flatness"] < -0.4 and s2["dischargeRateError"] > 0.0,
      "a rate that falls is not flat: flatness %.3g, error %.3g"
      % (s2["flatness"], s2["dischargeRateError"]))

# 3. Beverloo
C, k, d, rho, g = 0.9, 1.4, 2e-3, 1200.0, 9.81
D = [8e-3, 12e-3, 16e-3, 20e-3]
Q = [C*rho*math.sqrt(g)*(w - k*d)**1.5 for w in D]
hand = C*rho*math.sqrt(g)*(0.012 - 0.0028)**1.5
check(abs(Q[1] - hand) < 1e-12 and abs(hand - 2.98498) < 1e-4,
      "Beverloo by hand at D = 12 mm: %.5g kg/(m s)" % hand)
b = sd.beverloo_fit(D, Q, d, rho, g)
check(abs(b["C"] - C) < 1e-9 and abs(b["k"] - k) < 1e-7,
      "Beverloo fit: C = %.10g (0.9), k = %.10g (1.4)" % (b["C"], b["k"]))
check(b["CError"] < 1e-6 and b["kError"] < 1e-5, "exact data: errors ~0")
# noisy data: the errors must cover the truth
Qn = [q*(1 + e) for q, e in zip(Q, (0.02, -0.015, 0.01, -0.02))]
bn = sd.beverloo_fit(D, Qn, d, rho, g)
check(abs(bn["C"] - C) < 3*bn["CError"] + 1e-12 and bn["CError"] > 0,
      "noisy: C = %.4g +- %.2g covers 0.9" % (bn["C"], bn["CError"]))
check(abs(bn["k"] - k) < 3*bn["kError"] and bn["kError"] > 0,
      "noisy: k = %.4g +- %.2g covers 1.4" % (bn["k"], bn["kError"]))

# 4. bad input
for what, call in (("fill below 2 D", lambda: sd.discharge_rate(t[:len(m)], m, 0.06, 0.1)),
                   ("two widths", lambda: sd.beverloo_fit(D[:2], Q[:2], d, rho))):
    try:
        call()
        check(False, "%s: no error" % what)
    except sd.DischargeError as e:
        check(True, "%s: '%s'" % (what, e))

finish()
