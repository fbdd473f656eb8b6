#!/usr/bin/python3
"""Unit test of bin/demChute.py (the chute DEM's layer coarse-graining and
the fit of the law's high-I branch) against hand computations on synthetic
snapshots (no DEM run):

1. The pieces: a sphere's segments over planes 0.1 mm apart sum to its
   volume and the middle one is pi (r^2 s - s^3/3) by hand; a branch's
   fractions in the layers sum to 1, and a horizontal branch on a plane
   counts whole in the layer above it.
2. A sheared lattice: spheres of d = 2 mm on a lattice a = d in x and y and
   c = d/2 in z (overlapping: a synthetic layer with the same content in
   every layer of height d/2, centres in the layers' middles), above a bed
   row of fixed spheres; u_x = gamma (z - z_0) + U t, gamma = 2 /s; per
   sphere three contacts, with the sphere below (branch (0, 0, c), force
   (T, 0, F)), behind ((a, 0, 0), (F c/a, 0, T c/a)) and beside ((0, a, 0),
   (0, F c/a, 0)), so that in every interior layer the contact stress is
   (1/a^2) [[F, 0, T], [0, F, 0], [T, 0, F]] (a vertical branch spans two
   layers, half in each; each layer holds the horizontal ones of its
   level): p = F/a^2, mu = -T/F = 0.3, phi = pi d^3/(6 a^2 c) = pi/3,
   u = gamma z exactly (symmetric segments), gammaDot (paper) = gamma/2,
   I = (gamma/2) d/sqrt(p/rho_p); the weight's step between layers is
   rho_p g cos(theta) phi dz; the mean speed grows by U = 0.5 m/s^2 between
   the two snapshots, so accelerationRatio = U/(g sin theta), and that
   drift must not enter the kinetic stress (it is formed per snapshot: the
   time average of second moments would add (U/2)^2 rho phi, 5 % of p);
   two identical realisations give sd 0. Checked in the written
   profile.csv and summary.csv to 3e-6 (the kinetic stress, from the
   lattice's spread of speeds in a layer, is 1e-6 of sigma_xx).
3. The fit: profile.csv and realisations.npz of three synthetic chutes
   whose layers follow the law with mu_inf = 0.33, I_o = 0.21, aPrime =
   0.5, pgStar_o = 1.5 (every other coefficient the appendix's) exactly:
   from a dictionary with that f_g the fit of mu_inf, I_o gives them back
   to 1e-4 from the start (0.40, 0.07), the residual vanishes, and the
   written dictionary carries the two values; with all four free from the
   appendix (0.40, 0.07, 0.75, 2.3) it gives back the four to 1e-3; --free
   with a key it cannot fit is refused; with the realisations'
   mu scattered by +-1 % the sd of the per-realisation fits is finite; a
   chute whose accelerationRatio exceeds --max-acceleration is left out
   (and said so). The bed's slip (bedSlip): of slip lengths 0.8, 1.0, 1.3 mm
   the mean 1.03 mm, sd 0.25 mm and error sd/sqrt(3) = 0.15 mm by hand; with
   the accelerating chute left out 0.9 mm; chutes of two grain diameters
   are refused.
2b. The law's speed: law_inertial_number's I gives mu_law = tan(theta) to
   1e-10, and none above the law's mu at I -> infinity, mu_inf f_p f_g; on
   a profile of uniform pressure law_speed is the straight line u_b +
   2 I sqrt(p/rho_p)/d z.
2c. slip_length: a straight profile u = u_w + s (z - z_b) gives b = u_w/s
   (0.004 m) exactly.
4. chute_config: the inclination replaced, run.seed added; a template that
   sets run.seed is refused; a run whose geometry.type is not "chute" is
   refused.
Exit 1 on a failure.
"""
import argparse
import csv
import math
import os
import sys
import tempfile

import h5py
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE, os.path.join(TOP, "bin"), os.path.join(TOP, "tutorials", "tools")]
from transferChecks import check, close, finish  # noqa: E402
import demChute as C  # noqa: E402
import paperRheology  # noqa: E402
import foamFields  # noqa: E402

APPENDIX = os.path.join(TOP, "tutorials", "granularCoefficients")

# 1. the pieces
r = 1.0e-3
planes = np.arange(-1.2e-3, 1.3e-3, 1.0e-4)
segs = [float(C.segment_volume(np.array([0.0]), np.array([r]), lo, lo + 1e-4)[0])
        for lo in planes]
check(close(sum(segs), 4.0/3.0*math.pi*r**3, 1e-12),
      "the segments of a sphere sum to its volume (%.10g m^3)" % sum(segs))
s0, s1 = 0.2e-3, 0.3e-3
hand = math.pi*(r*r*(s1 - s0) - (s1**3 - s0**3)/3.0)
got = float(C.segment_volume(np.array([0.0]), np.array([r]), s0, s1)[0])
check(close(got, hand, 1e-12), "the segment 0.2-0.3 mm above the centre: %.8g (by hand %.8g)"
      % (got, hand))
fr = [float(C.line_fraction(np.array([0.15e-3]), np.array([0.95e-3]), lo, lo + 0.2e-3)[0])
      for lo in np.arange(0.0, 1.2e-3, 0.2e-3)]
check(close(sum(fr), 1.0, 1e-12) and close(fr[0], 0.0625, 1e-12),
      "a branch 0.15 -> 0.95 mm in layers of 0.2 mm: fractions %s (the first 0.05/0.8)"
      % np.round(fr, 6).tolist())
flat = [float(C.line_fraction(np.array([0.4e-3]), np.array([0.4e-3]), lo, lo + 0.2e-3)[0])
        for lo in (0.2e-3, 0.4e-3)]
check(flat == [0.0, 1.0], "a horizontal branch on the plane 0.4 mm counts in the layer above: %s"
      % flat)

d = 2.0e-3
a, c = d, 0.5*d
F, T = 0.01, -0.003
gamma, U, rho_p, g = 2.0, 0.5, 2000.0, 9.81
theta = 12.0


def lattice_run(path, geometry="chute", nx=6, ny=6, nz=40):
    z0 = d                        # the bed row's top (centres at d/2)
    xs, kinds = [], []
    for i in range(nx):
        for j in range(ny):
            xs.append([(i + 0.5)*a, (j + 0.5)*a, 0.5*d])
            kinds.append(1)
    for k in range(nz):
        for i in range(nx):
            for j in range(ny):
                xs.append([(i + 0.5)*a, (j + 0.5)*a, z0 + (k + 0.5)*c])
                kinds.append(0)
    xs, kinds = np.array(xs), np.array(kinds, dtype=np.int8)
    n = len(xs)
    ci, force, branch = [], [], []
    for q in range(nx*ny, n):
        ci += [q, q, q]
        force += [[T, 0.0, F], [F*c/a, 0.0, T*c/a], [0.0, F*c/a, 0.0]]
        branch += [[0.0, 0.0, c], [a, 0.0, 0.0], [0.0, a, 0.0]]
    with h5py.File(path, "w") as f:
        par = f.create_group("parameters")
        for key, value in (("geometry.type", geometry), ("geometry.inclination", theta),
                           ("geometry.boxLengthX", nx*a), ("geometry.boxLengthY", ny*a),
                           ("geometry.fillHeight", z0 + nz*c), ("particles.meanDiameter", d),
                           ("particles.density", rho_p), ("physics.gravity", g),
                           ("contact.normalStiffness", 120.0)):
            par.attrs[key] = value
        p = f.create_group("particles")
        p["kind"] = kinds
        p["mass"] = np.full(n, rho_p*math.pi*d**3/6)
        p["radius"] = np.full(n, 0.5*d)
        s = f.create_group("snapshots")
        for m, t in enumerate((4.0, 5.0)):
            v = np.zeros((n, 3))
            v[:, 0] = gamma*(xs[:, 2] - z0) + U*t
            v[kinds != 0] = 0.0
            grp = s.create_group("%08d" % m)
            grp.attrs["time"] = t
            grp["position"] = xs
            grp["velocity"] = v
            grp["contact_i"] = np.array(ci, dtype=np.int32)
            grp["contact_force"] = np.array(force)
            grp["contact_branch"] = np.array(branch)
    return z0


def rows(path):
    return list(csv.DictReader(open(path)))


with tempfile.TemporaryDirectory() as tmp:
    # 2. the sheared lattice, two realisations
    runs = []
    for k in range(2):
        run = os.path.join(tmp, "lat%d" % k)
        os.makedirs(run)
        z0 = lattice_run(os.path.join(run, "snapshots.h5"))
        runs.append(run)
    out = os.path.join(tmp, "an")
    C.command_analyse(argparse.Namespace(runs=runs, t_start=0.0,
                                         coefficients=["appendix=" + APPENDIX], out=out))
    prof = rows(os.path.join(out, "profile.csv"))
    summ = {q["quantity"]: float(q["value"]) for q in rows(os.path.join(out, "summary.csv"))}
    p_hand = F/a**2
    I_hand = 0.5*gamma*d/math.sqrt(p_hand/rho_p)
    bulk = [q for q in prof if int(q["bulk"])]
    check(len(bulk) >= 20, "lattice: %d bulk layers (40 levels, 2 d off the bed and the top)"
          % len(bulk))
    worst = {}
    for q in bulk:
        z = float(q["z"])
        for key, want in (("p", p_hand), ("sigma_zz", p_hand), ("sigma_xx", p_hand),
                          ("sigma_xz", T/a**2), ("mu", 0.3), ("phi", math.pi/3),
                          ("gammaDot", 0.5*gamma), ("I", I_hand),
                          ("u", gamma*(z - z0) + U*4.5)):
            e = abs(float(q[key])/want - 1)
            worst[key] = max(worst.get(key, 0.0), e)
    check(all(e < 3e-6 for e in worst.values()),
          "lattice bulk layers against the hand values: worst relative error %s"
          % {k: "%.1e" % v for k, v in worst.items()})
    steps = [float(bulk[i]["weight"]) - float(bulk[i + 1]["weight"]) for i in range(len(bulk) - 1)]
    want = rho_p*g*math.cos(math.radians(theta))*(math.pi/3)*0.5*d
    check(all(close(s_, want, 1e-6) for s_ in steps),
          "the weight falls by rho_p g cos(theta) phi dz = %.6g Pa per bulk layer" % want)
    check(close(summ["muBulk"], 0.3, 1e-6) and close(summ["IBulk"], I_hand, 1e-6)
          and summ["muBulkSd"] == 0.0,
          "summary: muBulk %.8g (0.3), IBulk %.8g (%.8g), sd over two identical realisations %g"
          % (summ["muBulk"], summ["IBulk"], I_hand, summ["muBulkSd"]))
    acc_hand = U/(g*math.sin(math.radians(theta)))
    check(close(summ["accelerationRatio"], acc_hand, 1e-7),
          "accelerationRatio %.8g = U/(g sin theta) = %.8g" % (summ["accelerationRatio"], acc_hand))
    check(close(summ["stressRatioOverTan"], 0.3/math.tan(math.radians(theta)), 1e-6)
          and close(summ["bedTop"], d, 1e-12),
          "stressRatioOverTan %.6g (0.3/tan 12 deg), bed top %.6g m (d)"
          % (summ["stressRatioOverTan"], summ["bedTop"]))
    law_b = paperRheology.friction(float(bulk[5]["I"]), float(bulk[5]["pStar"]),
                                   float(bulk[5]["pgStar"]), 0.0,
                                   c=C.read_coefficients(APPENDIX))
    check(close(float(bulk[5]["mu_law_appendix"]), law_b, 1e-7),
          "the law's mu at a bulk layer is paperRheology's (%.6g)" % law_b)

    # 2b. the law's speed: the root of mu_law(I) = tan(theta), and its
    # integral on a profile of uniform pressure (a straight line by hand)
    capp = C.read_coefficients(APPENDIX)
    I_root = C.law_inertial_number(capp, 0.25, 1e-3, 5.0)
    check(close(paperRheology.friction(I_root, 1e-3, 5.0, 0.0, c=capp), 0.25, 1e-10),
          "law_inertial_number: mu_law(%.6g) = 0.25" % I_root)
    # at I -> infinity the law's mu is mu_inf f_p f_g (f_q = 1): above it, none
    mu_top = capp["mu_inf"]*(1 - (1e-3/capp["pStar_o"])**capp["beta"])*(
        1 - capp["aPrime"]*math.exp(-5.0/capp["pgStar_o"]))
    check(math.isnan(C.law_inertial_number(capp, mu_top*1.001, 1e-3, 5.0))
          and not math.isnan(C.law_inertial_number(capp, mu_top*0.99, 1e-3, 5.0)),
          "no steady I above the law's mu at I -> infinity (%.5f)" % mu_top)
    zz = np.arange(10)*1e-3
    pp = np.full(10, 100.0)
    fake = dict(z=zz, u=np.full(10, 0.05), phi=np.full(10, 0.6), p=pp,
                pStar=pp*d/120.0, pgStar=pp/(rho_p*d*g))
    th = math.atan(0.25)
    us = C.law_speed(fake, capp, th, -1.0, d, rho_p)
    I_u = C.law_inertial_number(capp, 0.25, 100.0*d/120.0, 100.0/(rho_p*d*g))
    slope = 2.0*I_u*math.sqrt(100.0/rho_p)/d
    check(all(close(us[k], 0.05 + slope*zz[k], 1e-12) for k in range(10)),
          "law_speed at uniform pressure: u = u_b + 2 I sqrt(p/rho_p)/d z (slope %.5g /s)" % slope)

    # 2c. the slip length of a straight profile u = 0.02 m/s + 5 /s (z - z_b)
    zs = np.arange(20)*0.25*d
    line = dict(z=zs, u=0.02 + 5.0*(zs - 1.1e-3), phi=np.full(20, 0.6))
    b_s, u_w, sh = C.slip_length(line, 1.1e-3, d)
    check(close(b_s, 0.004, 1e-9) and close(u_w, 0.02, 1e-9) and close(sh, 5.0, 1e-9),
          "slip_length of u = 0.02 + 5 (z - z_b): b %.6g m (0.004), u_w %.6g, du/dz %.6g"
          % (b_s, u_w, sh))

    # 3. the fit on synthetic chutes that follow a known branch
    cref = C.read_coefficients(APPENDIX)
    truth = dict(cref, mu_inf=0.33, I_o=0.21, aPrime=0.5, pgStar_o=1.5)
    dirs = []
    rng = np.random.default_rng(5)
    for j, (i_lo, i_hi) in enumerate(((0.02, 0.06), (0.05, 0.12), (0.1, 0.3))):
        dd = os.path.join(tmp, "fit%d" % j)
        os.makedirs(dd)
        I = np.linspace(i_lo, i_hi, 12)
        pg = np.linspace(12.0, 2.0, 12)
        ps = pg*rho_p*d*g*d/120.0
        mu = np.array([paperRheology.friction(x, y, z, 0.0, c=truth) for x, y, z in zip(I, ps, pg)])
        with open(os.path.join(dd, "profile.csv"), "w") as f:
            f.write("z,I,pStar,pgStar,mu,bulk\n")
            for k in range(12):
                f.write("%g,%.12g,%.12g,%.12g,%.12g,1\n" % (k*1e-3, I[k], ps[k], pg[k], mu[k]))
        with open(os.path.join(dd, "summary.csv"), "w") as f:
            f.write("quantity,value\ninclination,%g\naccelerationRatio,0.001\n"
                    "slipLength,%g\nslipLengthSd,1e-4\nmeanDiameter,%g\n"
                    % (10 + j, (0.8e-3, 1.0e-3, 1.3e-3)[j], d))
        np.savez(os.path.join(dd, "realisations.npz"),
                 **{"r%d_%s" % (i, key): val for i in range(3) for key, val in
                    (("I", I), ("pStar", ps), ("pgStar", pg), ("bulk", np.ones(12, dtype=bool)),
                     ("mu", mu*(1 + 0.01*rng.standard_normal(12))))})
        dirs.append(dd)
    # the dictionary with the truth's f_g (the fit of mu_inf, I_o keeps it)
    import re
    base = os.path.join(tmp, "baseCoefficients")
    text = open(APPENDIX).read()
    for key, value in (("aPrime", 0.5), ("pgStar_o", 1.5)):
        text = re.sub(r"^(%s\s+)[^;]+;" % key, lambda m, v=value: "%s%g;" % (m.group(1), v),
                      text, flags=re.M)
    open(base, "w").write(text)
    cbase = C.read_coefficients(base)
    fout = os.path.join(tmp, "fitout")
    C.command_fit(argparse.Namespace(dirs=dirs, coefficients=base, out=fout,
                                     max_acceleration=0.03, free="mu_inf,I_o"))
    res = {q["quantity"]: (float(q["value"]), float(q["error"]))
           for q in rows(os.path.join(fout, "highInertia.csv"))}
    check(abs(res["mu_inf"][0] - 0.33) < 1e-4 and abs(res["I_o"][0] - 0.21) < 1e-4,
          "fit (mu_inf, I_o free; f_g the truth's): mu_inf %.6f (0.33), I_o %.6f (0.21) from "
          "the start 0.40, 0.07"
          % (res["mu_inf"][0], res["I_o"][0]))
    check(res["rmsLogResidualAfter"][0] < 1e-6 and res["rmsLogResidualBefore"][0] > 0.05,
          "fit: rms ln residual %.2e after, %.3f with the appendix's branch"
          % (res["rmsLogResidualAfter"][0], res["rmsLogResidualBefore"][0]))
    check(res["realisations"][0] == 3 and 0 < res["mu_infRealisationSd"][0] < 0.05
          and res["mu_inf"][1] >= res["mu_infRealisationSem"][0],
          "fit: 3 realisations scattered 1 %%: sd of mu_inf %.4g, the error %.4g >= their sem %.4g"
          % (res["mu_infRealisationSd"][0], res["mu_inf"][1], res["mu_infRealisationSem"][0]))
    # the bed's slip over the three: mean 1.0333 mm, sd 0.25166 mm, error
    # sd/sqrt(3) = 0.14530 mm (by hand); written to three digits
    bs = foamFields.read_dict_scalars(os.path.join(fout, "bedSlip"))
    check(close(bs["slipLength"], 1.03e-3, 1e-12) and close(bs["slipLengthError"], 1.5e-4, 1e-12)
          and close(bs["slipLengthSdAngles"], 2.5e-4, 1e-12) and close(bs["meanDiameter"], d)
          and close(bs["slipLengthOverD"], 0.517, 1e-12),
          "bedSlip of slip lengths 0.8, 1.0, 1.3 mm: %s (1.03e-3 +- 1.5e-4, sd 2.5e-4, 0.517 d)"
          % bs)
    with open(os.path.join(dirs[2], "summary.csv"), "w") as f:
        f.write("quantity,value\ninclination,12\naccelerationRatio,0.2\n")
    C.command_fit(argparse.Namespace(dirs=dirs, coefficients=base,
                                     out=os.path.join(tmp, "fit2"), max_acceleration=0.03, free="mu_inf,I_o"))
    res2 = {q["quantity"]: float(q["value"])
            for q in rows(os.path.join(tmp, "fit2", "highInertia.csv"))}
    bs2 = foamFields.read_dict_scalars(os.path.join(tmp, "fit2", "bedSlip"))
    check(res2["angles"] == 2 and res2["layers"] == 24 and close(bs2["slipLength"], 0.9e-3, 1e-12),
          "a chute that accelerates (0.2 g sin theta) is left out: %d angles, %d layers, the bed "
          "slip %g m (0.9e-3: the mean of 0.8 and 1.0 mm)"
          % (res2["angles"], res2["layers"], bs2["slipLength"]))
    try:
        C.write_bed_slip(os.path.join(tmp, "bs"), [(10, 1e-3, 1e-4, d), (11, 1e-3, 1e-4, 2*d)], "x")
        check(False, "chutes of two grain sizes are refused")
    except SystemExit as e:
        check("meanDiameter differ" in str(e), "chutes of two grain sizes are refused: %s" % e)
    # all four free (the truth's f_g differs from the appendix's 0.75, 2.3)
    C.command_fit(argparse.Namespace(dirs=dirs[:2], coefficients=APPENDIX,
                                     out=os.path.join(tmp, "fit4"), max_acceleration=0.03,
                                     free="mu_inf,I_o,aPrime,pgStar_o"))
    res4 = {q["quantity"]: float(q["value"])
            for q in rows(os.path.join(tmp, "fit4", "highInertia.csv"))}
    check(all(abs(res4[k]/truth[k] - 1) < 1e-3 for k in ("mu_inf", "I_o", "aPrime", "pgStar_o")),
          "fit --free mu_inf,I_o,aPrime,pgStar_o: %s (truth 0.33, 0.21, 0.5, 1.5)"
          % {k: round(res4[k], 5) for k in ("mu_inf", "I_o", "aPrime", "pgStar_o")})
    try:
        C.command_fit(argparse.Namespace(dirs=dirs, coefficients=APPENDIX, out=tmp,
                                         max_acceleration=0.03, free="mu_inf,beta"))
        check(False, "--free mu_inf,beta is refused")
    except SystemExit as e:
        check("allowed mu_inf, I_o, aPrime, pgStar_o" in str(e), "--free mu_inf,beta is refused: %s" % e)
    coeffs = C.read_coefficients(os.path.join(fout, "granularCoefficients"))
    check(abs(coeffs["mu_inf"] - 0.33) < 1e-4 and abs(coeffs["I_o"] - 0.21) < 1e-4
          and coeffs["mu_o"] == cbase["mu_o"] and coeffs["aPrime"] == cbase["aPrime"] == 0.5,
          "the written dictionary: mu_inf %g, I_o %g, the others the base dictionary's"
          % (coeffs["mu_inf"], coeffs["I_o"]))

    # 4. configurations and refusals
    tpl = os.path.join(TOP, "demCore", "cases", "chute.toml")
    cfg = C.chute_config(tpl, 11.5, 3, os.path.join(tmp, "c.toml"))
    import tomllib
    parsed = tomllib.loads(open(cfg).read())
    check(parsed["geometry"]["inclination"] == 11.5 and parsed["run"]["seed"] == 3,
          "chute_config: inclination %s, seed %s" % (parsed["geometry"]["inclination"],
                                                     parsed["run"]["seed"]))
    try:
        C.chute_config(cfg, 12, 4, os.path.join(tmp, "c2.toml"))
        check(False, "a template with run.seed is refused")
    except SystemExit as e:
        check("sets run.seed already" in str(e), "a template with run.seed is refused: %s" % e)
    bad = os.path.join(tmp, "bad")
    os.makedirs(bad)
    lattice_run(os.path.join(bad, "snapshots.h5"), geometry="collapse")
    try:
        C.command_analyse(argparse.Namespace(runs=[bad], t_start=0.0, coefficients=None,
                                             out=os.path.join(tmp, "x")))
        check(False, "a collapse run is refused")
    except SystemExit as e:
        check("not a chute" in str(e), "a collapse run is refused: %s" % e)
finish()
