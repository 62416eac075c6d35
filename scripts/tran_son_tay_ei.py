#!/usr/bin/env python3
"""Convert Tran-Son-Tay, Sutera & Rao (1984) Table I (young cells) to an EI-versus-stress curve.

Reads  data/published/tran_son_tay_1984_young.csv
Writes data/published/tran_son_tay_1984_young_ei.csv  (shear_stress_Pa, EI, EI_sd)

  sigma = mu * shear_rate,  mu = 35 mPa s (the paper's medium, 35 +/- 1 mPa s)
  EI    = (A - c) / (A + c),  A = (a cos theta)*, c = c*  (top-view half-length and half-width)
  EI_sd = 2 / (A + c)^2 * sqrt(c^2 sd_A^2 + A^2 sd_c^2)
          (first-order propagation: dEI/dA = 2c/(A+c)^2, dEI/dc = -2A/(A+c)^2,
           assuming the errors of A and c are independent).
Standard library only. Usage: python3 scripts/tran_son_tay_ei.py [repo_root]
"""
import csv
import math
import pathlib
import sys

MEDIUM_VISCOSITY_PA_S = 35e-3


def elongation_index(a, c, sd_a, sd_c):
    """EI = (a - c)/(a + c) and its first-order SD for independent errors of a and c."""
    ei = (a - c) / (a + c)
    sd = 2.0 / (a + c) ** 2 * math.sqrt((c * sd_a) ** 2 + (a * sd_c) ** 2)
    return ei, sd


def read_rows(path):
    with open(path, newline="") as f:
        lines = [line for line in f if not line.startswith("#")]
    return list(csv.DictReader(lines))


HEADER = """\
# Derived from tran_son_tay_1984_young.csv (Tran-Son-Tay R., Sutera S.P., Rao P.R. 1984, Biophys. J. 46:65-72, Table I, young cells, N = 30, mean and SD)
# by scripts/tran_son_tay_ei.py. Rheoscope top view; medium PBS + dextran, 35 mPa s, 22-24 C.
# shear_stress_Pa = 35 mPa s * shear rate. EI = (acostheta - c)/(acostheta + c) of the mean half-length and half-width.
# EI_sd: first-order propagation of the SDs of acostheta and c, 2/(A+c)^2 * sqrt(c^2 sd_A^2 + A^2 sd_c^2), assuming independent errors.
# The SDs are of the cell population (N = 30), not of the mean; the 1 mPa s viscosity uncertainty is not propagated.
"""


def main():
    root = pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent
    src = root / "data" / "published" / "tran_son_tay_1984_young.csv"
    dst = root / "data" / "published" / "tran_son_tay_1984_young_ei.csv"
    out = [HEADER, "shear_stress_Pa,EI,EI_sd\n"]
    for row in read_rows(src):
        sigma = MEDIUM_VISCOSITY_PA_S * float(row["shear_rate_per_s"])
        ei, sd = elongation_index(float(row["acostheta_um"]), float(row["c_um"]),
                                  float(row["acostheta_sd_um"]), float(row["c_sd_um"]))
        out.append(f"{sigma:.4f},{ei:.4f},{sd:.4f}\n")
    dst.write_text("".join(out))
    print(f"wrote {dst}")


if __name__ == "__main__":
    main()
