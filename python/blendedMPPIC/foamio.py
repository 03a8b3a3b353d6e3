"""Read OpenFOAM ascii fields (lagrangian IOFields and volField internal
fields) into numpy arrays.  Only what the tests and post-processing need:
uniform or nonuniform List<scalar>, List<vector>, List<label>; and the
table of a surfaceFieldValue function object."""

import glob
import os
import re
import numpy as np

_header_end = re.compile(r"^// \* \* \*.*$", re.M)


def _body(path):
    with open(path) as f:
        text = f.read()
    m = _header_end.search(text)
    return text[m.end():] if m else text


def _parse_list(s):
    """s starts at 'N\\n(' or 'N{value}' ; returns np.array."""
    s = s.lstrip()
    m = re.match(r"(\d+)\s*(\{|\()", s)
    if not m:
        raise ValueError("not an OpenFOAM list: %r" % s[:40])
    n = int(m.group(1))
    if m.group(2) == "{":
        inner = s[m.end():s.index("}", m.end())].strip()
        val = _parse_value(inner)
        return np.tile(val, (n, 1)) if val.ndim else np.full(n, float(val))
    # nonuniform list: find matching closing paren
    depth = 0
    start = m.end() - 1
    for i in range(start, len(s)):
        c = s[i]
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                end = i
                break
    inner = s[start + 1:end]
    if "(" in inner:
        vals = re.findall(r"\(([^()]*)\)", inner)
        arr = np.array([[float(x) for x in v.split()] for v in vals])
        return arr.reshape(n, -1) if n else np.zeros((0, 3))
    arr = np.array([float(x) for x in inner.split()])
    assert arr.size == n, (arr.size, n)
    return arr


def _parse_value(s):
    s = s.strip()
    if s.startswith("("):
        return np.array([float(x) for x in s.strip("()").split()])
    return np.array(float(s))


def read_list(path):
    """A lagrangian IOField (scalar, label or vector) as a numpy array."""
    return _parse_list(_body(path))


def read_internal(path, ncells=None):
    """internalField of a volField, or the value of a DimensionedField."""
    b = _body(path)
    m = re.search(r"(?:internalField|\nvalue)\s+(uniform|nonuniform)\s+", b)
    rest = b[m.end():]
    if m.group(1) == "uniform":
        val = _parse_value(rest[:rest.index(";")])
        if ncells is None:
            return val
        return np.tile(val, (ncells, 1)) if val.ndim else np.full(ncells, float(val))
    rest = re.sub(r"^List<\w+>\s*", "", rest)
    return _parse_list(rest)


def cloud_times(case, t0=-np.inf, t1=np.inf, cloud="kinematicCloud"):
    """The names of a case's time folders in t0 <= t <= t1 that hold the
    cloud, in time order."""
    return sorted((d for d in os.listdir(case)
                   if re.match(r"^[0-9.eE+-]+$", d) and t0 - 1e-9 <= float(d) <= t1 + 1e-9
                   and os.path.isdir(os.path.join(case, d, "lagrangian", cloud))),
                  key=float)


def read_cloud(case, time, fields=("typeId", "nParticle", "d", "rho", "U"),
               cloud="kinematicCloud"):
    """Parcel fields of a cloud at one time as a dict of arrays; typeId as
    int, and 'mass' (nParticle rho pi/6 d^3) when those fields are read."""
    d = os.path.join(case, time, "lagrangian", cloud)
    out = {f: read_list(os.path.join(d, f)) for f in fields}
    if "typeId" in out:
        out["typeId"] = out["typeId"].astype(int)
    if all(k in out for k in ("nParticle", "rho", "d")):
        out["mass"] = out["nParticle"]*out["rho"]*np.pi/6*out["d"]**3
    return out


def read_parcels(case, time, fields, cloud="kinematicCloud"):
    """read_cloud's fields with each parcel's identity, 'key' (origProcId,
    origId as one integer), the parcels sorted by it: the same parcels of two
    runs or two times line up row by row."""
    out = read_cloud(case, time, tuple(fields) + ("origProcId", "origId"), cloud)
    out["key"] = out["origProcId"].astype(np.int64)*10**9 + out["origId"].astype(np.int64)
    order = np.argsort(out["key"])
    return {k: v[order] for k, v in out.items()}


def surface_field_value(case, name):
    """Time, value and the surface's area (its header's 'Area :') of the
    surfaceFieldValue function object name of a case (postProcessing/
    <name>/<t0>/surfaceFieldValue.dat): restarts add a folder per start
    time, joined in time order, a later start replacing the rows it
    repeats."""
    rows, area = {}, None
    files = sorted(glob.glob(os.path.join(case, "postProcessing", name, "*", "surfaceFieldValue.dat")),
                   key=lambda p: float(os.path.basename(os.path.dirname(p))))
    if not files:
        raise SystemExit("no postProcessing/%s in %s" % (name, case))
    for f in files:
        for line in open(f):
            if line.startswith("#"):
                m = re.match(r"#\s*Area\s*:\s*(\S+)", line)
                if m:
                    area = float(m.group(1))
                continue
            t, v = line.split()[:2]
            rows[round(float(t), 12)] = float(v)
    t = np.array(sorted(rows))
    return t, np.array([rows[k] for k in t]), area
