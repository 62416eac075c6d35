#!/usr/bin/python3
"""Compare two vekta HDF5 files dataset by dataset, bit for bit.

Every dataset and attribute, the root's included, must be in both files with the same shape,
type and bytes. Skipped: names containing "wall", "time_s", "date", "host", "version",
"commit", "elapsed", "seconds" (clocks and builds) and "scene" (/scene/text and
/scene/resolved, which name the binary's defaults). Prints each difference and exits 1 if there is one; lists what was compared.
Used to show that a refactoring leaves results unchanged (issue 16): run the same scene with
the old and the new binary, then `h5_bitwise.py old.h5 new.h5`.
"""
import sys

import h5py
import numpy as np

SKIP = ("wall", "time_s", "date", "host", "version", "commit", "scene", "elapsed", "seconds")


def skipped(name):
    return any(s in name.lower() for s in SKIP)


def main(a_path, b_path):
    diffs, compared = [], 0
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        names, names_b = ["/"], ["/"]
        a.visit(names.append)
        b.visit(names_b.append)
        diffs += [f"{n}: only in {b_path}" for n in names_b if n not in a and not skipped(n)]
        for name in names:
            if name not in b:
                diffs.append(f"{name}: only in {a_path}")
                continue
            oa, ob = a[name], b[name]
            for key, va in oa.attrs.items():
                if skipped(key):
                    continue
                if key not in ob.attrs:
                    diffs.append(f"{name} @{key}: only in {a_path}")
                    continue
                vb = ob.attrs[key]
                compared += 1
                if np.asarray(va).tobytes() != np.asarray(vb).tobytes():
                    diffs.append(f"{name} @{key}: {va!r} != {vb!r}")
            if isinstance(oa, h5py.Dataset) and not skipped(name):
                compared += 1
                da, db = np.asarray(oa[()]), np.asarray(ob[()])
                if da.shape != db.shape or da.dtype != db.dtype or da.tobytes() != db.tobytes():
                    diffs.append(f"{name}: data differ")
    for d in diffs:
        print(d)
    print(f"{compared} datasets and attributes compared: {len(diffs)} difference(s)")
    return 1 if diffs else 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1], sys.argv[2]))
