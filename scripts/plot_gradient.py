#!/usr/bin/env python3
"""Figures of `fowt --json gradient`: the AEP along a line through the design in each tower
variable with the exact gradient's tangent at every point (--line-points), and the step sweep
of the central differences against the exact gradient (--fd-steps).

Usage: plot_gradient.py GRADIENT.json OUTDIR
Writes OUTDIR/aep_lines.png (when the JSON has lines) and OUTDIR/fd_sweep.png (when it has
fd_check rows). Exit 2 on a file that is not such a JSON.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"t_base": "t_base", "t_tip": "t_tip", "d_tip": "d_tip", "length": "length l"}


def fail(msg):
    print(f"plot_gradient.py: {msg}", file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
    for key in ("variables", "values", "gradient_gwh_per_m", "aep_gwh"):
        if key not in j:
            fail(f"{path}: no '{key}'; expected the output of fowt --json gradient")
    return j


def plot_lines(j, out):
    lines = j.get("lines") or []
    if not lines:
        return None
    fig, axes = plt.subplots(2, 2, figsize=(10, 7.5))
    for ax, line in zip(axes.flat, lines):
        name = line["variable"]
        i = j["variables"].index(name)
        pts = [p for p in line["points"] if "aep_gwh" in p and p.get("complete", False)]
        rel = [100 * p["rel"] for p in pts]
        aep = [p["aep_gwh"] for p in pts]
        ax.plot(rel, aep, "o", ms=3, color="C0", label="AEP (23 bins solved)")
        # Tangent at each point: dAEP/d(rel %) = gradient * value / 100, over +-40 % of the spacing.
        span = 0.4 * (rel[1] - rel[0]) if len(rel) > 1 else 0.5
        for k, p in enumerate(pts):
            slope = p["gradient_gwh_per_m"][i] * p["value"] / 100.0
            ax.plot([rel[k] - span, rel[k] + span], [aep[k] - slope * span, aep[k] + slope * span], "-",
                    color="C3", lw=1.2, label="exact gradient" if k == 0 else None)
        ax.set_xlabel(f"{LABELS.get(name, name)}: change from the design [%]")
        ax.set_ylabel("AEP [GWh]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"AEP along a line in each tower variable (design AEP {j['aep_gwh']:.4f} GWh)")
    fig.tight_layout()
    path = os.path.join(out, "aep_lines.png")
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def plot_sweep(j, out):
    rows = j.get("fd_check") or []
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    steps = [r["step_rel"] for r in rows]
    for name in j["variables"]:
        diff = [max(abs(r["relative_difference"][name]), 1e-12) for r in rows]
        ax.loglog(steps, diff, "o-", label=LABELS.get(name, name))
    ax.set_xlabel("relative step of the central difference")
    ax.set_ylabel("|FD - exact| / |exact|")
    ax.set_title("Central differences of the AEP against its exact gradient")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(out, "fd_sweep.png")
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def main():
    if len(sys.argv) != 3:
        fail("usage: plot_gradient.py GRADIENT.json OUTDIR")
    j = load(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    written = [p for p in (plot_lines(j, sys.argv[2]), plot_sweep(j, sys.argv[2])) if p]
    if not written:
        fail(f"{sys.argv[1]}: neither lines nor fd_check rows to plot")
    for p in written:
        print(p)


if __name__ == "__main__":
    main()
