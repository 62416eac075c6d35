#!/usr/bin/python3
"""The simulated D_xy(Ca) curves of `vekta protocol` runs with the dissertation's regression
D_xy = 0.3663 log10(Ca) + 0.1133 overlaid (solid on its range 1.25 <= Ca <= 2.25, dashed
beyond), Ca in the a_eq convention; error bars span each case's D_xy min-max. gnuplot, PNG.
    /usr/bin/python3 scripts/plot_curves.py OUT.png CURVE.h5 [CURVE.h5 ...]
"""
import os
import re
import subprocess
import sys
import tempfile

import h5py

R0_OVER_AEQ = 3.91 / 2.82154


def main(out, curves):
    tmp = tempfile.mkdtemp(prefix="vekta_plot_")
    plots = []
    for k, path in enumerate(curves):
        f = h5py.File(path, "r")
        text = f["protocol/text"][()].decode()
        name = re.search(r'name\s*=\s*"([^"]+)"', text)
        r0 = re.search(r'length_unit\s*=\s*"R0"', text) is not None
        c = f["curve"]
        dat = os.path.join(tmp, "c%d.dat" % k)
        with open(dat, "w") as d:
            for i in range(len(c["capillary_number"])):
                if not c["converged"][i]:
                    continue
                ca = c["capillary_number"][i] / (R0_OVER_AEQ if r0 else 1.0)
                mean, lo = c["D_xy_mean"][i], c["D_xy_mean"][i] - 0.5 * c["D_xy_range"][i]
                d.write("%g %g %g %g\n" % (ca, mean, mean - c["D_xy_range"][i] / 2, mean + c["D_xy_range"][i] / 2))
        label = (name.group(1) if name else os.path.basename(path)).replace("_", " ")
        plots.append("'%s' u 1:2:3:4 w yerrorlines pt 7 ps 1.2 lw 2 t '%s'" % (dat, label))
    script = """set terminal pngcairo size 1000,700 font 'DejaVu Sans,13'
set output '%s'
set logscale x
set xlabel 'Ca = a_{eq} {/Symbol s} / G_s'
set ylabel 'time-averaged D_{xy} (bars: min-max over the oscillation)'
set key top left
set grid
f(x) = 0.3663*log10(x) + 0.1133
plot [0.2:50] [0:0.8] (x >= 1.25 && x <= 2.25 ? f(x) : 1/0) lw 3 lc 'black' t 'dissertation regression (1.25-2.25)', \\
  (x < 1.25 || x > 2.25 ? f(x) : 1/0) lw 1 dt 2 lc 'black' t 'regression extended', \\
  %s
""" % (out, ", \\\n  ".join(plots))
    gp = os.path.join(tmp, "plot.gp")
    open(gp, "w").write(script)
    subprocess.run(["gnuplot", gp], check=True)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
