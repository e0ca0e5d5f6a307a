#!/usr/bin/python3
"""Plots of skid-sim runs (Debian's python3-matplotlib).

  plot_runs.py --out DIR --paper STEM...   the paper's Figures 3, 4, 6, 7, 9, 10 from the paper-mode runs
  plot_runs.py --out DIR --runs STEM...    a path plot and an error plot per run
  plot_runs.py --out DIR --firmware-paths STEM...   one figure: each scenario's firmware-mode paths, all
                                           controllers over the reference path (firmware_paths.png)

STEM is a run's file stem: STEM.control.csv and STEM.plant.csv (written by skid-sim).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"iol": "Proposed (IOL)", "dfl": "Caracciolo et al. (DFL)", "backstepping": "Jun et al. (substitute)"}
STYLES = {"iol": "-", "dfl": "--", "backstepping": ":"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    cols = {}
    for key in rows[0].keys() if rows else []:
        vals = []
        for r in rows:
            try:
                vals.append(float(r[key]))
            except ValueError:
                vals.append(float("nan"))
        cols[key] = vals
    return cols


def run_info(stem):
    base = os.path.basename(stem)
    scenario, controller, mode = base.rsplit("_", 2)
    return scenario, controller, mode


def load(stem):
    return read(stem + ".control.csv"), read(stem + ".plant.csv")


def path_plot(ax, runs, title):
    ref_drawn = False
    for controller, (c, p) in runs:
        if not ref_drawn:
            ax.plot(c["Xzr_m"], c["Yzr_m"], color="0.6", lw=2.5, label="reference $z_r$")
            ref_drawn = True
        ax.plot(c["Xz_m"], c["Yz_m"], STYLES.get(controller, "-"), lw=1.3, label=LABELS.get(controller, controller))
    ax.set_xlabel("X [m]")
    ax.set_ylabel("Y [m]")
    ax.set_title(title)
    ax.axis("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)


def error_plot(fig, runs, title, label_of=None):
    axes = fig.subplots(3, 1, sharex=True)
    names = [("ptilde_x_m", r"$\tilde p_x$ [m]"), ("ptilde_y_m", r"$\tilde p_y$ [m]"),
             ("ptilde_theta_rad", r"$\tilde p_\theta$ [rad]")]
    for key, (col, label) in enumerate(names):
        ax = axes[key]
        for name, (c, p) in runs:
            lab = label_of(name) if label_of else LABELS.get(name, name)
            ax.plot(p["t_s"], p[col], STYLES.get(name, "-"), lw=1.2, label=lab)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_title(title)
    axes[0].legend(fontsize=8, loc="upper right")
    axes[-1].set_xlabel("t [s]")


def paper_figures(out, stems):
    by = {}
    for s in stems:
        scenario, controller, mode = run_info(s)
        by.setdefault(scenario, {})[controller] = load(s)
    written = []
    # Figures 3 and 4: the proposed controller on the circle at W_r = 1, 2, 3.
    circles = [(w, by.get("paper-circle-w%d" % w, {}).get("iol")) for w in (1, 2, 3)]
    circles = [(w, r) for w, r in circles if r is not None]
    if circles:
        fig, ax = plt.subplots(figsize=(6.5, 6))
        c0 = circles[0][1][0]
        ax.plot(c0["Xzr_m"], c0["Yzr_m"], color="0.6", lw=2.5, label="reference $z_r$")
        for w, (c, p) in circles:
            ax.plot(c["Xz_m"], c["Yz_m"], lw=1.2, label="$W_r$ = %d rad/s" % w)
        ax.set_xlabel("X [m]")
        ax.set_ylabel("Y [m]")
        ax.axis("equal")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        ax.set_title("Figure 3: circle, proposed controller")
        written.append(save(fig, out, "fig3_circle_paths.png"))
        fig = plt.figure(figsize=(8, 7))
        error_plot(fig, [("W%d" % w, r) for w, r in circles], "Figure 4: circle, tracking errors",
                   label_of=lambda n: "$W_r$ = %s rad/s" % n[1:])
        written.append(save(fig, out, "fig4_circle_errors.png"))
    for scen, fpath, ferr, title in (("paper-poly", "fig6_poly_paths.png", "fig7_poly_errors.png", "polynomial path"),
                                     ("paper-sine", "fig9_sine_paths.png", "fig10_sine_errors.png", "sine path")):
        runs = [(k, by[scen][k]) for k in ("dfl", "backstepping", "iol") if k in by.get(scen, {})]
        if not runs:
            continue
        n = fpath[3:fpath.index("_")]
        fig, ax = plt.subplots(figsize=(8, 5))
        path_plot(ax, runs, "Figure %s: %s" % (n, title))
        written.append(save(fig, out, fpath))
        fig = plt.figure(figsize=(8, 7))
        error_plot(fig, runs, "Figure %s: %s, tracking errors" % (ferr[3:ferr.index("_")], title))
        written.append(save(fig, out, ferr))
    return written


def run_figures(out, stems):
    written = []
    for s in stems:
        scenario, controller, mode = run_info(s)
        c, p = load(s)
        fig, ax = plt.subplots(figsize=(7, 5))
        path_plot(ax, [(controller, (c, p))], "%s, %s, %s mode" % (scenario, controller, mode))
        written.append(save(fig, out, os.path.basename(s) + "_path.png"))
        fig = plt.figure(figsize=(8, 7))
        error_plot(fig, [(controller, (c, p))], "%s, %s, %s mode: tracking errors" % (scenario, controller, mode))
        written.append(save(fig, out, os.path.basename(s) + "_errors.png"))
    return written


def firmware_paths_figure(out, stems):
    by_scenario = {}
    for s in stems:
        scenario, controller, mode = run_info(s)
        by_scenario.setdefault(scenario, []).append((controller, load(s)))
    names = sorted(by_scenario)
    cols = 3
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 4 * rows), squeeze=False)
    for i, name in enumerate(names):
        path_plot(axes[i // cols][i % cols], by_scenario[name], "%s (firmware mode)" % name)
    for j in range(len(names), rows * cols):
        axes[j // cols][j % cols].axis("off")
    return [save(fig, out, "firmware_paths.png")]


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--paper", action="store_true")
    g.add_argument("--runs", action="store_true")
    g.add_argument("--firmware-paths", action="store_true")
    ap.add_argument("stems", nargs="+")
    a = ap.parse_args()
    for s in a.stems:
        for ext in (".control.csv", ".plant.csv"):
            if not os.path.exists(s + ext):
                sys.exit("plot_runs.py: missing %s%s" % (s, ext))
    if a.paper:
        written = paper_figures(a.out, a.stems)
    elif a.firmware_paths:
        written = firmware_paths_figure(a.out, a.stems)
    else:
        written = run_figures(a.out, a.stems)
    for w in written:
        print("plot: %s" % w)


if __name__ == "__main__":
    main()
