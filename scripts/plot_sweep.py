#!/usr/bin/python3
"""The RMS distributions of a skid-sim sweep per controller (Debian's python3-matplotlib).

  plot_sweep.py SWEEP_CSV OUT_PNG

One panel per figure (RMS p~x, p~y, p~theta, position RMS): a histogram per controller over its completed runs,
with the failure rate in the legend.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"iol": "Proposed (IOL)", "dfl": "Caracciolo et al. (DFL)", "backstepping": "Jun et al. (substitute)"}
FIGURES = [("rms_x_m", "RMS p~x [m]"), ("rms_y_m", "RMS p~y [m]"), ("rms_theta_rad", "RMS p~theta [rad]"),
           ("rms_position_m", "position RMS [m]")]


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    with open(argv[1], newline="") as f:
        rows = list(csv.DictReader(line for line in f if not line.startswith("# ")))
    by_ctrl = {}
    for r in rows:
        by_ctrl.setdefault(r["controller"], []).append(r)
    fig, axes = plt.subplots(2, 2, figsize=(10, 7))
    for ax, (col, label) in zip(axes.flat, FIGURES):
        for ctrl, rs in by_ctrl.items():
            done = [float(r[col]) for r in rs if r["completed"] == "1"]
            rate = 1 - len(done) / len(rs)
            if done:
                ax.hist(done, bins=30, histtype="step", label=f"{LABELS.get(ctrl, ctrl)} (failed {rate:.0%})")
        ax.set_xlabel(label)
        ax.set_ylabel("runs")
    axes.flat[0].legend(fontsize="small")
    runs = len({r["run"] for r in rows})
    fig.suptitle(f"{runs} runs x {len(by_ctrl)} controllers: {argv[1]}")
    fig.tight_layout()
    fig.savefig(argv[2], dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
