#!/usr/bin/env python3
"""Draws the figures of the FOWT studies that are not co-design archives, from their JSON.

  scripts/plot_studies.py pareto PARETO.json --out FIGDIR [--optima OPT.json ...] [--baseline TOWER.json]
  scripts/plot_studies.py stress-study STRESS.json --out FIGDIR

pareto         pareto_front.png: the AEP against the tower mass of every epsilon-constraint run
               of `fowt pareto --json` (cap, reached mass, AEP; the non-dominated points joined),
               our unconstrained optima (--optima: `fowt codesign --json` outputs), our baseline
               (--baseline: `fowt tower --json` of the OC3 tower, at the runs' initial AEP) and the
               paper's three designs of Table 3 as it prints them (its model, not ours).
stress-study   stress_study_power_curves.png: each design's steady-wind P_out under each OLOC
               stress limit (the paper's Figs. 11a-e); stress_study_aep.png: the AEP of each
               design against the OLOC limit (Fig. 11f). From `fowt stress-study --json`.

Needs Debian's python3-matplotlib only. Exits with status 1 and a message naming the file when
an input is missing or is not the JSON of the command named, or FIGDIR cannot be written.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# The paper's Table 3 (AEP [GWh], tower mass [t]) in its own model.
PAPER_DESIGNS = (("paper baseline (OC3)", 26.24, 249.6, "s"),
                 ("paper tower-only optimum", 29.22, 344.4, "^"),
                 ("paper tower-and-blade optimum", 29.34, 342.0, "v"))


def fail(message):
    print(f"plot_studies: {message}", file=sys.stderr)
    sys.exit(1)


def load(path, keys, command):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: not readable JSON ({e})")
    if not isinstance(j, dict) or any(k not in j for k in keys):
        fail(f"{path}: not the --json output of `fowt {command}` (expected keys {', '.join(keys)})")
    return j


def save(fig, out, name, written):
    path = os.path.join(out, name)
    try:
        fig.savefig(path, dpi=120, bbox_inches="tight")
    except OSError as e:
        fail(f"{path}: cannot be written ({e})")
    plt.close(fig)
    written.append(path)


def pareto_figure(args, written):
    j = load(args.json, ("points", "front"), "pareto")
    pts = j["points"]
    if not pts:
        fail(f"{args.json}: no points")
    front = sorted((pts[i] for i in j["front"]), key=lambda p: p["tower_mass_kg"])
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot([p["tower_mass_kg"] / 1e3 for p in pts], [p["aep_gwh"] for p in pts], "o", color="tab:blue",
            mfc="none", label="epsilon-constraint runs (tide)")
    ax.plot([p["tower_mass_kg"] / 1e3 for p in front], [p["aep_gwh"] for p in front], "-o", color="tab:blue",
            label="non-dominated (tide)")
    for p in pts:
        ax.annotate(f"cap {p['tower_mass_max_kg'] / 1e3:.0f} t" + ("" if p.get("termination") != "maxfevals"
                                                                  else " (budget)"),
                    (p["tower_mass_kg"] / 1e3, p["aep_gwh"]), textcoords="offset points", xytext=(4, -10),
                    fontsize=7)
    for path in args.optima or []:
        o = load(path, ("aep_gwh", "tower_mass_kg"), "codesign")
        ax.plot(o["tower_mass_kg"] / 1e3, o["aep_gwh"], "*", ms=12, color="tab:red",
                label=f"tide optimum, no cap ({os.path.basename(path)})")
    if args.baseline:
        t = load(args.baseline, ("mass_kg",), "tower")
        ax.plot(t["mass_kg"] / 1e3, pts[0]["initial_aep_gwh"], "s", ms=8, color="tab:red", mfc="none",
                label="tide baseline (OC3)")
    for name, aep, mass, marker in PAPER_DESIGNS:
        ax.plot(mass, aep, marker, color="gray", ms=8, label=name)
    ax.set_xlabel("tower mass [t]")
    ax.set_ylabel("AEP [GWh]")
    ax.set_title("AEP against tower mass (45 MPa); the paper's points are in its own model")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    save(fig, args.out, "pareto_front.png", written)


def stress_figures(args, written):
    j = load(args.json, ("designs", "limits_pa"), "stress-study")
    designs = j["designs"]
    if not designs:
        fail(f"{args.json}: no designs")
    fig, axes = plt.subplots(1, len(designs), figsize=(6 * len(designs), 4.2), squeeze=False)
    cmap = plt.get_cmap("viridis")
    for ax, d in zip(axes[0], designs):
        runs = d["runs"]
        for k, r in enumerate(runs):
            curve = r["power_curve"]
            ax.plot([p["hub_wind_mps"] for p in curve], [p["p_out_w"] / 1e6 for p in curve], "-",
                    color=cmap(k / max(1, len(runs) - 1)), label=f"OLOC limit {r['stress_limit_pa'] / 1e6:.0f} MPa")
        ax.set_title(f"{os.path.basename(d['file'])} ({d['tower_mass_kg'] / 1e3:.1f} t)", fontsize=9)
        ax.set_xlabel("hub wind [m/s]")
        ax.set_ylabel("P_out [MW]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    save(fig, args.out, "stress_study_power_curves.png", written)
    fig, ax = plt.subplots(figsize=(6, 4))
    for d in designs:
        ax.plot([r["stress_limit_pa"] / 1e6 for r in d["runs"]], [r["aep_gwh"] for r in d["runs"]], "-o",
                label=f"{os.path.basename(d['file'])} ({d['tower_mass_kg'] / 1e3:.1f} t)")
    ax.set_xlabel("OLOC stress limit [MPa]")
    ax.set_ylabel("AEP [GWh]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, args.out, "stress_study_aep.png", written)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="figure", required=True)
    a = sub.add_parser("pareto")
    a.add_argument("json", metavar="PARETO.json")
    a.add_argument("--out", required=True, metavar="FIGDIR")
    a.add_argument("--optima", nargs="+", metavar="OPT.json")
    a.add_argument("--baseline", metavar="TOWER.json")
    b = sub.add_parser("stress-study")
    b.add_argument("json", metavar="STRESS.json")
    b.add_argument("--out", required=True, metavar="FIGDIR")
    args = p.parse_args()
    try:
        os.makedirs(args.out, exist_ok=True)
    except OSError as e:
        fail(f"{args.out}: cannot be created ({e})")
    written = []
    (pareto_figure if args.figure == "pareto" else stress_figures)(args, written)
    for w in written:
        print(w)


if __name__ == "__main__":
    main()
