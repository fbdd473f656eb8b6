#!/usr/bin/python3
"""A short DEM chute (demCore/cases/chute.toml at 11 deg, run for 3 s, the
window 1.5-3 s; about 1 min on one core) through bin/demChute.py run, and
what Newton's second law fixes in it without any constitutive law (layer
averages of a flow periodic in x and y that has nearly stopped speeding
up):
1. sigma_zz of the coarse-grained stress (contacts and kinetic) equals the
   weight of the grains above, rho_p g cos(theta) int phi dz, in the bulk:
   within 2 %;
2. the mean acceleration of the free mass is below 5 % of g sin(theta),
   and -sigma_xz/sigma_zz = tan(theta) (1 - that ratio) in the bulk within
   4 % (the acceleration's share is taken off: in a layer flow
   d(momentum)/dt = weight's downslope part - the bed's stress);
3. the packing flows: the bulk solid fraction lies in 0.55-0.66 and the
   surface moves faster than the bed's first layer (u_b/u_s < 0.5);
4. the outputs: profile.csv's columns and a law's columns for the
   dictionary given, summary.csv's rows.
Exit 1 on a failure.
"""
import csv
import math
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE]
from transferChecks import check, finish  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else tempfile.mkdtemp()
os.makedirs(out, exist_ok=True)
with open(os.path.join(TOP, "demCore", "cases", "chute.toml")) as f:
    text = f.read()
for key, value in (("duration", "3.0"), ("snapshotStart", "1.5"), ("snapshotInterval", "0.05")):
    text, n = re.subn(r"^%s\s*=.*$" % key, "%s = %s" % (key, value), text, flags=re.M)
    check(n == 1, "chute.toml has one %s line" % key)
template = os.path.join(out, "chuteShort.toml")
with open(template, "w") as f:
    f.write(text)
coeff = os.path.join(TOP, "tutorials", "granularCoefficients")
cmd = ["/usr/bin/python3", os.path.join(TOP, "bin", "demChute.py"), "run", "--config", template,
       "--angles", "11", "--seeds", "1", "--jobs", "1", "--t-start", "1.5", "--out", out,
       "--law", "appendix=" + coeff]
print(" ".join(cmd), flush=True)
rc = subprocess.call(cmd)
check(rc == 0, "bin/demChute.py run exits 0 (got %d)" % rc)
if rc != 0:
    finish()
summ = {r["quantity"]: float(r["value"]) for r in
        csv.DictReader(open(os.path.join(out, "theta11", "summary.csv")))}
prof = list(csv.DictReader(open(os.path.join(out, "theta11", "profile.csv"))))
tan = math.tan(math.radians(11.0))
check(abs(summ["weightRatio"] - 1) < 0.02,
      "bulk sigma_zz / weight above = %.4f (1 within 2 %%)" % summ["weightRatio"])
acc = summ["accelerationRatio"]
check(abs(acc) < 0.05, "mean acceleration %.4f g sin(theta) (< 0.05)" % acc)
ratio = summ["stressRatioOverTan"]/(1 - acc)
check(abs(ratio - 1) < 0.04,
      "bulk -sigma_xz/sigma_zz = %.4f tan(theta); over (1 - %.4f): %.4f (1 within 4 %%)"
      % (summ["stressRatioOverTan"], acc, ratio))
check(0.55 < summ["phiBulk"] < 0.66 and summ["slipRatio"] < 0.5 and summ["bulkLayers"] >= 8,
      "flowing: bulk phi %.3f, u_b/u_s %.3f, %d bulk layers"
      % (summ["phiBulk"], summ["slipRatio"], summ["bulkLayers"]))
for col in ("z", "phi", "u", "sigma_zz", "sigma_xz", "weight", "p", "mu", "I", "pgStar",
            "bulk", "mu_law_appendix", "u_law_appendix"):
    check(col in prof[0], "profile.csv has column %s" % col)
for row in ("muBulk", "IBulk", "slipLength", "muOverLaw_appendix", "speedOverLawAtLawTop_appendix"):
    check(row in summ and math.isfinite(summ[row]), "summary.csv row %s = %g" % (row, summ.get(row, float("nan"))))
finish()
