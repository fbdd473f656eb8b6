#!/usr/bin/python3
"""Compare volume fields of two time directories (serial vs parallel).

    compareFields.py DIR_A DIR_B FIELD... [--tolerance 1e-6]

For each field: max over cells of |a - b| / max|a| (vectors: magnitudes of
the difference and of a). Prints one line per field and exits non-zero if
any exceeds the tolerance.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import foamFields  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("fields", nargs="+")
    ap.add_argument("--tolerance", type=float, default=1e-6)
    args = ap.parse_args()
    worst = 0.0
    for name in args.fields:
        a = foamFields.read_internal_field(os.path.join(args.a, name))
        b = foamFields.read_internal_field(os.path.join(args.b, name))
        rel = foamFields.max_relative_difference(a, b)
        worst = max(worst, rel)
        print("%-6s max relative difference %.3e (tolerance %.1e)"
              % (name, rel, args.tolerance))
    sys.exit(0 if worst <= args.tolerance else 1)


if __name__ == "__main__":
    main()
