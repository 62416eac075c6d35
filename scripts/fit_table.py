#!/usr/bin/python3
"""G_s fitted to the three shipped measured curves against one model curve (issue 6), each on a
stress window inside the model's Ca span, with the per-point inversion G_s(sigma).
    /usr/bin/python3 scripts/fit_table.py CURVE.h5 [OUTDIR]
runs `vekta fit ... --per-point --json --stress-range LO HI` for each curve (windows below),
writes OUTDIR/fit_<name>.json and prints a markdown table.
"""
import json
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VEKTA = os.path.join(ROOT, "build", "vekta")
# (name, csv, window): windows keep every fitted point inside the model's Ca range for G_s in
# its admissible interval; TST's points above 4 Pa exceed the largest simulated D_xy (0.51).
CURVES = [
    ("LoRRca healthy (2024)", "data/published/lorrca_healthy_blank_2024.csv", (0.29, 5.4)),
    ("Czaja et al. healthy", "data/published/ektacytometry_healthy_czaja.csv", (0.29, 5.4)),
    ("Tran-Son-Tay 1984 young", "data/published/tran_son_tay_1984_young_ei.csv", (0.99, 4.1)),
]


def main(curve, outdir):
    os.makedirs(outdir, exist_ok=True)
    print("| data | window Pa | points | G_s uN/m | 95 % interval | reduced chi2 | per-point G_s (stress Pa: G_s) |")
    print("|---|---|---|---|---|---|---|")
    for name, csv, (lo, hi) in CURVES:
        r = subprocess.run([VEKTA, "fit", os.path.join(ROOT, csv), "--model", curve, "--per-point", "--json",
                            "--stress-range", str(lo), str(hi)], capture_output=True, text=True)
        tag = name.split()[0].lower().replace("-", "_")
        if r.returncode != 0:
            print("| %s | %g-%g | - | fit failed (exit %d): %s |" % (name, lo, hi, r.returncode, r.stderr.strip()))
            continue
        j = json.loads(r.stdout)
        open(os.path.join(outdir, "fit_%s.json" % tag), "w").write(r.stdout)
        pp = ", ".join("%.3g: %s" % (p["shear_stress_Pa"], "%.2f" % p["G_s_uN_per_m"] if p["inside"] else "outside")
                       for p in j["per_point"])
        print("| %s | %g-%g | %d | %.3f | [%.3f, %.3f] | %.2f | %s |" % (
            name, lo, hi, len(j["residuals"]), j["G_s_uN_per_m"], j["ci95_uN_per_m"][0], j["ci95_uN_per_m"][1],
            j["reduced_chi2"], pp))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "fits")
