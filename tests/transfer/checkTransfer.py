#!/usr/bin/python3
"""Checks of a bin/transferComparison output folder (tests/transfer/runTransfer).

    checkTransfer.py DIR [--acceptance]

1. DIR/summary.csv has exactly the columns
   case,quantity,dem,continuum,relativeDifference, and per case the rows
   runout, finalHeight, finalFront, H0, wallTime.
2. relativeDifference = (continuum - dem)/dem, recomputed from the two
   summary.csv files the rows come from (DIR/<case>/dem and
   DIR/<case>/continuum.<name>/outputs), to 1e-5.
3. The same mass: the continuum's column (full cells below H0, the row
   across H0 by its fraction) holds the DEM's column area A0 = L0 H0, the
   exact sphere volume over phi_b W: |H0 difference| < 1e-3.
4. Mass kept: DEM area change (sum h dx, exact sphere volumes) below 1e-9
   (no particle leaves the slab); continuum below 1e-3 (MULES).
5. The DEM at rest at the end: largest particle speed below 5 % of
   sqrt(g H0).
6. The plots exist.
With --acceptance (the full comparison, ./Alltest --full): issue 14's
acceptance, continuum runout and final height within 10 % of the DEM.
"""
import argparse
import csv
import math
import os
import sys

COLUMNS = ["case", "quantity", "dem", "continuum", "relativeDifference"]
failures = 0


def verdict(ok, text):
    global failures
    failures += 0 if ok else 1
    print("%s %s" % ("PASS" if ok else "FAIL", text))


def summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        return {r["quantity"]: float(r["value"]) for r in csv.DictReader(f)}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--acceptance", action="store_true")
    args = ap.parse_args()
    path = os.path.join(args.out, "summary.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
        verdict(header == COLUMNS, "%s columns: %s" % (path, ",".join(header)))
        f.seek(0)
        rows = list(csv.DictReader(f))
    cases = sorted(set(r["case"] for r in rows))
    verdict(len(cases) > 0, "cases: %s" % ", ".join(cases))
    for case in cases:
        own = {r["quantity"]: r for r in rows if r["case"] == case}
        need = ["runout", "finalHeight", "finalFront", "H0", "wallTime"]
        verdict(all(q in own for q in need),
                "%s has the rows %s" % (case, ", ".join(need)))
        # the folders: <label>/dem and <label>/continuum.<name>/outputs
        label, name = case, None
        if not os.path.isdir(os.path.join(args.out, label)):
            label, _, name = case.rpartition(".")
        dem_dir = os.path.join(args.out, label, "dem")
        conts = [n for n in os.listdir(os.path.join(args.out, label))
                 if n.startswith("continuum.")]
        cont_dir = os.path.join(args.out, label, "continuum." + name
                                if name else conts[0], "outputs")
        dem, cont = summary(dem_dir), summary(cont_dir)
        for q in ("runout", "finalHeight", "finalFront"):
            r = own[q]
            a, b = float(r["dem"]), float(r["continuum"])
            ok = (math.isclose(a, dem[q], rel_tol=1e-6)
                  and math.isclose(b, cont[q], rel_tol=1e-6)
                  and math.isclose(float(r["relativeDifference"]),
                                   (cont[q] - dem[q])/dem[q], rel_tol=1e-5,
                                   abs_tol=1e-7))
            verdict(ok, "%s %s: DEM %.5g, continuum %.5g, relative difference"
                    " %s = (continuum - DEM)/DEM" % (case, q, dem[q], cont[q],
                                                    r["relativeDifference"]))
        dH = float(own["H0"]["relativeDifference"])
        verdict(abs(dH) < 1e-3, "%s same mass: H0 (area/L0) differs by %.1e"
                " (limit 1e-3)" % (case, dH))
        verdict(abs(dem["areaChange"]) < 1e-9,
                "%s DEM area change %.1e (limit 1e-9)" % (case,
                                                         dem["areaChange"]))
        verdict(abs(cont["areaChange"]) < 1e-3,
                "%s continuum area change %.1e (limit 1e-3)"
                % (case, cont["areaChange"]))
        scale = math.sqrt(9.81*dem["H0"])
        verdict(dem["maxSpeedEnd"] < 0.05*scale,
                "%s DEM at rest at t = %g s: max speed %.3g m/s = %.2g %% of"
                " sqrt(g H0) (limit 5 %%)" % (case, dem["endTime"],
                                             dem["maxSpeedEnd"],
                                             100*dem["maxSpeedEnd"]/scale))
        png = os.path.join(args.out, label + ".png")
        verdict(os.path.exists(png), "%s plot %s" % (case, png))
        if args.acceptance:
            for q in ("runout", "finalHeight"):
                rel = float(own[q]["relativeDifference"])
                verdict(abs(rel) <= 0.10, "%s acceptance: continuum %s within"
                        " 10 %% of the DEM (%+.1f %%)" % (case, q, 100*rel))
    print("checkTransfer: %d failure(s)" % failures)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
