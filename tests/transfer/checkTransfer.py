#!/usr/bin/python3
"""Checks of a bin/transferComparison output folder (tests/transfer/runTransfer).

    checkTransfer.py DIR [--acceptance | --report-acceptance]

1. DIR/summary.csv has exactly the columns
   case,quantity,dem,continuum,relativeDifference, and per case the rows
   runout, finalHeight, finalFront, H0, wallTime.
2. relativeDifference = (continuum - dem)/dem, recomputed from the two
   summary.csv files the rows come from (DIR/<case>/dem and
   DIR/<case>/continuum.<name>/outputs), to 1e-5.
3. The same mass: the continuum's column (full cells below H0, the row
   across H0 by its fraction) holds the DEM's column area A0 = L0 H0, the
   exact sphere volume over phi_b W: |H0 difference| < 1e-3.
4. Mass kept: DEM area change (sum h dx, exact sphere volumes, the parts
   pressed beyond the back and end walls counted in the end bins:
   bin/demCollapse.py bin_volumes) below 1e-4: no particle leaves the slab
   (before the end bins took the overlap, the a = 6 column's 1.3e-4 at the
   back wall at t = 0 failed this). The continuum's
   is reported (MULES: -1.4e-3 at a = 0.5 with 5 mm cells, -6.3e-4 at 2.5
   mm, -6.9e-3 in the --short column, 4 cells tall; tutorials/columnCollapse
   asserts it on its own cases).
5. The DEM deposit at rest: over the last quarter of the run the height
   changes by less than 1 % of H0, the front by less than 10 % of itself
   (a few grains of the dense material still rattle in the bed's gaps and a
   few thrown ahead bounce on: restitution about 0.9, mu_p = 0.01).
6. The plots exist.
7. Cohesive cases (bin/transferComparison --sigma; the DEM's
   surfaceTension > 0): the row bondNumberGlobal, both values recomputed
   here from the DEM's summary, Bo_g = pi d sigma cos(theta)/(rho_b g H0
   d^2/2) (f_c_max of equal spheres of the mean diameter over the mean
   hydrostatic pressure of the column times d^2), to 1e-6; the continuum
   ran with the DEM's sigma and contact angle; the liquid bridges formed in
   the DEM (at t = 0 at least one per free particle on average, and some
   to the bed's fixed spheres: bridges.csv). With --acceptance their
   runout and final height are REPORTED against the 10 %, not asserted
   (issue 14: "report the cohesive cases"), and bond.csv (runout against
   Bo_g) has a line per case.
8. DEM realisations (bin/transferComparison --dem-seeds; the rows
   <q>DemMean): the rows runoutDemMean/Sd, finalHeightDemMean/Sd (each
   realisation's final height times H0_1/H0_i) and H0DemSd recomputed from
   the realisations' summary.csv files (DIR/<case>/dem.dx<cell> and the
   dem.seed<S>.dx<cell> beside it; the sample sd), the means to 1e-6, the
   sds to 1e-4 of themselves + 1e-9 m (the summaries hold 8 digits); the
   continuum's value of a DemMean row is its own row's. With realisations
   the acceptance is judged on the DemMean rows (the ensemble's mean), the
   first realisation's rows REPORTED.
The slot silo's cases (silo_D<D>mm, bin/transferSilo.py) instead:
S1. the rows dischargeRate, dischargeRateError, flatness, fillHeight,
    wallTime; each value equal to its summary.csv's (DEM: DIR/<case>/dem,
    continuum: .../outputs) and relativeDifference recomputed, to 1e-5.
S2. The same mass: the continuum's first massInside sample (m0) equals the
    DEM's to 1e-3 (the continuum fills rho_b W_s H0 with the DEM's rho_b and
    H0 = m0/(rho_b W_s)).
S3. Both discharge: rates > 0 with an error below 10 % of the rate.
S4. The plot exists.
With --acceptance (the full comparison, ./Alltest --full): issue 14's
acceptance, continuum runout and final height within 10 % of the DEM with
the calibrated coefficients (the cases of the dictionary named calibrated:
the main job's; those of other dictionaries, the appendix's, REPORTED; no
such case is a failure), the continuum's discharge rate within 15 % of the
DEM's (every dictionary) (the line names the
continuum's granular phase: incompressible, or dilatant with
bin/transferComparison --silo-dilatancy on).
With --report-acceptance the same acceptance lines are printed as REPORT
lines with MET or NOT and do not fail the check (transfer.collapseA6: the
tall column is beyond the issue's acceptance cases, a = 0.5 and 2; its
figures are results, the checks 1-6 are the test).
"""
import argparse
import csv
import math
import os
import sys

from transferChecks import check as verdict, failures

COLUMNS = ["case", "quantity", "dem", "continuum", "relativeDifference"]


def summary(folder):
    with open(os.path.join(folder, "summary.csv")) as f:
        return {r["quantity"]: float(r["value"]) for r in csv.DictReader(f)}


def check_row(case, q, row, dem, cont):
    """A summary.csv row against the two summaries it comes from: both
    values to 1e-6 and relativeDifference = (continuum - dem)/dem to 1e-5."""
    a, b = float(row["dem"]), float(row["continuum"])
    ok = (math.isclose(a, dem[q], rel_tol=1e-6, abs_tol=1e-12)
          and math.isclose(b, cont[q], rel_tol=1e-6, abs_tol=1e-12)
          and math.isclose(float(row["relativeDifference"]),
                           (cont[q] - dem[q])/dem[q], rel_tol=1e-5,
                           abs_tol=1e-7))
    verdict(ok, "%s %s: DEM %.5g, continuum %.5g, relative difference %s"
            " = (continuum - DEM)/DEM" % (case, q, dem[q], cont[q],
                                         row["relativeDifference"]))


SILO_ROWS = ["dischargeRate", "dischargeRateError", "flatness", "fillHeight",
             "wallTime"]


def check_silo(case, own, where, acceptance, report=False):
    """S1-S4 (and the acceptance: asserted, or with REPORT printed) of a
    silo case."""
    verdict(all(q in own for q in SILO_ROWS),
            "%s has the rows %s" % (case, ", ".join(SILO_ROWS)))
    dem, cont = summary(where["dem"]), summary(where["continuum"])
    for q in SILO_ROWS:
        if q in own:
            check_row(case, q, own[q], dem, cont)
    dm = cont["m0"]/dem["m0"] - 1
    verdict(abs(dm) < 1e-3, "%s same mass: m0 DEM %.5g, continuum %.5g kg/m"
            " (%.1e, limit 1e-3)" % (case, dem["m0"], cont["m0"], dm))
    for who, s in (("DEM", dem), ("continuum", cont)):
        q, e = s["dischargeRate"], s["dischargeRateError"]
        verdict(q > 0 and e < 0.1*q, "%s %s discharges: Q = %.4g +- %.2g"
                " kg/(m s) (error limit 10 %%), flatness %+.3f"
                % (case, who, q, e, s["flatness"]))
    verdict(os.path.exists(where["plot"]), "%s plot %s" % (case,
                                                         where["plot"]))
    if (acceptance or report) and "dischargeRate" in own:
        rel = float(own["dischargeRate"]["relativeDifference"])
        # the continuum's granular phase (check.py's summary: dilatancy 1
        # with granularInterFoam's dilatant phase, --silo-dilatancy on)
        phase = ("dilatant" if cont.get("dilatancy", 0.0) > 0.5
                 else "incompressible")
        text = ("%s acceptance: continuum dischargeRate within 15 %% of the"
                " DEM (%+.1f %%; %s granular phase)" % (case, 100*rel, phase))
        if acceptance:
            verdict(abs(rel) <= 0.15, text)
        else:
            print("REPORT %s: %s" % ("MET" if abs(rel) <= 0.15 else "NOT MET",
                                     text))


def check_wet(case, own, dem, cont, dem_dir, out):
    """7. of a cohesive case."""
    theta = dem["contactAngle"]*math.pi/180
    bond = (math.pi*dem["meanDiameter"]*dem["surfaceTension"]*math.cos(theta)
            / (0.5*dem["bulkDensity"]*9.81*dem["H0"]*dem["meanDiameter"]**2))
    row = own.get("bondNumberGlobal")
    verdict(row is not None
            and math.isclose(float(row["dem"]), bond, rel_tol=1e-6)
            and math.isclose(float(row["continuum"]), bond, rel_tol=1e-6),
            "%s bondNumberGlobal: DEM %s, continuum %s, recomputed %.6g"
            % (case, row and row["dem"], row and row["continuum"], bond))
    verdict(math.isclose(cont.get("surfaceTension", -1),
                         dem["surfaceTension"], rel_tol=1e-9)
            and math.isclose(cont.get("contactAngle", -1),
                             dem["contactAngle"], rel_tol=1e-9),
            "%s the continuum's sigma %g N/m and theta %g deg are the DEM's"
            % (case, cont.get("surfaceTension", float("nan")),
               cont.get("contactAngle", float("nan"))))
    with open(os.path.join(dem_dir, "bridges.csv")) as f:
        first = next(csv.DictReader(f))
    verdict(float(first["perParticle"]) >= 1 and int(first["bed"]) > 0,
            "%s DEM liquid bridges at t = 0: %.2f per free particle, %s to"
            " the bed's spheres" % (case, float(first["perParticle"]),
                                    first["bed"]))
    with open(os.path.join(out, "bond.csv")) as f:
        bond_rows = list(csv.DictReader(f))
    verdict(any(math.isclose(float(r["sigma"]), dem["surfaceTension"],
                             rel_tol=1e-6)
                and math.isclose(float(r["demRunoutRatio"]),
                                 dem["runoutRatio"], rel_tol=1e-6)
                for r in bond_rows),
            "%s bond.csv has its line (sigma %g, DEM runout %.4g L0)"
            % (case, dem["surfaceTension"], dem["runoutRatio"]))


def check_realisations(case, own, dem_dir, dem):
    """Check 8: the realisation rows recomputed from their summaries."""
    base, cell = os.path.split(dem_dir)
    suffix = cell[len("dem"):]                    # ".dx0.005"
    folders = [dem_dir] + sorted(
        os.path.join(base, n) for n in os.listdir(base)
        if n.startswith("dem.seed") and n.endswith(suffix)
        and n[len("dem.seed"):-len(suffix)].isdigit())
    reals = [summary(f) for f in folders]
    verdict(len(reals) >= 2, "%s realisations: %d summaries (%s)" % (
        case, len(reals), ", ".join(os.path.basename(f) for f in folders)))
    if len(reals) < 2:
        return

    def mean_sd(xs):
        m = sum(xs)/len(xs)
        return m, math.sqrt(sum((x - m)**2 for x in xs)/(len(xs) - 1))
    values = {"runout": [r["runout"] for r in reals],
              "finalHeight": [r["finalHeight"]*dem["H0"]/r["H0"]
                              for r in reals],
              "H0": [r["H0"] for r in reals]}
    for q in ("runout", "finalHeight"):
        m, sd = mean_sd(values[q])
        got_m = float(own[q + "DemMean"]["dem"])
        got_sd = float(own[q + "DemSd"]["dem"])
        verdict(abs(got_m - m) <= 1e-6*abs(m)
                and abs(got_sd - sd) <= 1e-4*sd + 1e-9 and own[q + "DemMean"]["continuum"] == own[q]["continuum"],
                "%s %sDemMean %.6g +- %.3g over %d realisations (recomputed"
                " %.6g +- %.3g)" % (case, q, got_m, got_sd, len(reals), m,
                                    sd))
    sd = mean_sd(values["H0"])[1]
    got = float(own["H0DemSd"]["dem"])
    # (the summaries' 8 digits of H0 leave about 1e-10 m in each value)
    verdict(abs(got - sd) <= 1e-4*sd + 1e-9,
            "%s H0DemSd %.4g (recomputed %.4g)" % (case, got, sd))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    group = ap.add_mutually_exclusive_group()
    group.add_argument("--acceptance", action="store_true")
    group.add_argument("--report-acceptance", action="store_true")
    args = ap.parse_args()
    path = os.path.join(args.out, "summary.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
        verdict(header == COLUMNS, "%s columns: %s" % (path, ",".join(header)))
        f.seek(0)
        rows = list(csv.DictReader(f))
    cases = sorted(set(r["case"] for r in rows))
    verdict(len(cases) > 0, "cases: %s" % ", ".join(cases))
    with open(os.path.join(args.out, "cases.csv")) as f:
        reader = csv.DictReader(f)
        where = {r["case"]: r for r in reader}
    need = ["case", "dem", "continuum", "plot", "coefficients"]
    if reader.fieldnames != need:
        verdict(False, "%s columns: %s (want %s: written by an older "
                "bin/transferComparison? run it again)" % (
                    os.path.join(args.out, "cases.csv"),
                    ",".join(reader.fieldnames or []), ",".join(need)))
        return 1
    judged_cases, dry = set(), []
    for case in cases:
        own = {r["quantity"]: r for r in rows if r["case"] == case}
        if case.startswith("silo_"):
            check_silo(case, own, where[case], args.acceptance,
                       args.report_acceptance)
            continue
        need = ["runout", "finalHeight", "finalFront", "H0", "wallTime"]
        verdict(all(q in own for q in need),
                "%s has the rows %s" % (case, ", ".join(need)))
        # the folders (cases.csv of transferComparison)
        dem_dir, cont_dir = where[case]["dem"], where[case]["continuum"]
        dem, cont = summary(dem_dir), summary(cont_dir)
        for q in ("runout", "finalHeight", "finalFront"):
            check_row(case, q, own[q], dem, cont)
        dH = float(own["H0"]["relativeDifference"])
        verdict(abs(dH) < 1e-3, "%s same mass: H0 (area/L0) differs by %.1e"
                " (limit 1e-3)" % (case, dH))
        verdict(abs(dem["areaChange"]) < 1e-4,
                "%s DEM area change %.1e (limit 1e-4)" % (case,
                                                         dem["areaChange"]))
        print("REPORT %s continuum area change %.1e (MULES; the tutorial's"
              " own check asserts it)" % (case, cont["areaChange"]))
        # the DEM deposit at rest: over the last quarter of the run its
        # height changes by less than 1 % of H0 and its front by less than
        # 10 % (the front of a sheet a grain or two thick flickers by a few
        # bins as single grains rattle: 5.7 and 6.8 % measured at 5 mm bins
        # for a = 2 and 0.5, while the height stays within 1e-4 H0)
        with open(os.path.join(dem_dir, "front.csv")) as f:
            hist = [r for r in csv.DictReader(f)
                    if float(r["time"]) >= 0.75*dem["endTime"]]
        hs = [float(r["height"]) for r in hist]
        fs = [float(r["front"]) for r in hist]
        verdict(len(hist) >= 3 and max(hs) - min(hs) < 0.01*dem["H0"]
                and max(fs) - min(fs) < 0.10*dem["finalFront"],
                "%s DEM deposit at rest from t = %.3g s: height range %.2g H0"
                " (limit 0.01), front range %.2g of L_inf (limit 0.1)"
                % (case, 0.75*dem["endTime"], (max(hs) - min(hs))/dem["H0"],
                   (max(fs) - min(fs))/dem["finalFront"]))
        png = where[case]["plot"]
        verdict(os.path.exists(png), "%s plot %s" % (case, png))
        wet = dem.get("surfaceTension", 0.0) > 0
        if not wet:
            dry.append(case)
        if wet:
            check_wet(case, own, dem, cont, dem_dir, args.out)
        ensemble = "runoutDemMean" in own
        if ensemble:
            check_realisations(case, own, dem_dir, dem)
        if args.acceptance or args.report_acceptance:
            for q in ("runout", "finalHeight", "runoutDemMean",
                      "finalHeightDemMean"):
                if q not in own:
                    continue
                rel = float(own[q]["relativeDifference"])
                text = ("%s acceptance: continuum %s within 10 %% of the DEM"
                        " (%+.1f %%)" % (case, q, 100*rel))
                judged = (q.endswith("DemMean") == ensemble
                          and where[case]["coefficients"] == "calibrated")
                if args.acceptance and not wet and judged:
                    judged_cases.add(case)
                    verdict(abs(rel) <= 0.10, text)
                else:
                    print("REPORT %s: %s" % ("MET" if abs(rel) <= 0.10
                                             else "NOT MET", text))
    if args.acceptance and dry:
        verdict(judged_cases, "the collapse's acceptance judged on the calibrated "
                "dictionary's cases: %s" % (", ".join(sorted(judged_cases)) or "none"))
    print("checkTransfer: %d failure(s)" % failures[0])
    return 1 if failures[0] else 0


if __name__ == "__main__":
    sys.exit(main())
