#!/usr/bin/python3
"""Unit test of bin/transferComparison's set-up of a collapse case (no run):

1. cell_size_for: the default 2.5 mm halved until the column holds 8 cells:
   L0 = 80, 40, 20 mm -> 2.5 mm, 19 mm (7.6 cells) -> 1.25 mm; from
   --short's 5 mm: L0 = 40 mm -> 5 mm, 39 mm (7.8 cells) -> 2.5 mm, 10 mm
   -> 1.25 mm; a non-positive L0 is an error.
2. --cases lists: dem_config finds the shipped collapseA0.5/A2/A6.toml for
   each of 0.5, 2, 6 (a mixed list sets up each), an aspect ratio without a
   file is an error; their columns get 2.5 mm cells each; --short halves a
   = 2's column to 20 mm (5 mm cells: 4 across, halved to 2.5 mm) and
   refuses a = 6's (10 mm < 6 d).
3. The shipped a = 6 case: fillHeight/columnLength = 6.1 (bed included), the
   slab at least 1.4 times the front of a runout of 20 L0 (the a = 2 DEM's
   6.8 L0 grown linearly with a), 10 mm deep, the particles at the defaults
   (no [particles] or [contact] table: the calibration's material).
4. continuum_case from a synthetic DEM summary of an a = 6 column (L0 = 20 mm,
   H0 = 118.3 mm, slab 0.6 m, phi rho_p = 1348 kg/m^3) at 2.5 mm: the mesh
   NX = 0.6/2.5e-3 = 240, NY = ceil((1.3 H0 + 0.01)/DX) = 66, the column 8
   cells wide, the setFields boxes hold L0 H0 (rows*DX full, the next row by
   its fraction) to 1e-12, the granular phase's d, rho_particle, k, rhoBulk
   and rho are the DEM's; an L0 that is not a multiple of the cell is an
   error; --bed-slip-length 1 mm writes the bed's partialSlip with
   valueFraction DX/(DX + 2 B) = 2.5/4.5 (Navier's u_w = B du/dn by hand),
   B = 0 the tutorial's noSlip. bed_slip_length: a number is taken as it
   is; the default reads tutorials/bedSlip (slipLength 1.01 mm, d 2.2 mm:
   the values written there, and 0.46 d as in README); a file without
   meanDiameter, a missing file, a negative length or one of 1 m are
   errors.
5. deposit_centre and deposit_fraction_x on a three-bin profile by hand.
6. --dem-seeds: seed_config writes the configuration with [run] seed = S
   (tomllib reads it back: seed S, every other key the original's) and
   refuses a file that sets run.seed; realisation_rows on three synthetic
   realisations by hand: the mean and sample sd of the runouts (0.10, 0.12,
   0.14 m: 0.12, 0.02), of late_runout's means, and of the final heights
   scaled to the first column's H0 (0.02 0.04/0.04, 0.022 0.04/0.042,
   0.019 0.04/0.038); --dem-seeds 1, x, 2,2 and -3 are refused with an
   error that names the option and the value.
"""
import importlib.machinery
import importlib.util
import math
import os
import re
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE, os.path.join(TOP, "bin")]
from transferChecks import check, close, finish  # noqa: E402

loader = importlib.machinery.SourceFileLoader(
    "transferComparison", os.path.join(TOP, "bin", "transferComparison"))
spec = importlib.util.spec_from_loader(loader.name, loader)
tc = importlib.util.module_from_spec(spec)
loader.exec_module(tc)


def raises_exit(fn, *args):
    """fn(*args) stops with transferComparison's fail() (SystemExit 1)."""
    try:
        fn(*args)
    except SystemExit as e:
        return e.code == 1
    return False


# 1. the default cell
for L0, want in ((0.08, 2.5e-3), (0.04, 2.5e-3), (0.02, 2.5e-3),
                 (0.019, 1.25e-3)):
    got = tc.cell_size_for(L0)
    check(close(got, want, 1e-12), "cell_size_for(L0 = %g m) = %g m (want %g:"
          " %.1f cells across)" % (L0, got, want, L0/got))
for L0, want in ((0.04, 5e-3), (0.039, 2.5e-3), (0.02, 2.5e-3), (0.01, 1.25e-3)):
    got = tc.cell_size_for(L0, tc.SHORT_CELL)
    check(close(got, want, 1e-12), "--short: cell_size_for(L0 = %g m, 5 mm) = %g m "
          "(want %g: %.1f cells across)" % (L0, got, want, L0/got))
check(raises_exit(tc.cell_size_for, 0.0), "cell_size_for(0) is an error")

# 2. the configurations of a mixed list
with tempfile.TemporaryDirectory() as tmp:
    for case, L0, cell in (("0.5", 0.08, 2.5e-3), ("2", 0.04, 2.5e-3),
                           ("6", 0.02, 2.5e-3)):
        path = tc.dem_config(case, False, tmp)
        check(os.path.basename(path) == "collapseA%s.toml" % case
              and close(tc.column_length(path), L0, 1e-12)
              and close(tc.cell_size_for(tc.column_length(path)), cell,
                        1e-12),
              "--cases %s: %s, L0 = %g m, cells %g m" % (
                  case, os.path.basename(path), L0, cell))
    check(raises_exit(tc.dem_config, "3", False, tmp),
          "--cases 3 (no collapseA3.toml) is an error")
    check(raises_exit(tc.dem_config, "6", True, tmp),
          "--short --cases 6 (a 10 mm column, below 6 d) is an error")
    short = tc.dem_config("2", True, tmp)
    check(close(tc.column_length(short), 0.02, 1e-12)
          and close(tc.cell_size_for(0.02, tc.SHORT_CELL), 2.5e-3, 1e-12),
          "--short --cases 2: the half-size column, L0 = 20 mm, 2.5 mm cells")

# 3. the shipped a = 6 configuration
import tomllib  # noqa: E402
with open(os.path.join(TOP, "demCore", "cases", "collapseA6.toml"), "rb") as f:
    cfg = tomllib.load(f)
geo = cfg["geometry"]
a = geo["fillHeight"]/geo["columnLength"]
check(5.9 < a < 6.2 and geo["type"] == "collapse" and geo["walls"] == "rough",
      "collapseA6.toml: a rough-bed collapse, fillHeight/L0 = %.3f" % a)
front = geo["columnLength"]*(1 + 20)
check(geo["slabLength"] >= 1.4*front - 1e-12,
      "collapseA6.toml: slab %g m >= 1.4 x the front of a 20 L0 runout"
      " (%.3g m)" % (geo["slabLength"], front))
check(geo["slabDepth"] == 0.01 and "particles" not in cfg
      and "contact" not in cfg,
      "collapseA6.toml: 10 mm deep, the calibration's particles and contact"
      " law (defaults)")

# 4. the continuum's set-up from a DEM summary
dem = dict(meanDiameter=2.2e-3, particleDensity=2000.0, normalStiffness=120.0,
           bulkDensity=1348.0, L0=0.02, H0=0.1183, slabLength=0.6,
           endTime=2.0000015, snapshotInterval=0.02)
cell = 2.5e-3
coefficients = os.path.join(TOP, "tutorials", "granularCoefficients")
with tempfile.TemporaryDirectory() as tmp:
    case = tc.continuum_case(os.path.join(tmp, "c"), dem, coefficients, cell)
    with open(os.path.join(case, "system", "geometry")) as f:
        g = {m.group(1): float(m.group(2)) for m in
             re.finditer(r"^(\w+)\s+([-0-9.eE+]+);", f.read(), re.M)}
    ny = math.ceil((1.3*dem["H0"] + 0.01)/cell)
    check(g["NX"] == 240 and g["NY"] == ny == 66 and close(g["LX"], 0.6)
          and close(g["DX"], cell) and close(g["L0"]/g["DX"], 8.0)
          and close(g["END_TIME"], 2.0) and close(g["H0"], dem["H0"]),
          "a = 6 mesh: NX %d, NY %d (want 240, 66), LX %g m, L0/DX = %g,"
          " end %g s" % (g["NX"], g["NY"], g["LX"], g["L0"]/g["DX"],
                         g["END_TIME"]))
    with open(os.path.join(case, "system", "setFieldsDict")) as f:
        text = f.read()
    boxes = re.findall(r"box \(([^)]*)\) \(([^)]*)\);\s*fieldValues\s*\(\s*"
                       r"volScalarFieldValue alpha.granular ([-0-9.eE+]+)",
                       text)
    area = 0.0
    for lo, hi, value in boxes:
        lo, hi = [float(v) for v in lo.split()], [float(v) for v in hi.split()]
        # the boxes start at x, y = -1 (below the mesh): the mesh's part
        area += ((hi[0] - max(lo[0], 0.0))*(hi[1] - max(lo[1], 0.0))
                 *float(value))
    check(len(boxes) == 2 and abs(area - dem["L0"]*dem["H0"]) < 1e-12,
          "the column's cells hold L0 H0 = %.8g m^2 (set: %.8g)"
          % (dem["L0"]*dem["H0"], area))
    with open(os.path.join(case, "constant", "transportProperties")) as f:
        tp = f.read()
    want = dict(d=2.2e-3, rho_particle=2000.0, k=120.0, rhoBulk=1348.0,
                rho=1348.0)
    got = {k: float(re.search(r"^\s*%s\s+([-0-9.eE+]+);" % k, tp,
                              re.M).group(1)) for k in want}
    check(all(close(got[k], v) for k, v in want.items()),
          "the granular phase has the DEM's material: %s" % got)
    bad = dict(dem, L0=0.021)
    check(raises_exit(tc.continuum_case, os.path.join(tmp, "bad"), bad,
                      coefficients, cell),
          "L0 = 21 mm on 2.5 mm cells is an error")
    # --bed-slip-length: the bed's partialSlip; a Navier slip length of
    # 1 mm on 2.5 mm cells: f = 2.5/(2.5 + 2) = 0.5555...; the default
    # leaves the tutorial's noSlip
    with open(os.path.join(case, "0", "U")) as f:
        plain = f.read()
    slip = tc.continuum_case(os.path.join(tmp, "s"), dem, coefficients, cell,
                             bed_slip=1e-3)
    with open(os.path.join(slip, "0", "U")) as f:
        text = f.read()
    m = re.search(r"^\s*bottom\s+\{ type partialSlip; valueFraction uniform "
                  r"([-0-9.eE+]+); value uniform \(0 0 0\); \}", text, re.M)
    check(m is not None and close(float(m.group(1)), 2.5/4.5, 1e-9)
          and re.search(r"^\s*bottom\s+\{ type noSlip; \}", plain, re.M)
          and close(tc.bed_slip_fraction(5e-3, 0.0), 1.0),
          "bed slip 1 mm on 2.5 mm cells: partialSlip valueFraction %s "
          "(2.5/4.5 = 0.5556); B = 0: 1, the default noSlip"
          % (m.group(1) if m else None))
    # u_w = (1 - f) u_P and the stress's (u_P - u_w)/(DX/2): u_w/dudn = B
    f_ = tc.bed_slip_fraction(cell, 1e-3)
    check(close((1 - f_)/(f_/(0.5*cell)), 1e-3, 1e-12),
          "the face speed (1 - f) u_P over (u_P - u_w)/(DX/2) is B = 1 mm")
    # bed_slip_length: the option's number or a bedSlip file
    b, d_ = tc.bed_slip_length(None)
    check(close(b, 1.01e-3, 1e-12) and close(d_, 2.2e-3, 1e-12)
          and abs(b/d_ - 0.46) < 0.005,
          "the default bed slip (tutorials/bedSlip): %g m for d = %g m (%.3f d)"
          % (b, d_, b/d_))
    check(tc.bed_slip_length("0") == (0.0, None)
          and tc.bed_slip_length("1.5e-3") == (1.5e-3, None),
          "--bed-slip-length 0 and 1.5e-3 are taken as they are")
    nod = os.path.join(tmp, "noDiameter")
    with open(nod, "w") as f:
        f.write("slipLength 1e-3;\n")
    for bad_value in (nod, os.path.join(tmp, "absent"), "-1e-3", "1"):
        check(raises_exit(tc.bed_slip_length, bad_value),
              "--bed-slip-length %s is an error" % os.path.basename(bad_value))

# 5. the deposit's length and centre from a profile.csv
with tempfile.TemporaryDirectory() as tmp:
    with open(os.path.join(tmp, "profile.csv"), "w") as f:
        f.write("x,h\n0.05,1\n0.15,3\n0.25,0\n")
    # centre (0.05 + 3 0.15)/4 = 0.125; 95 % of 0.4: 0.1 + (0.38 - 0.1)/3
    check(close(tc.deposit_centre(tmp), 0.125)
          and close(tc.deposit_fraction_x(tmp, 0.95), 0.1 + 0.28/3),
          "profile h = 1, 3, 0 on 0.1 m bins: centre %.6g m (0.125), 95 %%"
          " below %.6g m (%.6g)" % (tc.deposit_centre(tmp),
                                   tc.deposit_fraction_x(tmp, 0.95),
                                   0.1 + 0.28/3))
# 6. --dem-seeds: the configuration of a realisation, and its rows
import tomllib  # noqa: E402
with tempfile.TemporaryDirectory() as tmp:
    base = os.path.join(TOP, "demCore", "cases", "collapseA0.5.toml")
    path = tc.seed_config(base, 7, tmp)
    with open(path, "rb") as f:
        got = tomllib.load(f)
    with open(base, "rb") as f:
        want = tomllib.load(f)
    want["run"]["seed"] = 7
    check(os.path.basename(path) == "collapseA0.5.seed7.toml" and got == want,
          "seed_config: %s has run.seed 7 and the base's other keys"
          % os.path.basename(path))
    check(raises_exit(tc.seed_config, path, 8, tmp),
          "seed_config refuses a file that sets run.seed")
    reals = []
    for i, (runout, height, H0) in enumerate(((0.10, 0.020, 0.040),
                                              (0.12, 0.022, 0.042),
                                              (0.14, 0.019, 0.038))):
        folder = os.path.join(tmp, "r%d" % i)
        os.makedirs(folder)
        # front(t) - L0 over the last quarter (t >= 1.5 s): runout - 0.01
        # and runout + 0.01 at 1.6 and 2 s, so late_runout's mean = runout
        with open(os.path.join(folder, "front.csv"), "w") as f:
            f.write("time,front\n1.0,0.2\n1.6,%.6g\n2.0,%.6g\n"
                    % (0.08 + runout - 0.01, 0.08 + runout + 0.01))
        reals.append((i + 1, dict(runout=runout, finalHeight=height, H0=H0,
                                  L0=0.08, endTime=2.0), folder))
    cont = dict(runout=0.11, finalHeight=0.022, folder=reals[0][2])
    rows = {q: (a, b) for q, a, b in
            tc.realisation_rows(reals, reals[0][1], cont)}
    heights = [0.020, 0.022*0.040/0.042, 0.019*0.040/0.038]
    hm = sum(heights)/3
    hsd = math.sqrt(sum((h - hm)**2 for h in heights)/2)
    h0sd = math.sqrt(((0.040 - 0.04)**2 + 0.002**2 + 0.002**2)/2)
    check(close(rows["runoutDemMean"][0], 0.12)
          and close(rows["runoutDemSd"][0], 0.02)
          and close(rows["runoutDemMean"][1], 0.11)
          and rows["runoutDemSd"][1] == 0.0
          and close(rows["runoutLateDemMean"][0], 0.12)
          and close(rows["runoutLateDemSd"][0], 0.02)
          and close(rows["runoutLateDemMean"][1], 0.10)
          and close(rows["finalHeightDemMean"][0], hm)
          and close(rows["finalHeightDemSd"][0], hsd)
          and close(rows["H0DemSd"][0], h0sd),
          "realisation_rows: runout 0.12 +- 0.02 m (got %.6g +- %.6g), "
          "final height %.6g +- %.6g m (got %.6g +- %.6g), H0 sd %.4g (%.4g)"
          % (rows["runoutDemMean"][0], rows["runoutDemSd"][0], hm, hsd,
             rows["finalHeightDemMean"][0], rows["finalHeightDemSd"][0],
             h0sd, rows["H0DemSd"][0]))
# --dem-seeds that are not a list of distinct integers >= 0 other than 1
# (the shipped run's seed) stop with an error naming the option and value
import subprocess  # noqa: E402
for bad in ("1", "x", "2,2", "-3"):
    r = subprocess.run([sys.executable, os.path.join(TOP, "bin",
                                                     "transferComparison"),
                        "--dem-seeds=" + bad, "--out",
                        os.path.join(tempfile.gettempdir(), "unused")],
                       capture_output=True, text=True)
    check(r.returncode == 1 and ("--dem-seeds '%s'" % bad) in r.stderr,
          "--dem-seeds %s refused: %s" % (bad, r.stderr.strip()[-90:]))
finish()
