#!/usr/bin/python3
"""Check of verification case 1 (simple shear at imposed pressure).

In every cell: the computed shear stress |tau| = rho_bulk nu du/dy (OpenFOAM's
Newtonian stress with the model's nu) divided by p must equal the friction
coefficient of the paper's law at the computed I, p*, pg*, Bo, evaluated here
independently of src/rheologyCore (tutorials/tools/paperRheology.py), with
the paper's shear rate gammaDot = 1/2 du/dy. Relative error < 1e-6. Also:
the model's written I and mu fields against the same reference, and the
velocity profile is linear (uniform shear).
"""
import os
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "tools"))
import foamFields as ff          # noqa: E402
import paperRheology as pr       # noqa: E402

TOL = 1e-6

dataset = sys.argv[1]
case = here
coeffs = os.path.join(case, "constant", "granularCoefficients")
c = {key: ff.read_dict_scalar(coeffs, key) for key in pr.APPENDIX}
tp = os.path.join(case, "constant", "transportProperties")
mat = os.path.join(case, "constant", "material")
d = ff.read_dict_scalar(tp, "d")
rho_p = ff.read_dict_scalar(tp, "rho_particle")
k = ff.read_dict_scalar(tp, "k")
g = ff.read_dict_scalar(tp, "g")
rho_bulk = ff.read_dict_scalar(tp, "solidFraction")*rho_p
sigma = ff.read_dict_scalar(mat, "sigma")
theta = ff.read_dict_scalar(tp, "contactAngle")
with open(mat) as f:
    wet = "cohesion        on" in f.read()
m = pr.Material(d, rho_p, k, g, pr.capillary_force(sigma, theta, d))

t = ff.latest_time(case)
y = ff.read_field(case, t, "C")[:, 1]
n = len(y)
U = ff.read_field(case, t, "U", n)[:, 0]
nu = ff.read_field(case, t, "nu", n)
p = ff.read_field(case, t, "p", n)
with open(os.path.join(case, t, "p")) as f:
    if "[0 2 -2 0 0 0 0]" in f.read():   # kinematic p (stock pimpleFoam)
        p = p*rho_bulk
written = os.path.exists(os.path.join(case, t, "I"))
I_model = ff.read_field(case, t, "I", n) if written else np.ones(n)
mu_model = ff.read_field(case, t, "mu", n) if written else np.ones(n)

order = np.argsort(y)
y, U, nu, p = y[order], U[order], nu[order], p[order]
I_model, mu_model = I_model[order], mu_model[order]
dudy = np.gradient(U, y)    # exact for a linear profile

worst = 0.0
worst_fields = 0.0
for i in range(n):
    tau = rho_bulk*nu[i]*dudy[i]
    I, ps, pgs, Bo = m.numbers(0.5*dudy[i], p[i])
    mu_ref = pr.friction(I, ps, pgs, Bo, c, cohesion=wet)
    worst = max(worst, abs(tau/p[i]/mu_ref - 1.0))
    if written:
        worst_fields = max(worst_fields, abs(mu_model[i]/mu_ref - 1.0),
                           abs(I_model[i]/I - 1.0))
linearity = np.max(np.abs(dudy/np.mean(dudy) - 1.0))
I0, ps0, pgs0, Bo0 = m.numbers(0.5*np.mean(dudy), np.mean(p))

print("simpleShear %s: t = %s, %d cells, p = %.6g Pa, du/dy = %.6g 1/s"
      % (dataset, t, n, np.mean(p), np.mean(dudy)))
print("  I = %.6g, p* = %.6g, pg* = %.6g, Bo = %.6g, mu_ref = %.10g"
      % (I0, ps0, pgs0, Bo0, pr.friction(I0, ps0, pgs0, Bo0, c,
                                         cohesion=wet)))
print("  max relative error of |tau|/p against mu(I): %.3e (tolerance %g)"
      % (worst, TOL))
if written:
    print("  max relative error of the written I, mu fields: %.3e"
          % worst_fields)
else:
    print("  no output fields asked for (the model's stress-only path)")
print("  max deviation of du/dy from uniform: %.3e" % linearity)
ok = worst < TOL and worst_fields < TOL and linearity < 1e-6 \
    and np.all(np.abs(p/100.0 - 1.0) < 1e-9)
print("  max |p/100 Pa - 1|: %.3e" % np.max(np.abs(p/100.0 - 1.0)))
print("  %s" % ("PASS" if ok else "FAIL"))
sys.exit(0 if ok else 1)
