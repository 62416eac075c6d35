#!/usr/bin/python3
"""Resolution study of the erythrocyte in shear (issue 13, item 6): the normal cell at lambda = 0.1
run from rest to its periodic state on a ladder of meshes at several Ca, against the finest mesh
as the converged reference. Each run: SCHEME steps (Runge-Kutta-Chebyshev by default) at TOL,
the area constraint, the Poincaré steady test at STEADY, frames every 0.25.

    /usr/bin/python3 scripts/resolution_study.py --out DIR [--ca 0.35,1.1,1.5,3.48,11]
        [--meshes 10x6,10x8,10x10,10x12] [--scheme rkc] [--tol 1e-4] [--steady 1e-4] [--jobs 2] [--threads 1]
        [--extra KEY=VALUE ...]

writes DIR/<case>.h5 / .json and DIR/resolution.md (and .csv): per Ca and mesh, D_xy mean and
range, period, the largest edge kink over the last period's frames, steps, evaluations, wall
time, the differences of D_xy mean and range to the finest mesh of that Ca, and the difference
of the mean to its limit N_B -> infinity, estimated by Aitken's delta-squared from the three
finest meshes (when they are converged, equally spaced in N_B, and their two differences have
one sign and shrink; the geometric tail of the sequence, which the study's ladders follow).
Finished runs are reused, so the ladder can be extended one mesh at a time.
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


def scene(ca, ne, nb, scheme, tol, steady, t_end, shape, lam, extra):
    text = ("[cell]\nshape = \"%s\"\n[flow]\ntype = \"shear\"\ncapillary_number = %.10g\n"
            "viscosity_ratio = %g\n[mesh]\nelements = %d\npoints = %d\n"
            "[time]\nt_end = %g\nscheme = \"%s\"\ntolerance = %g\nuntil = \"steady\"\n"
            "steady_tolerance = %g\n[output]\nframe_interval = 0.25\ncheckpoint_interval = 2.0\n"
            % (shape, ca, lam, ne, nb, t_end, scheme, tol, steady))
    tables = {}
    for kv in extra:
        key, value = kv.split("=", 1)
        table, name = key.split(".", 1)
        tables.setdefault(table, []).append("%s = %s" % (name, value))
    for table, lines in tables.items():
        if "[%s]" % table in text:
            text = text.replace("[%s]\n" % table, "[%s]\n%s\n" % (table, "\n".join(lines)), 1)
        else:
            text += "[%s]\n%s\n" % (table, "\n".join(lines))
    return text


def max_kink(x):
    """Largest angle (degrees) between the normals of coincident node copies of one frame."""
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


def run(out, name, text, threads, vekta):
    base = os.path.join(out, name)
    if os.path.exists(base + ".json"):
        return
    with open(base + ".toml", "w") as f:
        f.write(text)
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    r = subprocess.run([vekta, "simulate", base + ".toml", "-o", base + ".h5", "--json", "--quiet"],
                       capture_output=True, text=True, env=env)
    with open(base + ".json", "w") as f:
        f.write(r.stdout if r.stdout.strip() else json.dumps({"status": "error", "stderr": r.stderr}))


def summarise(out, name):
    with open(os.path.join(out, name + ".json")) as f:
        j = json.load(f)
    row = {"status": j.get("status"), "wall": j.get("wall_seconds"), "steps": j.get("steps"),
           "evaluations": j.get("evaluations"), "t": (j.get("final") or {}).get("t")}
    st = j.get("steady") or {}
    row.update(converged=st.get("converged"), mean=st.get("D_xy_mean"), range=st.get("D_xy_range"),
               period=st.get("period"), t_start=st.get("t_start"))
    with h5py.File(os.path.join(out, name + ".h5"), "r") as h5:
        t, X = h5["frames/t"][()], h5["frames/x"][()]
        sel = [k for k in range(len(t)) if st.get("period") and
               st["t_start"] <= t[k] <= st["t_start"] + st["period"]] or [len(t) - 1]
        row["kink"] = max(max_kink(X[k]) for k in sel)
        row["kink_rest"] = max_kink(X[0])
    return row


def aitken_limit(rows):
    """The limit of the D_xy means of the three finest meshes by Aitken's delta-squared, or None.
    rows: ((N_E, N_B), summary) of one Ca, in ascending N_B. The estimate is the sequence's
    geometric tail; its correction term is the finest mesh's estimated error, not an independent
    check of it."""
    if len(rows) < 3 or len({m[0] for m, _ in rows}) != 1:
        return None
    (m1, r1), (m2, r2), (m3, r3) = rows[-3:]
    if not all(r["converged"] for r in (r1, r2, r3)) or m2[1] - m1[1] != m3[1] - m2[1]:
        return None
    d1, d2 = r2["mean"] - r1["mean"], r3["mean"] - r2["mean"]
    if d1 * d2 <= 0 or abs(d2) >= abs(d1):
        return None
    return r3["mean"] - d2 * d2 / (d2 - d1)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("--ca", default="0.35,1.1,1.5,3.48,11")
    ap.add_argument("--meshes", default="10x6,10x8,10x10,10x12")
    ap.add_argument("--scheme", default="rkc")
    ap.add_argument("--tol", type=float, default=1e-4)
    ap.add_argument("--steady", type=float, default=1e-4)
    ap.add_argument("--t-end", type=float, default=80.0)
    ap.add_argument("--shape", default="biconcave")
    ap.add_argument("--viscosity-ratio", type=float, default=0.1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--extra", nargs="*", default=[], help="TABLE.KEY=VALUE added to every scene")
    ap.add_argument("--vekta", default=VEKTA, help="the binary (default: build/vekta)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cas = [float(c) for c in a.ca.split(",")]
    meshes = [tuple(int(v) for v in m.split("x")) for m in a.meshes.split(",")]
    jobs = []
    for ca in cas:
        for ne, nb in meshes:
            name = "ca%g_%dx%d" % (ca, ne, nb)
            jobs.append((name, scene(ca, ne, nb, a.scheme, a.tol, a.steady, a.t_end, a.shape, a.viscosity_ratio, a.extra)))
    # Largest meshes first, so that the longest runs do not come last.
    jobs.sort(key=lambda j: -int(j[0].split("x")[-1]))
    with cf.ThreadPoolExecutor(a.jobs) as ex:
        list(ex.map(lambda j: run(a.out, j[0], j[1], a.threads, a.vekta), jobs))
    lines = ["| Ca | mesh | status | D_xy mean | D_xy range | period | mean - finest | range - finest | "
             "mean - limit | max kink over the period (deg) | kink at rest | t steady | steps | evaluations | "
             "wall s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    csv = ["ca,elements,points,status,D_xy_mean,D_xy_range,period,d_mean,d_range,d_mean_limit,kink,"
           "kink_rest,t,steps,evaluations,wall_s"]
    limits = {}
    for ca in cas:
        rows = sorted([(m, summarise(a.out, "ca%g_%dx%d" % (ca, m[0], m[1]))) for m in meshes],
                      key=lambda mr: (mr[0][1], mr[0][0]))
        finest = rows[-1][1]
        limit = limits[ca] = aitken_limit(rows)
        for (ne, nb), r in rows:
            ok = r["converged"] and finest["converged"]
            dm = r["mean"] - finest["mean"] if ok else float("nan")
            dr = r["range"] - finest["range"] if ok else float("nan")
            dl = r["mean"] - limit if limit is not None and r["converged"] else float("nan")
            lines.append("| %g | (%d,%d) | %s | %s | %s | %s | %+.1e | %+.1e | %+.1e | %.2f | %.2f | %s | %s | %s | %.0f |" % (
                ca, ne, nb, "converged" if r["converged"] else r["status"],
                "%.5f" % r["mean"] if r["mean"] is not None else "", "%.5f" % r["range"] if r["range"] else "",
                "%.3f" % r["period"] if r["period"] else "", dm, dr, dl, r["kink"], r["kink_rest"],
                "%.1f" % r["t"] if r["t"] else "", r["steps"], r["evaluations"], r["wall"] or 0))
            csv.append(",".join(str(v) for v in (ca, ne, nb, r["status"], r["mean"], r["range"], r["period"], dm, dr,
                                                  dl, r["kink"], r["kink_rest"], r["t"], r["steps"], r["evaluations"],
                                                  r["wall"])))
    with open(os.path.join(a.out, "resolution.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, "resolution.csv"), "w") as f:
        f.write("\n".join(csv) + "\n")
    print("\n".join(lines))
    for ca, limit in limits.items():
        if limit is not None:
            print("Ca %g: D_xy mean limit %.5f (Aitken, the three finest meshes)" % (ca, limit))


if __name__ == "__main__":
    main()
