#!/usr/bin/python3
"""Unit test of bin/demSilo.py against hand computations (no DEM run):

A synthetic snapshots.h5: a simple cubic fill of n_x x n_y x n_z spheres of
diameter d (spacing d: phi = pi/6 exactly in the interior region, whose
bounds fall on lattice planes), W_s = n_x d, slab depth W = n_y d, plus a
floor of fixed (kind 1) spheres above z = 0 and one parked fixed sphere far
below (both ignored). Snapshot k (every dt) has its top k layers moved below
the floor (free, z < 0: discharged), so
  m(t_k) = n_x n_y (n_z - k) m_p / W,   rho_b = pi/6 rho_p,
  H0 = m0/(rho_b W_s) = n_z d,  fillHeight(t_k) = (n_z - k) d,
  dischargeRate = n_x n_y m_p/(W dt) exactly (a straight line: error 0,
  flatness 0); the window from the first sample with 5 % gone (k = 3 of
  n_z = 50: 6 %) to the last with m >= m0 2 D/H0 (D = 2 d, 8 %: k <= 46).
The wall time from log.txt's 'completed' line; --rates' row; a collapse
run and a clogged silo (nothing leaves) refused with their reason;
outlet_state on a layer of the lattice over the slot (hand values below).
Exit 1 on a failure.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(os.path.dirname(os.path.dirname(HERE)), "bin")]
import demSilo  # noqa: E402
import siloDischarge  # noqa: E402
from transferChecks import check, close, finish  # noqa: E402

TOP = os.path.dirname(os.path.dirname(HERE))

d, nx, ny, nz, dt, rho = 2e-3, 12, 4, 50, 0.01, 2000.0
Ws, W, D = nx*d, ny*d, 2*d
mp = rho*math.pi/6*d**3
grid = np.array([[(i + 0.5)*d, (j + 0.5)*d, (k + 0.5)*d]
                 for k in range(nz) for j in range(ny) for i in range(nx)])
n = len(grid)
fixed = np.array([[(i + 0.5)*d, 0.5*d, 0.5*d] for i in range(5)]
                 + [[0.5*d, 0.5*d, -1.0]])
# (the bed spheres sit inside the fill's lattice: kind 1, so not counted)


def write_run(tmp, gtype="silo", clogged=False, steps=nz):
    with h5py.File(os.path.join(tmp, "snapshots.h5"), "w") as f:
        par = f.create_group("parameters")
        for key, val in (("geometry.type", gtype), ("geometry.siloWidth", Ws),
                         ("geometry.outletWidth", D),
                         ("geometry.slabDepth", W),
                         ("particles.meanDiameter", d),
                         ("particles.density", rho),
                         ("contact.normalStiffness", 120.0),
                         ("run.snapshotInterval", dt)):
            par.attrs[key] = val
        f["particles/kind"] = np.array([0]*n + [1]*len(fixed), dtype=np.int8)
        f["particles/radius"] = np.full(n + len(fixed), 0.5*d)
        f["particles/mass"] = np.full(n + len(fixed), mp)
        for k in range(steps):
            p = np.vstack([grid, fixed])
            if not clogged:
                gone = p[:n, 2] > (nz - k)*d   # the top k layers left
                p[:n][gone, 2] = -0.05 - p[:n][gone, 2]
            g = f.create_group("snapshots/%08d" % k)
            g.attrs["time"] = k*dt
            g["position"] = p
    with open(os.path.join(tmp, "log.txt"), "w") as f:
        f.write("preparation: ... 12.5 s wall\n"
                "completed at t = 0.39 s, 39000 steps, 40 snapshots, 321.5 s wall\n")


with tempfile.TemporaryDirectory() as tmp:
    write_run(tmp)
    s, out = demSilo.analyse(tmp)
    check(out == os.path.join(tmp, "silo"), "default output folder RUN/silo")
    check(close(s["packingFraction"], math.pi/6),
          "packing fraction of the simple cubic interior: pi/6 (%.8f)"
          % s["packingFraction"])
    check(close(s["rhoBulk"], math.pi/6*rho), "rho_b = pi/6 rho_p = %.6g (%.6g)"
          % (math.pi/6*rho, s["rhoBulk"]))
    check(close(s["fillHeight"], nz*d), "H0 = n_z d = %g m (%.10g)"
          % (nz*d, s["fillHeight"]))
    Q = nx*ny*mp/(W*dt)
    check(close(s["dischargeRate"], Q), "dischargeRate = n_x n_y m_p/(W dt) "
          "= %.8g kg/(m s) (%.8g)" % (Q, s["dischargeRate"]))
    check(abs(s["dischargeRateError"]) < 1e-9*Q and abs(s["flatness"]) < 1e-9,
          "a straight line: error %.2e, flatness %.2e"
          % (s["dischargeRateError"], s["flatness"]))
    check(close(s["windowStart"], 3*dt) and close(s["windowEnd"], 46*dt)
          and s["windowSamples"] == 44,
          "window k = 3 .. 46 (5 %% gone .. fill 2 D): %g .. %g s, %d samples"
          % (s["windowStart"], s["windowEnd"], s["windowSamples"]))
    check(close(s["m0"], n*mp/W), "m0 = n m_p/W (fixed spheres not counted)")
    check(close(s["wallTime"], 321.5), "wallTime from log.txt's completed line")
    check(s["freeParticles"] == n and close(s["endTime"], (nz - 1)*dt)
          and close(s["snapshotInterval"], dt) and close(s["siloWidth"], Ws)
          and close(s["outletWidth"], D) and close(s["slabDepth"], W),
          "freeParticles, endTime, snapshotInterval, siloWidth, outletWidth, "
          "slabDepth")
    rows = list(csv.DictReader(open(os.path.join(out, "discharge.csv"))))
    check(len(rows) == nz and list(rows[0].keys()) ==
          ["time", "massInside", "fillHeight"],
          "discharge.csv: time,massInside,fillHeight, one row per snapshot")
    check(all(close(float(r["massInside"]), nx*ny*(nz - k)*mp/W, 1e-7)
              and close(float(r["fillHeight"]), (nz - k)*d, 1e-7)
              for k, r in enumerate(rows)),
          "massInside = n_x n_y (n_z - k) m_p/W, fillHeight = (n_z - k) d")
    summ = {r["quantity"]: float(r["value"])
            for r in csv.DictReader(open(os.path.join(out, "summary.csv")))}
    need = ["dischargeRate", "dischargeRateError", "rateFirstHalf",
            "rateSecondHalf", "flatness", "windowStart", "windowEnd",
            "windowSamples", "outletWidth", "m0", "siloWidth", "fillHeight",
            "rhoBulk", "meanDiameter", "particleDensity", "normalStiffness",
            "slabDepth", "endTime", "snapshotInterval", "wallTime"]
    check(all(k in summ for k in need) and close(summ["dischargeRate"], Q, 1e-7),
          "summary.csv holds the spec's quantities")
    # the same rate through siloDischarge.py's own command on discharge.csv
    t, m = siloDischarge.read_discharge(os.path.join(out, "discharge.csv"))
    q2 = siloDischarge.discharge_rate(t, m, D, nz*d)["dischargeRate"]
    check(close(q2, Q, 1e-7), "siloDischarge.py rate on discharge.csv agrees")
    # the command line with --out and --rates (twice: one header)
    rates = os.path.join(tmp, "rates.csv")
    for _ in range(2):
        r = subprocess.run([sys.executable, os.path.join(TOP, "bin", "demSilo.py"),
                            tmp, "--out", os.path.join(tmp, "o2"), "--rates",
                            rates], capture_output=True, text=True)
    check(r.returncode == 0 and "dischargeRate" in r.stdout
          and os.path.exists(os.path.join(tmp, "o2", "summary.csv")),
          "the command writes --out and prints the rate: %s" % r.stdout.strip())
    lines = open(rates).read().splitlines()
    check(len(lines) == 3 and lines[0].startswith("outletWidth,dischargeRate")
          and close(float(lines[1].split(",")[1]), Q, 1e-7),
          "--rates: a header and one row per call")

with tempfile.TemporaryDirectory() as tmp:
    write_run(tmp, gtype="collapse")
    try:
        demSilo.analyse(tmp)
        check(False, "a collapse run is refused")
    except RuntimeError as e:
        check("not a silo run" in str(e), "a collapse run is refused: %s" % e)
with tempfile.TemporaryDirectory() as tmp:
    write_run(tmp, clogged=True)
    try:
        demSilo.analyse(tmp)
        check(False, "a clogged silo is refused")
    except siloDischarge.DischargeError as e:
        check("never discharged" in str(e), "a clogged silo (nothing leaves) "
              "is refused: %s" % e)
with tempfile.TemporaryDirectory() as tmp:
    write_run(tmp)
    os.remove(os.path.join(tmp, "log.txt"))
    r = subprocess.run([sys.executable, os.path.join(TOP, "bin", "demSilo.py"),
                        tmp], capture_output=True, text=True)
    check(r.returncode == 1 and "log.txt" in r.stderr,
          "an unfinished run (no log line) is an error: %s" % r.stderr.strip())

# outlet_state: 8 free spheres centred on the floor's plane over the slot
# (x = W_s/2 + (-1.5, -0.5, 0.5, 1.5) d, y = 0.5 d, 1.5 d: a layer D x W x d
# of the simple cubic lattice), falling at 0.5 m/s; excluded: one above the
# layer (z = 0.6 d), one beside the slot, one fixed sphere in the layer.
# By hand: solid fraction 8 (pi/6 d^3)/(D W d) = pi/6 (D = 4 d, W = 2 d),
# fall speed 0.5 m/s, flux rho phi v D = 2000 (pi/6) 0.5 (8e-3) = 4.18879
Do, Wo = 4*d, 2*d
with tempfile.TemporaryDirectory() as tmp:
    xs = [0.5*Ws + c*d for c in (-1.5, -0.5, 0.5, 1.5)]
    layer = [[x, y, 0.0] for x in xs for y in (0.5*d, 1.5*d)]
    extra = [[0.5*Ws, 0.5*d, 0.6*d], [0.5*Ws + 2.5*d, 0.5*d, 0.0]]
    pos = np.array(layer + extra + [[0.5*Ws, 0.5*d, 0.0]])
    with h5py.File(os.path.join(tmp, "snapshots.h5"), "w") as f:
        par = f.create_group("parameters")
        for key, val in (("geometry.type", "silo"), ("geometry.siloWidth", Ws),
                         ("geometry.outletWidth", Do), ("geometry.slabDepth", Wo)):
            par.attrs[key] = val
        f["particles/kind"] = np.array([0]*10 + [1], dtype=np.int8)
        f["particles/radius"] = np.full(11, 0.5*d)
        f["particles/mass"] = np.full(11, mp)
        for k, t in enumerate((0.1, 0.2, 0.9)):
            g = f.create_group("snapshots/%08d" % k)
            g.attrs["time"] = t
            g["position"] = pos
            vel = np.zeros((11, 3))
            vel[:, 2] = -0.5 if t < 0.5 else -5.0  # the last one is outside the window
            g["velocity"] = vel
    o = demSilo.outlet_state(tmp, 0.05, 0.5)
    check(o["samples"] == 2, "outlet: two snapshots in the window")
    check(close(o["solidFraction"], math.pi/6), "outlet solid fraction pi/6 (%.8f)"
          % o["solidFraction"])
    check(close(o["meanFallSpeed"], 0.5), "outlet fall speed 0.5 m/s (%.8f)" % o["meanFallSpeed"])
    check(close(o["outletFlux"], 2000*math.pi/6*0.5*8e-3) and abs(o["outletFlux"] - 4.18879) < 1e-5,
          "outlet flux rho phi v D = 4.18879 kg/(m s) (%.8f)" % o["outletFlux"])

finish()
