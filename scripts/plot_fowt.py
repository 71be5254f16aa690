#!/usr/bin/env python3
"""Draws the paper's kinds of figures from the CSV files that `fowt` writes.

  scripts/plot_fowt.py --trajectory OUT/oloc_120.csv [MORE.csv ...] [--label NAME ...] [--aep OUT/aep.csv]
                       [--power-curve OUT/power_curve.csv] --out FIGDIR

Figures (PNG): controls (generator torque and blade pitch with their rates),
rotor speed, power (aerodynamic, generator), C_P and tip-speed ratio, platform
motions (surge, heave, pitch), tower stress, relative wind; the power curve; the
Weibull bins with each bin's P_out. Needs Debian's python3-matplotlib only.
Exits with status 1 and a message when an input is missing or malformed.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"plot_fowt: cannot read {path}: {e}")
    if not rows:
        sys.exit(f"plot_fowt: {path} has no data rows")
    cols = {}
    for name in rows[0]:
        try:
            cols[name] = [float(r[name]) if r[name] not in ("", None) else math.nan for r in rows]
        except ValueError:
            cols[name] = [r[name] for r in rows]
    return cols


def need(cols, names, path):
    missing = [n for n in names if n not in cols]
    if missing:
        sys.exit(f"plot_fowt: {path} lacks the columns {', '.join(missing)}")


def save(fig, out, name):
    path = os.path.join(out, name)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(path)


def trajectory_figures(paths, labels, out):
    """One set of figures; several CSVs (e.g. still water and waves) are drawn over each other."""
    runs = []
    for path in paths:
        c = read_csv(path)
        need(c, ["t", "generator_torque_nm", "blade_pitch_rad", "tau_g_rate_nm_s", "blade_pitch_rate_rad_s",
                 "rotor_speed_radps", "aero_power_w", "generator_power_w", "cp", "tip_speed_ratio", "surge_m",
                 "heave_m", "platform_pitch_rad", "max_stress_pa", "hub_wind_mps", "relative_wind_mps"], path)
        runs.append(c)
    deg = 180 / math.pi
    several = len(runs) > 1

    def draw(ax, key, scale=1.0, offset=0.0, label=""):
        for c, name in zip(runs, labels):
            ax.plot(c["t"], [v * scale + offset for v in c[key]],
                    label=(f"{label} {name}".strip() if several else (label or None)))

    def legend(ax):
        if several or ax.get_legend_handles_labels()[0]:
            ax.legend(fontsize=7)

    fig, ax = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    draw(ax[0, 0], "generator_torque_nm", 1e-6); ax[0, 0].set_ylabel("tau_g [MN m]")
    draw(ax[0, 1], "blade_pitch_rad", deg); ax[0, 1].set_ylabel("theta_b [deg]")
    draw(ax[1, 0], "tau_g_rate_nm_s", 1e-6); ax[1, 0].set_ylabel("d tau_g/dt [MN m/s]")
    draw(ax[1, 1], "blade_pitch_rate_rad_s", deg); ax[1, 1].set_ylabel("d theta_b/dt [deg/s]")
    for a in ax[1]:
        a.set_xlabel("t [s]")
    legend(ax[0, 0])
    save(fig, out, "controls.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    draw(ax, "rotor_speed_radps"); ax.axhline(1.51, ls="--", c="gray")
    ax.set_xlabel("t [s]"); ax.set_ylabel("Omega [rad/s]"); legend(ax)
    save(fig, out, "rotor_speed.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    draw(ax, "aero_power_w", 1e-6, label="P_a")
    draw(ax, "generator_power_w", 1e-6, label="P_u")
    ax.axhline(5, ls="--", c="gray"); legend(ax); ax.set_xlabel("t [s]"); ax.set_ylabel("power [MW]")
    save(fig, out, "power.png")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    draw(ax[0], "cp"); ax[0].set_ylabel("C_P"); ax[0].set_xlabel("t [s]")
    draw(ax[1], "tip_speed_ratio"); ax[1].set_ylabel("lambda"); ax[1].set_xlabel("t [s]"); legend(ax[0])
    save(fig, out, "cp.png")
    fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    draw(ax[0], "surge_m"); ax[0].set_ylabel("surge X [m]")
    draw(ax[1], "heave_m", offset=89.9155); ax[1].set_ylabel("heave [m]")
    draw(ax[2], "platform_pitch_rad", deg); ax[2].set_ylabel("pitch [deg]")
    ax[2].set_xlabel("t [s]"); legend(ax[0])
    save(fig, out, "platform.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    draw(ax, "max_stress_pa", 1e-6); ax.set_xlabel("t [s]"); ax.set_ylabel("max tower stress [MPa]"); legend(ax)
    save(fig, out, "stress.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    draw(ax, "hub_wind_mps", label="free stream at hub")
    draw(ax, "relative_wind_mps", label="relative")
    legend(ax); ax.set_xlabel("t [s]"); ax.set_ylabel("wind [m/s]")
    save(fig, out, "wind.png")


def aep_figure(path, out):
    c = read_csv(path)
    need(c, ["wind_mps", "weight", "p_out_w"], path)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.bar(c["wind_mps"], [w * 100 for w in c["weight"]], color="lightsteelblue")
    ax.set_xlabel("nominal wind [m/s]"); ax.set_ylabel("Weibull probability [%]")
    ax2 = ax.twinx()
    ax2.plot(c["wind_mps"], [p / 1e6 for p in c["p_out_w"]], "o-", c="darkred")
    ax2.set_ylabel("P_out [MW]")
    save(fig, out, "weibull_bins.png")


def power_curve_figure(path, out):
    c = read_csv(path)
    need(c, ["wind_mps", "p_out_w"], path)
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(c["wind_mps"], [p / 1e6 for p in c["p_out_w"]], "o-")
    ax.set_xlabel("hub wind [m/s]"); ax.set_ylabel("P_out [MW]")
    save(fig, out, "power_curve.png")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--trajectory", nargs="+", metavar="CSV",
                   help="one or more oloc CSVs (several are drawn over each other, e.g. still water and waves)")
    p.add_argument("--label", nargs="+", metavar="NAME", help="one name per --trajectory CSV (default: file names)")
    p.add_argument("--aep"); p.add_argument("--power-curve")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    if not (a.trajectory or a.aep or a.power_curve):
        sys.exit("plot_fowt: nothing to draw; give --trajectory, --aep or --power-curve")
    os.makedirs(a.out, exist_ok=True)
    if a.trajectory:
        labels = a.label or [os.path.basename(os.path.dirname(os.path.abspath(t))) or t for t in a.trajectory]
        if len(labels) != len(a.trajectory):
            sys.exit(f"plot_fowt: {len(labels)} --label names for {len(a.trajectory)} --trajectory files")
        trajectory_figures(a.trajectory, labels, a.out)
    if a.aep:
        aep_figure(a.aep, a.out)
    if a.power_curve:
        power_curve_figure(a.power_curve, a.out)


if __name__ == "__main__":
    main()
