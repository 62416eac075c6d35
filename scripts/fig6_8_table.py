#!/usr/bin/python3
"""Dissertation Fig. 6.8 / Table 6.1 comparison of a `vekta protocol` curve (docs/validation.md §F).

For each case: the time-averaged D_xy and its range against the regression
D_xy = 0.3663 log10(Ca) + 0.1133 under both readings of the dissertation's Ca = l sigma / G_s
(l = a_eq, 2.8215 um, or l = R0, 3.91 um), against the natural-log variant, and against the
Table 6.1 range; with the largest prestress and area error over the averaging window.
    /usr/bin/python3 scripts/fig6_8_table.py CURVE.h5 [> table.md]
"""
import math
import os
import re
import sys

import h5py
import numpy as np

R0_OVER_AEQ = 3.91 / 2.82154  # Evans-Fung normal cell (docs/validation.md §A)
TABLE_6_1 = {1.25: 0.127, 1.5: 0.128, 1.75: 0.128, 2.0: 0.127, 2.25: 0.126}


def regression(ca, log=math.log10):
    return 0.3663 * log(ca) + 0.1133


def main(path):
    f = h5py.File(path, "r")
    text = f["protocol/text"][()].decode()
    unit = "R0" if re.search(r'length_unit\s*=\s*"R0"', text) else "a_eq"
    c = f["curve"]
    ca = c["capillary_number"][()]
    ca_aeq = ca if unit == "a_eq" else ca / R0_OVER_AEQ
    ca_r0 = ca if unit == "R0" else ca * R0_OVER_AEQ
    print("| Ca (a_eq) | Ca (R0) | D_xy mean | reg. at Ca(a_eq) | diff | reg. at Ca(R0) | diff | "
          "reg. ln, Ca(a_eq) | D_xy range | Table 6.1 | converged | t_end | alpha max | "
          "area err. max | mesh | wall s |")
    print("|" + "---|" * 16)
    cases = os.path.join(os.path.dirname(os.path.abspath(path)), os.path.basename(path) + ".cases")
    for k in range(len(ca)):
        h = h5py.File(os.path.join(cases, "case_%03d.h5" % k), "r")
        ts = h["timeseries"]
        t = ts["t"][()]
        t0 = float(np.ravel(h["steady/t_start"][()])[0]) if "steady/t_start" in h else 0.0
        window = t >= t0
        d, rng = c["D_xy_mean"][k], c["D_xy_range"][k]
        a_eq_reg, r0_reg = regression(ca_aeq[k]), regression(ca_r0[k])
        table = TABLE_6_1.get(round(ca_aeq[k] if unit == "a_eq" else ca_r0[k], 2), float("nan"))
        print("| %.3f | %.3f | %.4f | %.4f | %+.4f | %.4f | %+.4f | %.4f | %.4f | %.3f | %s | %.1f | %.3f | %.1e | "
              "(10,%d) | %.0f |" % (
                  ca_aeq[k], ca_r0[k], d, a_eq_reg, d - a_eq_reg, r0_reg, d - r0_reg,
                  regression(ca_aeq[k], math.log), rng, table, bool(c["converged"][k]), t[-1],
                  np.max(ts["alpha"][()][window]), np.max(np.abs(ts["area_error"][()][window])),
                  int(c["mesh_points"][k]), c["wall_seconds"][k]))


if __name__ == "__main__":
    main(sys.argv[1])
