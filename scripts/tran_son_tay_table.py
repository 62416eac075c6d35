#!/usr/bin/python3
"""Tran-Son-Tay et al. 1984 comparison (docs/validation.md §G) of a `vekta protocol` run of
protocols/tran_son_tay_1984.toml: per shear rate, the model's time-averaged D_xy against the
measured top-view EI, and the membrane tank-treading frequency against Table I (model / measured).
    /usr/bin/python3 scripts/tran_son_tay_table.py CURVE.h5 [> table.md]
"""
import csv
import math
import os
import sys

import h5py

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def rows(path):
    return [r for r in csv.DictReader(l for l in open(path) if not l.startswith("#"))]


def main(curve):
    c = h5py.File(curve, "r")["curve"]
    freq = rows(os.path.join(ROOT, "data/published/tran_son_tay_1984_young.csv"))
    ei = rows(os.path.join(ROOT, "data/published/tran_son_tay_1984_young_ei.csv"))
    print("| shear rate 1/s | stress Pa | Ca (a_eq) | D_xy model | EI measured | diff | "
          "omega model rad/s | omega measured rad/s | ratio | converged |")
    print("|" + "---|" * 10)
    for k in range(len(c["shear_stress_Pa"])):
        sigma = c["shear_stress_Pa"][k]
        f = min(freq, key=lambda r: abs(float(r["shear_rate_per_s"]) * 0.035 - sigma))
        e = min(ei, key=lambda r: abs(float(r["shear_stress_Pa"]) - sigma))
        omega = 2 * math.pi * c["tank_treading_Hz"][k]
        measured = float(f["tt_freq_rad_per_s"])
        print("| %s | %.3f | %.2f | %.4f | %.4f +- %.4f | %+.4f | %.2f | %.2f +- %s | %.2f | %s |" % (
            f["shear_rate_per_s"], sigma, c["capillary_number"][k], c["D_xy_mean"][k], float(e["EI"]),
            float(e["EI_sd"]), c["D_xy_mean"][k] - float(e["EI"]), omega, measured, f["tt_freq_sd_rad_per_s"],
            omega / measured, bool(c["converged"][k])))


if __name__ == "__main__":
    main(sys.argv[1])
