#!/usr/bin/env python3
"""Draws the paper's kinds of figures from the CSV files that `fowt` writes.

  scripts/plot_fowt.py --trajectory OUT/oloc_120.csv [--aep OUT/aep.csv]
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


def trajectory_figures(path, out):
    c = read_csv(path)
    need(c, ["t", "generator_torque_nm", "blade_pitch_rad", "tau_g_rate_nm_s", "blade_pitch_rate_rad_s",
             "rotor_speed_radps", "aero_power_w", "generator_power_w", "cp", "tip_speed_ratio", "surge_m",
             "heave_m", "platform_pitch_rad", "max_stress_pa", "hub_wind_mps", "relative_wind_mps"], path)
    t = c["t"]
    deg = 180 / math.pi
    fig, ax = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    ax[0, 0].plot(t, [v / 1e6 for v in c["generator_torque_nm"]]); ax[0, 0].set_ylabel("tau_g [MN m]")
    ax[0, 1].plot(t, [v * deg for v in c["blade_pitch_rad"]]); ax[0, 1].set_ylabel("theta_b [deg]")
    ax[1, 0].plot(t, [v / 1e6 for v in c["tau_g_rate_nm_s"]]); ax[1, 0].set_ylabel("d tau_g/dt [MN m/s]")
    ax[1, 1].plot(t, [v * deg for v in c["blade_pitch_rate_rad_s"]]); ax[1, 1].set_ylabel("d theta_b/dt [deg/s]")
    for a in ax[1]:
        a.set_xlabel("t [s]")
    save(fig, out, "controls.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, c["rotor_speed_radps"]); ax.axhline(1.51, ls="--", c="gray")
    ax.set_xlabel("t [s]"); ax.set_ylabel("Omega [rad/s]")
    save(fig, out, "rotor_speed.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, [v / 1e6 for v in c["aero_power_w"]], label="P_a")
    ax.plot(t, [v / 1e6 for v in c["generator_power_w"]], label="P_u")
    ax.axhline(5, ls="--", c="gray"); ax.legend(); ax.set_xlabel("t [s]"); ax.set_ylabel("power [MW]")
    save(fig, out, "power.png")
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    ax[0].plot(t, c["cp"]); ax[0].set_ylabel("C_P"); ax[0].set_xlabel("t [s]")
    ax[1].plot(t, c["tip_speed_ratio"]); ax[1].set_ylabel("lambda"); ax[1].set_xlabel("t [s]")
    save(fig, out, "cp.png")
    fig, ax = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    ax[0].plot(t, c["surge_m"]); ax[0].set_ylabel("surge X [m]")
    ax[1].plot(t, [z + 89.9155 for z in c["heave_m"]]); ax[1].set_ylabel("heave [m]")
    ax[2].plot(t, [v * deg for v in c["platform_pitch_rad"]]); ax[2].set_ylabel("pitch [deg]")
    ax[2].set_xlabel("t [s]")
    save(fig, out, "platform.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, [v / 1e6 for v in c["max_stress_pa"]]); ax.set_xlabel("t [s]"); ax.set_ylabel("max tower stress [MPa]")
    save(fig, out, "stress.png")
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, c["hub_wind_mps"], label="free stream at hub")
    ax.plot(t, c["relative_wind_mps"], label="relative")
    ax.legend(); ax.set_xlabel("t [s]"); ax.set_ylabel("wind [m/s]")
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
    p.add_argument("--trajectory"); p.add_argument("--aep"); p.add_argument("--power-curve")
    p.add_argument("--out", required=True)
    a = p.parse_args()
    if not (a.trajectory or a.aep or a.power_curve):
        sys.exit("plot_fowt: nothing to draw; give --trajectory, --aep or --power-curve")
    os.makedirs(a.out, exist_ok=True)
    if a.trajectory:
        trajectory_figures(a.trajectory, a.out)
    if a.aep:
        aep_figure(a.aep, a.out)
    if a.power_curve:
        power_curve_figure(a.power_curve, a.out)


if __name__ == "__main__":
    main()
