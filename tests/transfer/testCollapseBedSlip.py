#!/usr/bin/python3
"""Unit test of bin/collapseBedSlip.py (the continuum collapse's bed slip,
the DEM's statistic) on a synthetic field by hand (no run): cells of DX =
1 mm, 8 columns x 4 rows numbered x fastest; d = 1 mm, so the columns with
centres below 2 mm from the walls (x = 0.5, 1.5, 6.5, 7.5 mm) are left out;
alpha 1 in the rows 0-2 and 0 above (the surface row 2); u_x = 0.1 m/s in
the first row, 1 m/s above: the ratio 0.1 in each kept column, except one
whose surface moves at 0.02 m/s (below u_min 0.05: left out) and one whose
granular layer is two rows thick (too thin to tell the first row from the
surface: left out). Exit 1 on a failure.
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path[:0] = [HERE, os.path.join(TOP, "bin")]
from transferChecks import check, close, finish  # noqa: E402
import collapseBedSlip as B  # noqa: E402

nx, ny, dx = 8, 4, 1e-3
U = np.zeros((nx*ny, 3))
alpha = np.zeros(nx*ny)
for j in range(ny):
    for i in range(nx):
        c = j*nx + i
        alpha[c] = 1.0 if j <= 2 else 0.0
        U[c, 0] = 0.1 if j == 0 else 1.0
# column 3: its surface slow; column 5: only rows 0-1 granular
for j in range(ny):
    U[j*nx + 3, 0] *= 0.02
alpha[2*nx + 5] = 0.0
got = B.column_ratios(U, alpha, nx, ny, dx, nx*dx, 1e-3, 0.05)
xs = [round(x*1e3, 6) for x, _ in got]
check(xs == [2.5, 4.5], "kept columns at x = %s mm (want 2.5, 4.5: walls, a slow and a thin one out)"
      % xs)
check(all(close(r, 0.1, 1e-12) for _, r in got), "ratios %s (0.1 by hand)" % [r for _, r in got])
finish()
