#!/usr/bin/env python3
"""Two results.h5 files of the same scene, compared bit for bit (scripts/same-results).

Every dataset and every attribute must be equal, NaN equal to NaN; what differs between two runs
of one build anyway is left out: the wall clock (timeseries/wall_seconds and the root attribute
wall_seconds) and the version string. Prints each difference (its path, the first differing
index, both values) and exits 1 if there is any, 0 if none, 2 if a file cannot be read.
"""
import sys

import h5py
import numpy as np

SKIP = {"/timeseries/wall_seconds", "/@wall_seconds", "/@rbcx_version"}


def entries(f):
    """Path -> value of every dataset and attribute in the file."""
    out = {}

    def attrs(path, obj):
        for k, v in obj.attrs.items():
            out[f"{path}/@{k}" if path != "/" else f"/@{k}"] = v

    attrs("/", f)

    def visit(name, obj):
        path = "/" + name
        if isinstance(obj, h5py.Dataset):
            out[path] = obj[()]
        attrs(path, obj)

    f.visititems(visit)
    return {k: v for k, v in out.items() if k not in SKIP}


def same(a, b):
    """Equal bit for bit as values: the same shape and type, NaN where the other has NaN."""
    a, b = np.asarray(a), np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False, f"shape/type {a.shape} {a.dtype} vs {b.shape} {b.dtype}"
    if a.dtype.kind == "f":
        eq = (a == b) | (np.isnan(a) & np.isnan(b))
    else:
        eq = a == b
    eq = np.asarray(eq)
    if eq.all():
        return True, ""
    i = np.unravel_index(np.argmin(eq), eq.shape) if eq.shape else ()
    return False, f"first at index {tuple(int(k) for k in i)}: {a[i]!r} vs {b[i]!r}"


def main(argv):
    if len(argv) != 3:
        print("usage: same_results.py A.h5 B.h5", file=sys.stderr)
        return 2
    try:
        with h5py.File(argv[1], "r") as fa, h5py.File(argv[2], "r") as fb:
            ea, eb = entries(fa), entries(fb)
    except OSError as e:
        print(f"cannot read: {e}", file=sys.stderr)
        return 2
    differences = []
    for k in sorted(set(ea) | set(eb)):
        if k not in ea or k not in eb:
            differences.append(f"{k}: only in {'B' if k not in ea else 'A'}")
            continue
        ok, why = same(ea[k], eb[k])
        if not ok:
            differences.append(f"{k}: {why}")
    for d in differences:
        print(d)
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
