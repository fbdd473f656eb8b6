#!/usr/bin/python3
"""Initial guess of the split-bottom swirl: an erf shear band.

Writes the internal field of 0/U as u_phi = 2 pi r Omega omega(r, z) with
omega = 1/2 + 1/2 erf((r - R_c(z)) / W(z)) (Eq. (fit) of the paper), where
    R_c(z) = R_s - (R_s - R_c,top) (z / H)         (linear drift inward;
                                                    z, H from the bottom)
    R_c,top = R_s (1 - (H / R_s)^2.5)              (Fenistein & van Hecke's
                                                    scaling of the surface
                                                    position)
    W(z)  = max(W_top [1 - (1 - z/H)^2]^0.6, 1 mm) (Eq. (width2), beta = 0.6)
    W_top = 0.25 H
A guess only: the steady state does not depend on it (continuum-findings.md:
it shortens the pseudo-time iteration). Needs 0/C (postProcess -func
writeCellCentres -time 0).
Usage: initialGuess.py CASE
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "tools"))
import foamFields  # noqa: E402


def main(case):
    g = foamFields.read_geometry(case, "cellGeometry")
    Rs, Omega = g["Rs"], g["Omega"]
    zb = g.get("zBottom", 0.0)
    H = g["H"] - zb
    RcTop = Rs*(1.0 - (H/Rs)**2.5)
    Wtop = 0.25*H
    C = foamFields.read_internal_field(os.path.join(case, "0", "C"))
    rows = []
    for x, y, z in C:
        r = math.hypot(x, y)
        zeta = min(max((z - zb)/H, 0.0), 1.0)
        Rc = Rs - (Rs - RcTop)*zeta
        W = max(Wtop*(1.0 - (1.0 - zeta)**2)**0.6, 1e-3)
        omega = 0.5 + 0.5*math.erf((r - Rc)/W)
        uphi = 2.0*math.pi*r*Omega*omega
        rows.append("(%.10g %.10g 0)" % (-uphi*y/r, uphi*x/r))
    path = os.path.join(case, "0", "U")
    with open(path) as f:
        text = f.read()
    field = "internalField   nonuniform List<vector>\n%d\n(\n%s\n);" % (
        len(rows), "\n".join(rows))
    text, n = re.subn(r"internalField\s+uniform\s+\([^)]*\)\s*;",
                      lambda m: field, text, count=1)
    if n != 1:
        raise SystemExit("initialGuess.py: no 'internalField uniform (...)' in "
                         + path)
    with open(path, "w") as f:
        f.write(text)
    print("initialGuess.py: erf band, R_c %.4g -> %.4g m, W_top %.3g m, "
          "%d cells" % (Rs, RcTop, Wtop, len(rows)))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else ".")
