#!/usr/bin/python3
"""Checks of the inclined-plane cases (verification cases 2 to 5).

    check.py bagnold|fullLaw              the latest time against the reference
    check.py LAW --compare DIR            the latest time against DIR (case 5)
    check.py LAW --table FILES...         the refinement table (case 4)

Reference profiles (test code, independent of src/rheologyCore and of the
solver). A steady layer on a slope theta has tau = rho_b g sin(theta)(h - y)
and p = rho_b g cos(theta)(h - y), so mu = tau/p = tan(theta) at every depth.
With the paper's shear rate gammaDot = 1/2 du/dy (physics.md section 2),
I = gammaDot d/sqrt(p/rho_p) and du/dy = 2 I(y) sqrt(p(y)/rho_p)/d.

  bagnold: mu_I(I) = tan(theta) gives one I_theta = I_o (tan - mu_o)/(mu_inf -
    tan) and the analytic profile
        u(y) = 4/3 I_theta/d sqrt(rho_b g cos/rho_p) (h^1.5 - (h - y)^1.5)
  fullLaw: at each depth solve mu(I, p*, pg*, Bo) = tan(theta) for I (the
    law, tools/paperRheology.py, increases monotonically with I, from 0 at
    I = 0 because of f_q to mu_inf f_g f_p f_c as I -> inf: a root exists
    where that supremum exceeds tan(theta), which is asserted at every depth),
    then integrate du/dy by adaptive quadrature (scipy.integrate.quad).

Asserted: RMS(u - u_ref) over the cells < 1% of the reference surface
velocity; p hydrostatic (max deviation < 1e-6 of the bed pressure); the run
steady (change between the last two written times < 1e-6 of the surface
velocity).
"""
import math
import os
import re
import sys

import numpy as np
from scipy import integrate, optimize

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tools"))
import foamFields as ff          # noqa: E402
import paperRheology as pr       # noqa: E402

RMS_TOL = 0.01
P_TOL = 1e-6
STEADY_TOL = 1e-6
PARALLEL_TOL = 1e-6


def switches(path):
    with open(path) as f:
        text = f.read()
    on = {}
    for key in ("softness", "smallPressure", "creep", "cohesion"):
        m = re.search(r"^\s*" + key + r"\s+(\w+)\s*;", text, re.M)
        on[key] = m.group(1) in ("on", "yes", "true")
    return on


class Layer:
    def __init__(self, case):
        const = os.path.join(case, "constant")
        layer = os.path.join(const, "layer")
        tp = os.path.join(const, "transportProperties")
        self.theta = math.radians(ff.read_dict_scalar(layer, "theta"))
        self.g = ff.read_dict_scalar(layer, "gravity")
        self.h = ff.read_dict_scalar(layer, "depth")
        d = ff.read_dict_scalar(tp, "d")
        rho_p = ff.read_dict_scalar(tp, "rho_particle")
        k = ff.read_dict_scalar(tp, "k")
        self.rho_b = ff.read_dict_scalar(tp, "solidFraction")*rho_p
        sigma = ff.read_dict_scalar(os.path.join(const, "law"), "sigma")
        angle = ff.read_dict_scalar(tp, "contactAngle")
        self.m = pr.Material(d, rho_p, k, self.g,
                             pr.capillary_force(sigma, angle, d))
        coeffs = os.path.join(const, "granularCoefficients")
        self.c = {key: ff.read_dict_scalar(coeffs, key)
                  for key in pr.APPENDIX}
        self.on = switches(os.path.join(const, "law"))
        self.tan = math.tan(self.theta)

    def pressure(self, y):
        return self.rho_b*self.g*math.cos(self.theta)*(self.h - y)

    def friction(self, I, p):
        _, ps, pgs, Bo = self.m.numbers(0.0, p)
        return pr.friction(I, ps, pgs, Bo, self.c, **self.on)

    def inertial_number(self, y):
        """I with mu(I, p(y)) = tan(theta); asserts that it exists."""
        p = self.pressure(y)
        sup = self.friction(1e12, p)
        if not sup > self.tan:
            raise SystemExit(
                "FAIL: no steady layer at y = %g (depth %g): the largest"
                " friction %.6g <= tan(theta) = %.6g"
                % (y, self.h - y, sup, self.tan))
        f = lambda logI: self.friction(math.exp(logI), p) - self.tan
        return math.exp(optimize.brentq(f, math.log(1e-40), math.log(1e12),
                                        xtol=1e-14, rtol=1e-15))

    def dudy(self, y):
        p = self.pressure(y)
        if p <= 0:
            return 0.0
        I = self.inertial_number(y)
        return 2.0*I*math.sqrt(p/self.m.rho)/self.m.d

    def reference(self, y, law):
        if law == "bagnold":
            c = self.c
            I = c["I_o"]*(self.tan - c["mu_o"])/(c["mu_inf"] - self.tan)
            a = 4.0/3.0*I/self.m.d*math.sqrt(
                self.rho_b*self.g*math.cos(self.theta)/self.m.rho)
            return a*(self.h**1.5 - (self.h - np.asarray(y))**1.5)
        u = []
        for yi in y:
            val, _ = integrate.quad(self.dudy, 0.0, yi, epsabs=1e-13,
                                    epsrel=1e-11, limit=200)
            u.append(val)
        return np.array(u)


def latest_two(case):
    times = ff.time_directories(case)
    times = [t for t in times if float(t) > 0]
    if len(times) < 2:
        raise SystemExit("FAIL: need two written times in " + case)
    return times[-2], times[-1]


def solution(case, time):
    y = ff.read_field(case, time, "C")[:, 1]
    n = len(y)
    U = ff.read_field(case, time, "U", n)
    order = np.argsort(y)
    return y[order], U[order, 0], ff.read_field(case, time, "p", n)[order]


def check(case, law):
    L = Layer(case)
    t_prev, t = latest_two(case)
    y, u, p = solution(case, t)
    n = len(y)
    u_prev = ff.read_field(case, t_prev, "U", n)[np.argsort(y), 0]
    u_ref = L.reference(y, law)
    u_surface = float(L.reference([L.h], law)[0])
    rms = math.sqrt(np.mean((u - u_ref)**2))/u_surface
    maxerr = np.max(np.abs(u - u_ref))/u_surface
    p_ref = np.array([L.pressure(yi) for yi in y])
    p_err = np.max(np.abs(p - p_ref))/L.pressure(0.0)
    steady = np.max(np.abs(u - u_prev))/u_surface
    I_bed, I_top = L.inertial_number(y[0]), L.inertial_number(y[-1])

    print("inclinedPlane %s: %d cells, t = %s, theta = %.4g deg, h = %g m"
          % (law, n, t, math.degrees(L.theta), L.h))
    print("  reference surface velocity %.6g m/s; I from %.4g (bed cell)"
          " to %.4g (top cell)" % (u_surface, I_bed, I_top))
    print("  RMS error %.4e, max error %.4e of the surface velocity"
          " (tolerance %g)" % (rms, maxerr, RMS_TOL))
    print("  pressure: max |p - rho_b g cos(theta)(h - y)| = %.3e of the"
          " bed pressure (tolerance %g)" % (p_err, P_TOL))
    print("  steadiness: max change over the last %s s = %.3e of the"
          " surface velocity (tolerance %g)"
          % (float(t) - float(t_prev), steady, STEADY_TOL))
    print("RESULT %s %d %.6e %.6e" % (law, n, rms, maxerr))
    ok = rms < RMS_TOL and p_err < P_TOL and steady < STEADY_TOL
    print("  %s" % ("PASS" if ok else "FAIL"))
    return ok


def compare(case, law, other):
    """The reconstructed parallel result against the serial one (the same
    cell numbering: reconstructPar restores the serial order)."""
    t = ff.latest_time(case)
    ref = os.path.join(case, other)
    t_ref = ff.latest_time(ref)
    p_ref = ff.read_field(ref, t_ref, "p")
    n = len(p_ref)
    u_ref = ff.read_field(ref, t_ref, "U", n)[:, 0]
    u = ff.read_field(case, t, "U", n)[:, 0]
    p = ff.read_field(case, t, "p", n)
    du = ff.max_relative_difference(u_ref, u)
    dp = ff.max_relative_difference(p_ref, p)
    print("inclinedPlane %s: parallel (2 ranks) at t = %s vs serial at t = %s"
          % (law, t, t_ref))
    print("  max relative difference: U %.3e, p %.3e (tolerance %g)"
          % (du, dp, PARALLEL_TOL))
    ok = float(t) == float(t_ref) and du < PARALLEL_TOL and dp < PARALLEL_TOL
    print("  %s" % ("PASS" if ok else "FAIL"))
    return ok


def table(files):
    rows = []
    for name in files:
        with open(name) as f:
            for line in f:
                if line.startswith("RESULT"):
                    _, law, n, rms, maxerr = line.split()
                    rows.append((int(n), float(rms), float(maxerr)))
    rows.sort()
    print("| cells | dy/d | RMS error / u_s | max error / u_s | order (RMS) |")
    print("|---|---|---|---|---|")
    ok = len(rows) >= 2
    for i, (n, rms, maxerr) in enumerate(rows):
        order = ""
        if i > 0:
            n0, rms0 = rows[i - 1][0], rows[i - 1][1]
            order = "%.2f" % (math.log(rms0/rms)/math.log(n/n0))
            ok = ok and rms < rms0
        print("| %d | %.3g | %.3e | %.3e | %s |"
              % (n, 20.0/n, rms, maxerr, order))
    print("  error falls with the cell size: %s" % ("PASS" if ok else "FAIL"))
    return ok


if __name__ == "__main__":
    law = sys.argv[1]
    if law not in ("bagnold", "fullLaw"):
        raise SystemExit("check.py: law must be bagnold or fullLaw")
    if len(sys.argv) > 2 and sys.argv[2] == "--compare":
        ok = compare(here, law, sys.argv[3])
    elif len(sys.argv) > 2 and sys.argv[2] == "--table":
        ok = table(sys.argv[3:])
    else:
        ok = check(here, law)
    sys.exit(0 if ok else 1)
