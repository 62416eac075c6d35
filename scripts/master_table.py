#!/usr/bin/python3
"""The markdown table of a curve file, as data/SOURCES.md shows the shipped master curves:
    /usr/bin/python3 scripts/master_table.py data/model/normal_lambda0.2.curve.h5
one row per case: Ca, converged, D_xy mean, range, p05, p95, diffraction EI, period (s at the
labelling stress), tank-treading frequency (Hz) and wall time (s). A case that did not converge
shows dashes: its values are not a periodic state.
"""
import sys

import h5py


def main(path):
    with h5py.File(path, "r") as f:
        c = f["curve"]
        cols = {k: c[k][()] for k in c.keys()}
    print("| Ca | converged | D_xy mean | range | p05 | p95 | EI (diffraction) | period (s at 30 mPa·s) "
          "| tank-treading (Hz) | wall (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for i, ca in enumerate(cols["capillary_number"]):
        wall = f"{cols['wall_seconds'][i]:.0f}"
        if not cols["converged"][i]:
            print(f"| {ca:.3g} | no | — | — | — | — | — | — | — | {wall} |")
            continue
        print(f"| {ca:.3g} | yes | {cols['D_xy_mean'][i]:.4f} | {cols['D_xy_range'][i]:.4f} "
              f"| {cols['D_xy_p05'][i]:.4f} | {cols['D_xy_p95'][i]:.4f} | {cols['EI_diffraction'][i]:.4f} "
              f"| {cols['period_s'][i]:.3f} | {cols['tank_treading_Hz'][i]:.2f} | {wall} |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
