"""Read OpenFOAM ASCII volume fields (internal values) with numpy.

Test and post-processing code of the tutorials: no OpenFOAM Python bindings,
only the ASCII format of v1912 (writeFormat ascii).
"""
import os
import re

import numpy as np


def time_directories(case):
    """The numeric time directories of a case, sorted by value."""
    times = []
    for name in os.listdir(case):
        try:
            value = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name)):
            times.append((value, name))
    return [name for _, name in sorted(times)]


def latest_time(case):
    times = time_directories(case)
    if not times:
        raise RuntimeError("no time directories in " + case)
    return times[-1]


def _body(text, keyword):
    m = re.search(r"^\s*" + keyword + r"\s+(.*)", text, re.M | re.S)
    if not m:
        raise RuntimeError("no entry '%s'" % keyword)
    return m.group(1)


def read_internal_field(path, n_cells=None):
    """Internal values of a volScalarField (shape (n,)) or volVectorField
    (shape (n, 3)). A uniform field needs n_cells."""
    with open(path) as f:
        text = f.read()
    body = _body(text, "internalField")
    if body.startswith("uniform"):
        if n_cells is None:
            raise RuntimeError(path + ": uniform field, give n_cells")
        value = body[len("uniform"):].split(";")[0].strip()
        if value.startswith("("):
            v = np.array([float(x) for x in value.strip("()").split()])
            return np.tile(v, (n_cells, 1))
        return np.full(n_cells, float(value))
    m = re.match(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", body)
    if not m:
        raise RuntimeError(path + ": cannot parse internalField")
    kind, n = m.group(1), int(m.group(2))
    start = m.end()
    # The list ends at the ')' that balances its '(' (short lists are
    # written on one line)
    depth, end = 1, start
    while depth > 0:
        ch = body[end]
        depth += (ch == "(") - (ch == ")")
        end += 1
    data = body[start:end - 1]
    if kind == "scalar":
        values = np.array(data.split(), dtype=float)
    elif kind == "vector":
        values = np.array(data.replace("(", " ").replace(")", " ").split(),
                          dtype=float).reshape(-1, 3)
    else:
        raise RuntimeError(path + ": unsupported List<%s>" % kind)
    if len(values) != n:
        raise RuntimeError(path + ": read %d values, expected %d"
                           % (len(values), n))
    return values


def read_field(case, time, name, n_cells=None):
    return read_internal_field(os.path.join(case, time, name), n_cells)


def read_dict_scalars(path):
    """Every plain 'key value;' line of a dictionary file (e.g. a geometry
    file that Allrun writes), as {key: float}."""
    values = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"^\s*(\w+)\s+([-+0-9.eE]+)\s*;", line)
            if m:
                values[m.group(1)] = float(m.group(2))
    return values


def read_geometry(case, name="geometry"):
    """read_dict_scalars of CASE/system/NAME, the geometry file that a
    tutorial's Allrun writes (system/geometry; the split-bottom cell's
    system/cellGeometry)."""
    return read_dict_scalars(os.path.join(case, "system", name))


def read_dict_scalar(path, key):
    """A plain 'key value;' entry of a dictionary file (first match)."""
    with open(path) as f:
        text = f.read()
    m = re.search(r"^\s*" + re.escape(key) + r"\s+([-+0-9.eE]+)\s*;",
                  text, re.M)
    if not m:
        raise RuntimeError("%s: no scalar entry '%s'" % (path, key))
    return float(m.group(1))


def set_internal_field(path, values):
    """Replace the internalField of a field file by nonuniform values
    (shape (n,) scalars or (n, 3) vectors)."""
    values = np.asarray(values, dtype=float)
    if values.ndim == 1:
        kind = "scalar"
        items = ["%.17g" % v for v in values]
    else:
        kind = "vector"
        items = ["(%.17g %.17g %.17g)" % tuple(v) for v in values]
    entry = "internalField   nonuniform List<%s>\n%d\n(\n%s\n)\n;" % (
        kind, len(items), "\n".join(items))
    with open(path) as f:
        text = f.read()
    text, n = re.subn(r"^internalField\s+uniform[^;]*;", lambda m: entry,
                      text, count=1, flags=re.M)
    if n != 1:
        raise RuntimeError(path + ": no uniform internalField to replace")
    with open(path, "w") as f:
        f.write(text)


def max_relative_difference(a, b):
    """max over cells of |a - b| / max |a|: scalars by absolute value,
    vectors (shape (n, 3)) by magnitude (serial vs parallel checks)."""
    a = np.asarray(a)
    b = np.asarray(b)
    if a.shape != b.shape:
        raise RuntimeError("shapes differ: %s vs %s" % (a.shape, b.shape))
    mag = (lambda x: np.abs(x)) if a.ndim == 1 else (lambda x: np.linalg.norm(x, axis=1))
    scale = np.max(mag(a))
    diff = np.max(mag(a - b))
    return float(diff/scale) if scale > 0 else float(diff)
