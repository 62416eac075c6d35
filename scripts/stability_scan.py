#!/usr/bin/python3
"""Erythrocyte stability scan of issue 5 beyond the LORCA ramp (which covers the normal cell at
lambda = 0.1, Ca 0.35-35: protocols/lorca_standard.toml): the swollen cell at Ca 0.5-3 and the
normal cell at lambda = 1, 2, 5 and Ca = 2 (a_eq convention), each on mesh (10,4) with the
erythrocyte defaults, run until its period means agree to 0.01 or t = T_END.

    /usr/bin/python3 scripts/stability_scan.py [--out DIR] [--jobs 2] [--t-end 30]

writes DIR/<case>.h5 / .json and DIR/stability_scan.md: status (or the failure, with its time),
t reached, D_xy mean and range, regime, largest prestress, largest |area error| and
|volume error|, and the largest edge kink of the last frame. Finished runs are reused.
"""
import argparse
import concurrent.futures as cf
import json
import os
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VEKTA = os.path.join(ROOT, "build", "vekta")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from edge_kinks import gll_derivative_matrix  # noqa: E402


def scene(shape, ca, lam, t_end):
    return ("[cell]\nshape = \"%s\"\nlength_unit = \"a_eq\"\n[flow]\ntype = \"shear\"\n"
            "capillary_number = %g\nviscosity_ratio = %g\n[mesh]\nelements = 10\npoints = 4\n"
            "[time]\nt_end = %g\nscheme = \"adaptive\"\ntolerance = 1e-5\nuntil = \"steady\"\n"
            "steady_tolerance = 0.01\n[output]\nframe_interval = 0.5\ncheckpoint_interval = 2.0\n"
            % (shape, ca, lam, t_end))


def cases():
    out = [("swollen_ca%g" % ca, "biconcave_swollen", ca, 0.1) for ca in (0.5, 1.0, 2.0, 3.0)]
    out += [("normal_ca2_lambda%g" % lam, "biconcave", 2.0, lam) for lam in (1.0, 2.0, 5.0)]
    return out


def last_kink(h5):
    x = h5["frames/x"][-1]
    nb = x.shape[1]
    D = gll_derivative_matrix(nb)
    n = np.cross(np.einsum("ik,ejkd->ejid", D, x), np.einsum("jk,ekid->ejid", D, x))
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    groups = {}
    for c, p in enumerate(x.reshape(-1, 3)):
        groups.setdefault(tuple(np.round(p, 7)), []).append(c)
    N = n.reshape(-1, 3)
    return max(np.degrees(np.arccos(np.clip(N[a] @ N[b], -1, 1)))
               for g in groups.values() for i, a in enumerate(g) for b in g[i + 1:])


def run(out, name, shape, ca, lam, t_end):
    base = os.path.join(out, name)
    if os.path.exists(base + ".json"):
        return
    open(base + ".toml", "w").write(scene(shape, ca, lam, t_end))
    env = dict(os.environ, OMP_NUM_THREADS="1")
    with open(base + ".json", "w") as j, open(base + ".err", "w") as e:
        subprocess.run([VEKTA, "simulate", base + ".toml", "-o", base + ".h5", "--json", "--quiet"],
                       stdout=j, stderr=e, env=env)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default="stability_scan")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--t-end", type=float, default=30.0)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        list(pool.map(lambda c: run(a.out, *c, a.t_end), cases()))
    rows = ["| case | shape | Ca (a_eq) | lambda | status | t reached | D_xy mean | D_xy range | regime | "
            "converged | alpha max | max |area err| | max |volume err| | last-frame kink (deg) | wall s |",
            "|" + "---|" * 15]
    for name, shape, ca, lam in cases():
        base = os.path.join(a.out, name)
        try:
            j = json.load(open(base + ".json"))
        except (OSError, ValueError):
            rows.append("| %s | %s | %g | %g | no summary (see %s.err) |" % (name, shape, ca, lam, name))
            continue
        h = h5py.File(base + ".h5", "r")
        ts = h["timeseries"]
        st = j.get("steady", {})
        status = j["status"] if j["status"] != "failed" else "failed: " + j.get("failure", "")
        rows.append("| %s | %s | %g | %g | %s | %.2f | %.4f | %.4f | %s | %s | %.3f | %.1e | %.1e | %.1f | %.0f |" % (
            name, shape, ca, lam, status, ts["t"][-1], st.get("D_xy_mean", float("nan")),
            st.get("D_xy_range", float("nan")), st.get("regime", "-"), st.get("converged", False),
            np.max(ts["alpha"][()]), np.max(np.abs(ts["area_error"][()])),
            np.max(np.abs(ts["volume_error"][()])), last_kink(h), j.get("wall_seconds", float("nan"))))
    open(os.path.join(a.out, "stability_scan.md"), "w").write("\n".join(rows) + "\n")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
