#!/usr/bin/python3
"""Unit test of bin/demCollapseRheology.py (the collapse DEM's local
rheology) against hand computations on synthetic snapshots (no DEM run):

1. deposit: the kernel has unit mass: one particle's mass m summed over the
   nodes times h^2 is m, and a contact's stress f (x) b summed over the
   nodes times h^2 W is f (x) b (the virial), for a branch along x and along
   z; to 2e-3: the node sum (h = w/2) is a quadrature of the kernel, whose
   cut at 3 w falls between nodes (measured 1.1e-3 below 1; a kernel
   without the renormalisation would be 1.1e-2 below).
2. A simple shear on a square lattice (spacing a = d = 2 mm in x and z, one
   sphere deep, W = a; 60 x 14 free spheres on a row of fixed ones): the
   velocity u_x = gamma (z - z_b), gamma = 2 /s, and per sphere three
   contacts with the sphere below, behind and beside it (branches (0,0,a),
   (a,0,0), (0,a,0)) whose forces give the contact stress (1/a^2)
   [[F, 0, T], [0, F, 0], [T, 0, F]] per unit volume ... i.e. p = F/a^2,
   tau = |T|/a^2 with T = -0.3 F: mu = 0.3 exactly wherever the kernel
   sees whole contacts, coaxial with D (T < 0: the force from below drags
   the upper sphere back); gammaDot (paper) = gamma/2 = 1 /s and I =
   (gamma/2) d/sqrt(p/rho_p) in the interior. Checked: the samples' median
   mu = 0.3 and coaxiality 1 to 1e-3, the median I within 1 % of the hand
   value, pg* = p/(rho_p d g) and p* = p d/k at the median, and the law's
   friction at the median sample equals paperRheology's.
3. Two realisations whose snapshot times differ are refused; so is a run
   whose geometry.type is not "collapse".
Exit 1 on a failure.
"""
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE, os.path.join(TOP, "bin"),
                os.path.join(TOP, "tutorials", "tools")]
from transferChecks import check, close, finish  # noqa: E402
import demCollapseRheology as R  # noqa: E402
import paperRheology  # noqa: E402

d = 2.0e-3
w = d
# 1. unit mass and the virial
grid = R.Grid(0.0, 0.0, 0.5*w, 41, 41)
one = R.deposit(grid, np.array([[0.02, 0.02]]), np.array([[3.0e-6]]), w)
check(abs(one.sum()*grid.h**2/3.0e-6 - 1) < 2e-3,
      "deposit: one particle's mass 3e-6 kg (got %.10g)" % (one.sum()
                                                          * grid.h**2))
W = 0.01
for b in (np.array([d, 0.0, 0.0]), np.array([0.0, 0.0, d])):
    x = np.array([[0.021, 0.0, 0.019], [0.021 - b[0], 0.0, 0.019 - b[2]]])
    f = np.array([[0.4, 0.0, -0.1]])
    _, _, _, c = R.snapshot_fields(
        grid, x, np.zeros((2, 3)), np.ones(2)*1e-6, np.array([True, True]),
        np.array([0]), f, b[None, :], w, W)
    got = c.sum(axis=(0, 1))*grid.h**2*W
    want = (f[0][:, None]*b[None, :]).reshape(9)
    check(np.allclose(got, want, rtol=2e-3, atol=1e-15),
          "the virial of one contact, branch %s: %s (want %s)"
          % (b.tolist(), np.round(got, 12).tolist(),
             np.round(want, 12).tolist()))


def lattice_run(path, t_list=(0.1, 0.2), geometry="collapse"):
    """The sheared lattice of section 2 as a snapshots.h5."""
    a, nx, nz = d, 60, 14
    rho_p, gamma, F = 2000.0, 2.0, 0.01
    T = -0.3*F
    m = rho_p*math.pi*d**3/6
    xs, kinds = [], []
    for k in range(nz + 1):          # k = 0: the fixed bed row
        for i in range(nx):
            xs.append([(i + 0.5)*a, 0.5*a, (k + 0.5)*a])
            kinds.append(0 if k else 1)
    xs = np.array(xs)
    kinds = np.array(kinds, dtype=np.int32)
    n = len(xs)
    z_b = 0.5*a
    v = np.zeros((n, 3))
    v[:, 0] = gamma*(xs[:, 2] - z_b)
    v[kinds != 0] = 0.0
    ci, force, branch = [], [], []
    for q in range(nx, n):           # every free sphere
        ci += [q, q, q]
        force += [[T, 0.0, F], [F, 0.0, T], [0.0, F, 0.0]]
        branch += [[0.0, 0.0, a], [a, 0.0, 0.0], [0.0, a, 0.0]]
    with h5py.File(path, "w") as f:
        par = f.create_group("parameters")
        for key, value in (("geometry.type", geometry),
                           ("geometry.slabLength", nx*a),
                           ("geometry.slabDepth", a),
                           ("particles.meanDiameter", d),
                           ("particles.density", rho_p),
                           ("physics.gravity", 9.81),
                           ("contact.normalStiffness", 120.0)):
            par.attrs[key] = value
        p = f.create_group("particles")
        p["kind"] = kinds
        p["mass"] = np.full(n, m)
        p["radius"] = np.full(n, 0.5*d)
        s = f.create_group("snapshots")
        for j, t in enumerate(t_list):
            g = s.create_group("%06d" % j)
            g.attrs["time"] = t
            g["position"] = xs
            g["velocity"] = v
            g["contact_i"] = np.array(ci, dtype=np.int32)
            g["contact_j"] = np.array(ci, dtype=np.int32)
            g["contact_force"] = np.array(force)
            g["contact_branch"] = np.array(branch)
    return dict(p=F/a**2, rho_p=rho_p, gamma=gamma)


with tempfile.TemporaryDirectory() as tmp:
    # 2. the sheared lattice
    run = os.path.join(tmp, "lattice.h5")
    hand = lattice_run(run)
    runs, times = R.load_runs([run], 0.0, 1.0)
    samples, mat = R.ensemble_samples(runs, times, None, 0.4)
    # the interior: whole contacts in the kernel (3 w from the top)
    inner = samples["z"] < 14*d - 3*w
    mu = float(np.median(samples["mu"][inner]))
    coax = float(np.median(samples["coaxial"][inner]))
    I_hand = 0.5*hand["gamma"]*d/math.sqrt(hand["p"]/hand["rho_p"])
    I_med = float(np.median(samples["I"][inner]))
    check(inner.sum() > 100 and abs(mu - 0.3) < 1e-3 and abs(coax - 1) < 1e-3,
          "sheared lattice: median mu %.6f (0.3), coaxiality %.6f (1) over "
          "%d interior samples" % (mu, coax, int(inner.sum())))
    check(abs(I_med/I_hand - 1) < 0.01,
          "sheared lattice: median I %.6g, by hand (gamma/2) d/sqrt(p/rho_p)"
          " = %.6g" % (I_med, I_hand))
    k = int(np.argsort(samples["I"][inner])[inner.sum()//2])
    p_k = samples["pgStar"][inner][k]*hand["rho_p"]*d*9.81
    check(close(samples["pStar"][inner][k], p_k*d/120.0, 1e-9),
          "p* = p d/k at the median sample (p %.5g Pa)" % p_k)
    one = {key: samples[key][inner][k:k + 1] for key in ("I", "pStar",
                                                          "pgStar")}
    law = R.law(one, paperRheology.APPENDIX)[0]
    want = paperRheology.friction(one["I"][0], one["pStar"][0],
                                  one["pgStar"][0], 0.0)
    check(close(law, want, 1e-12), "the law at the median sample: %.8g "
          "(paperRheology %.8g)" % (law, want))
    # 3. refusals
    other = os.path.join(tmp, "other.h5")
    lattice_run(other, t_list=(0.1, 0.3))
    try:
        R.load_runs([run, other], 0.0, 1.0)
        refused = False
    except SystemExit as e:
        refused = "differ" in str(e)
    check(refused, "realisations with other snapshot times are refused")
    silo = os.path.join(tmp, "silo.h5")
    lattice_run(silo, geometry="silo")
    try:
        R.load_runs([silo], 0.0, 1.0)
        refused = False
    except SystemExit as e:
        refused = "not a collapse" in str(e)
    check(refused, "a run that is not a collapse is refused")
finish()
