"""PASS/FAIL lines of the transfer suite's Python unit tests (a test calls
check for each assertion and exits with finish())."""
import sys

failures = [0]


def check(ok, text):
    failures[0] += 0 if ok else 1
    print("%s %s" % ("PASS" if ok else "FAIL", text))


def close(a, b, tol=1e-9):
    """a equals b to tol relative (absolute below 1)."""
    return abs(a - b) <= tol*max(1.0, abs(b))


def finish():
    print("%d failure(s)" % failures[0])
    sys.exit(1 if failures[0] else 0)
