#!/usr/bin/env python3
"""Checks the output folder of scripts/reproduce-paper.sh and prints its summary (Markdown).

  scripts/check_reproduction.py OUT [--quick]

Every table and figure file must exist, and each table must be consistent in itself and with
the others:
  - every co-design run finished (a termination reason), its design file exists, and its AEP
    equals the best evaluated design of its archive;
  - Table 4's reference row is the optimum's own AEP (`fowt --design OPT aep`, same settings:
    equal to 1e-9 relative), each row's dJ_rel is (AEP - reference) / reference;
  - the stress study solves each design under every limit, and a looser limit never lowers a
    design's AEP by more than the inner loop's noise (1e-4 relative);
  - the Pareto front is non-dominated, every point on it is a run that met its cap, and every
    run's tower mass is within its cap;
  - Table 5 and the fatigue runs converged in every bin, with a design strength for m = 3, 4, 5;
  - the OLOC in waves names its sea state, the still-water one has none.
With --quick (the reduced mode of reproduce-paper.sh) the same checks run; the comparison with
the paper is printed in both modes but decides nothing. Exit status 1 with the failed checks
listed when any check fails.
"""
import argparse
import json
import math
import os
import sqlite3
import sys

FIGURES = {
    "codesign/tower-45": ("convergence.png", "explored_tower_mass.png", "explored_platform_mass.png",
                          "tower_shapes.png", "aep_by_bin.png"),
    "codesign/tower-blade-45": ("convergence.png", "blade_twist_chord.png", "cp_ct_surfaces.png"),
    "codesign/tower-90": ("convergence.png", "tower_shapes.png"),
    "stress-study": ("stress_study_power_curves.png", "stress_study_aep.png"),
    "pareto": ("pareto_front.png",),
    "oloc-waves": ("controls.png", "platform.png", "stress.png", "power.png"),
    "gradient/baseline": ("fd_sweep.png",),
    "gradient/optimum-45": ("aep_lines.png", "fd_sweep.png"),
}
TOWER_VARIABLES = ("t_base", "t_tip", "d_tip", "length")
# The paper's values (Table 3, section 3.2, section 3.4) for the summary.
PAPER = {"baseline_aep": 26.24, "tower45_aep": 29.22, "tower45_mass_t": 344.4, "blade45_aep": 29.34,
         "blade45_mass_t": 342.0, "tower90_mass_t": 244.9, "fatigue_still_mpa": 45.08, "fatigue_waves_mpa": 61.78}


class Checks:
    def __init__(self):
        self.failed = []
        self.passed = 0

    def check(self, ok, what):
        if ok:
            self.passed += 1
        else:
            self.failed.append(what)
        return ok


def load(path, c):
    if not c.check(os.path.isfile(path), f"{path} exists"):
        return None
    try:
        with open(path) as f:
            return json.load(f)
    except ValueError as e:
        c.check(False, f"{path} is JSON ({e})")
        return None


def best_in_archive(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    row = db.execute("SELECT objective FROM design WHERE status = 'evaluated' ORDER BY objective DESC LIMIT 1").fetchone()
    return row[0] if row else None


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("--quick", action="store_true")
    a = p.parse_args()
    out = a.out
    tables, runs, figures = (os.path.join(out, d) for d in ("tables", "runs", "figures"))
    c = Checks()
    lines = ["# Reproduction of the paper's study" + (" (quick mode: not the study's numbers)" if a.quick else ""), ""]

    # Figures.
    for folder, names in FIGURES.items():
        d = os.path.join(figures, folder)
        c.check(os.path.isdir(d), f"figure folder {d}")
        for n in names:
            f = os.path.join(d, n)
            c.check(os.path.isfile(f) and os.path.getsize(f) > 0, f"figure {f}")

    # Table 3: the co-design runs.
    codesign = {}
    for f in sorted(os.listdir(tables)) if os.path.isdir(tables) else []:
        if f.startswith("codesign_") and f.endswith(".json"):
            codesign[f[len("codesign_"):-len(".json")]] = load(os.path.join(tables, f), c)
    for name in ("tower-45-seed1", "tower-blade-45", "tower-90"):
        c.check(name in codesign, f"co-design run {name}")
    lines += ["## Table 3: co-design", "", "| run | AEP [GWh] | tower [t] | evaluations | termination | wall, all starts [s] |",
              "|---|---|---|---|---|---|"]
    for name, j in codesign.items():
        if j is None:
            continue
        ok = c.check(all(k in j for k in ("aep_gwh", "tower_mass_kg", "termination", "evaluations")),
                     f"codesign {name}: result keys")
        if not ok:
            continue
        c.check(bool(j["termination"]), f"codesign {name}: a termination reason")
        archive = os.path.join(runs, name + ".sqlite")
        if c.check(os.path.isfile(archive), f"archive {archive}"):
            best = best_in_archive(archive)
            c.check(best is not None and abs(best - j["aep_gwh"]) <= 1e-12 * abs(best),
                    f"codesign {name}: AEP {j['aep_gwh']} is the archive's best evaluated design ({best})")
        c.check(os.path.isfile(archive + ".design.json"), f"design file of {name}")
        lines.append(f"| {name} | {j['aep_gwh']:.4f} | {j['tower_mass_kg'] / 1e3:.1f} | {j['evaluations']} | "
                     f"{j['termination']} | {j.get('elapsed_seconds', float('nan')):.0f} |")
    c.check(os.path.isfile(os.path.join(tables, "table3.md")), "table3.md")
    base = load(os.path.join(tables, "baseline_aep.json"), c)
    t45, t90, tb = (codesign.get(k) for k in ("tower-45-seed1", "tower-90", "tower-blade-45"))
    lines += ["", "| quantity | paper | ours |", "|---|---|---|"]
    if base:
        lines.append(f"| baseline AEP | {PAPER['baseline_aep']} GWh | {base['aep_gwh']:.3f} GWh |")
    if t45:
        lines.append(f"| tower-only AEP, 45 MPa | {PAPER['tower45_aep']} GWh | {t45['aep_gwh']:.3f} GWh |")
        lines.append(f"| tower-only tower mass | {PAPER['tower45_mass_t']} t | {t45['tower_mass_kg'] / 1e3:.1f} t |")
    if tb:
        lines.append(f"| tower-and-blade AEP | {PAPER['blade45_aep']} GWh | {tb['aep_gwh']:.3f} GWh |")
    if t90:
        lines.append(f"| tower-only tower mass, 90 MPa | {PAPER['tower90_mass_t']} t | {t90['tower_mass_kg'] / 1e3:.1f} t |")

    # Table 4.
    opt = load(os.path.join(tables, "optimum_45_aep.json"), c)
    t4 = load(os.path.join(tables, "table4_sensitivity.json"), c)
    lines += ["", "## Table 4: sensitivity", "", "| variable | delta_rel | dJ_rel [%] |", "|---|---|---|"]
    if opt and t4:
        ref = t4["reference"]["aep_gwh"]
        c.check(abs(ref - opt["aep_gwh"]) <= 1e-9 * abs(opt["aep_gwh"]),
                f"Table 4's reference row {ref} is the optimum's AEP {opt['aep_gwh']}")
        c.check(len(t4["rows"]) == 8, f"Table 4 has 8 rows ({len(t4['rows'])})")
        for r in t4["rows"]:
            if "aep_gwh" in r:
                c.check(abs(r["delta_j_rel"] - (r["aep_gwh"] - ref) / ref) <= 1e-12,
                        f"Table 4 {r['variable']} {r['delta_rel']}: dJ_rel is (AEP - reference) / reference")
                lines.append(f"| {r['variable']} | {r['delta_rel']:+.2f} | {100 * r['delta_j_rel']:+.3f} |")
            else:
                c.check(False, f"Table 4 {r['variable']} {r['delta_rel']}: solved ({r.get('error')})")

    # The AEP's exact gradient (docs/fowt/gradient.md).
    lines += ["", "## The AEP's exact gradient in the tower", "",
              "| design | variable | value | x dAEP/dx [GWh] | through x0 [GWh] | best central difference (step) |",
              "|---|---|---|---|---|---|"]
    grads = {}
    for label, f in (("baseline", "gradient_baseline.json"), ("optimum", "gradient_optimum_45.json")):
        g = load(os.path.join(tables, f), c)
        if not g:
            continue
        grads[label] = g
        c.check(g.get("complete") is True, f"gradient {label}: every bin converged and was differentiated")
        for i, v in enumerate(TOWER_VARIABLES):
            total, eq, x0 = (g[k][v] for k in ("gradient_gwh_per_m", "through_equations_gwh_per_m",
                                                "through_initial_state_gwh_per_m"))
            c.check(abs(total - eq - x0) <= 1e-9 * max(abs(total), abs(eq), abs(x0), 1e-300),
                    f"gradient {label} {v}: the parts through the equations and x0 add up")
            value = g["values"][i]
            # In GWh per unit relative change: 2 % of the slope, or 0.05 GWh (0.0005 GWh per 1 %)
            # where the slope is near zero (an interior optimum) and the differences are noise.
            diffs = [(abs(r["central_gwh_per_m"][v] - total) * value, r["step_rel"]) for r in g["fd_check"]]
            best = min(diffs) if diffs else (float("nan"), None)
            if diffs:
                c.check(best[0] <= 0.02 * abs(total * value) + 0.05,
                        f"gradient {label} {v}: a central difference of the AEP agrees with the exact gradient "
                        f"({best[0]:.3g} GWh per unit relative change at step {best[1]})")
            lines.append(f"| {label} | {v} | {value:.6g} | {total * value:+.4f} | {x0 * value:+.4f} | "
                         f"{best[0]:.2g} GWh ({best[1]}) |")
    gopt = grads.get("optimum")
    if gopt:
        for line in gopt.get("lines", []):
            pts = [p for p in line["points"] if "aep_gwh" in p]
            c.check(len(pts) == len(line["points"]) and len(pts) >= 2,
                    f"gradient optimum: every point of the {line['variable']} line solved")
    if gopt and t4 and opt:
        lines += ["", "Table 4 to first order (the exact gradient at the optimum) beside the re-solved rows" +
                  (" (quick mode: the gradient on a coarser mesh than Table 4's solves)" if a.quick else "") + ":", "",
                  "| variable | delta_rel | predicted dJ_rel [%] | re-solved dJ_rel [%] |", "|---|---|---|---|"]
        ref = t4["reference"]["aep_gwh"]
        for r in t4["rows"]:
            if "aep_gwh" not in r:
                continue
            i = TOWER_VARIABLES.index(r["variable"])
            pred = gopt["gradient_gwh_per_m"][r["variable"]] * r["delta_rel"] * gopt["values"][i] / ref
            lines.append(f"| {r['variable']} | {r['delta_rel']:+.2f} | {100 * pred:+.3f} | {100 * r['delta_j_rel']:+.3f} |")
    gc = load(os.path.join(tables, "gradient_codesign_tower-45.json"), c)
    if gc:
        ok = c.check(all(k in gc for k in ("aep_gwh", "initial_aep_gwh", "evaluations", "wall_seconds", "history")),
                     "gradient co-design: the result's keys")
        if ok:
            c.check(gc["aep_gwh"] >= gc["initial_aep_gwh"] * (1 - 1e-9),
                    "gradient co-design: the result is no worse than the initial design")
            c.check(any(e["complete"] and abs(e["aep_gwh"] - gc["aep_gwh"]) <= 1e-12 * gc["aep_gwh"]
                        for e in gc["history"]), "gradient co-design: the result is an evaluated design")
            cma = codesign.get("tower-45-seed1")
            lines += ["", f"Gradient-based outer loop (Ipopt, L-BFGS): AEP {gc['aep_gwh']:.4f} GWh after "
                          f"{gc['evaluations']} evaluations, {gc['wall_seconds']:.0f} s; {gc['termination']}" +
                      (f"; CMA-ES seed 1: {cma['aep_gwh']:.4f} GWh after {cma['evaluations']} evaluations" if cma else "")]
            if cma and not a.quick:
                c.check(abs(gc["aep_gwh"] - cma["aep_gwh"]) <= 5e-4 * cma["aep_gwh"],
                        f"gradient co-design: the AEP {gc['aep_gwh']:.4f} is within 0.05 % of CMA-ES's {cma['aep_gwh']:.4f}")

    # Stress study.
    ss = load(os.path.join(tables, "stress_study.json"), c)
    if ss:
        limits = ss["limits_pa"]
        c.check(len(ss["designs"]) == 2, "stress study: two designs (the 45 and the 90 MPa optima)")
        c.check(ss.get("complete") is True, "stress study: every solve converged")
        lines += ["", "## Stress study: AEP [GWh] by OLOC limit", "",
                  "| design | " + " | ".join(f"{l / 1e6:.0f} MPa" for l in limits) + " |",
                  "|---|" + "---|" * len(limits)]
        for d in ss["designs"]:
            aeps = [r["aep_gwh"] for r in d["runs"]]
            c.check(len(aeps) == len(limits), f"stress study {d['file']}: one run per limit")
            for lo, hi in zip(aeps, aeps[1:]):
                c.check(hi >= lo * (1 - 1e-4), f"stress study {d['file']}: a looser limit does not lower the AEP "
                                                f"({lo} -> {hi})")
            lines.append(f"| {os.path.basename(d['file'])} | " + " | ".join(f"{x:.3f}" for x in aeps) + " |")

    # Pareto front.
    pa = load(os.path.join(tables, "pareto.json"), c)
    if pa:
        pts, front = pa["points"], pa["front"]
        c.check(len(pts) >= 2 and len(front) >= 1, "Pareto: at least two runs and a front")
        for i in front:
            pi = pts[i]
            dominated = any(q["aep_gwh"] >= pi["aep_gwh"] and q["tower_mass_kg"] <= pi["tower_mass_kg"] and
                            (q["aep_gwh"] > pi["aep_gwh"] or q["tower_mass_kg"] < pi["tower_mass_kg"])
                            for q in pts)
            c.check(not dominated, f"Pareto: point {i} on the front is not dominated")
        for i, q in enumerate(pts):
            c.check(q["tower_mass_kg"] <= q["tower_mass_max_kg"] * (1 + 1e-12),
                    f"Pareto: run {i} meets its cap ({q['tower_mass_kg']} <= {q['tower_mass_max_kg']} kg)")
            on = i in front
            beaten = any(r["aep_gwh"] >= q["aep_gwh"] and r["tower_mass_kg"] <= q["tower_mass_kg"] and
                         (r["aep_gwh"] > q["aep_gwh"] or r["tower_mass_kg"] < q["tower_mass_kg"]) for r in pts)
            c.check(on != beaten, f"Pareto: run {i} is on the front exactly when no run dominates it")
        lines += ["", "## AEP against tower mass", "", "| cap [t] | tower [t] | AEP [GWh] | on the front |",
                  "|---|---|---|---|"]
        for i, q in enumerate(pts):
            lines.append(f"| {q['tower_mass_max_kg'] / 1e3:.0f} | {q['tower_mass_kg'] / 1e3:.1f} | {q['aep_gwh']:.4f} | "
                         f"{'yes' if i in front else 'no'} |")

    # Table 5.
    for name in ("table5_printed", "table5_optimum"):
        t5 = load(os.path.join(tables, name + ".json"), c)
        if t5:
            c.check(t5.get("complete") is True, f"{name}: every bin solved and simulated")
            c.check(t5["case2"]["tower_mass_kg"] > t5["case1"]["tower_mass_kg"], f"{name}: case 2 is the heavier tower")

    # Fatigue.
    lines += ["", "## Fatigue design strength [MPa]", "", "| sea | paper | m = 3 | m = 4 | m = 5 |", "|---|---|---|---|---|"]
    for name, paper in (("fatigue_still", PAPER["fatigue_still_mpa"]), ("fatigue_waves", PAPER["fatigue_waves_mpa"])):
        f = load(os.path.join(tables, name + ".json"), c)
        if f:
            c.check(f.get("complete") is True, f"{name}: every bin converged")
            slopes = {s["sn_slope"]: s["design_strength_pa"] for s in f["slopes"]}
            c.check(sorted(slopes) == [3.0, 4.0, 5.0], f"{name}: design strengths for m = 3, 4, 5")
            c.check(all(math.isfinite(v) and v > 0 for v in slopes.values()), f"{name}: positive design strengths")
            c.check((f["sea_state"] is not None) == (name == "fatigue_waves"), f"{name}: sea state as run")
            lines.append(f"| {name[len('fatigue_'):]} | {paper} | " +
                         " | ".join(f"{slopes.get(m, float('nan')) / 1e6:.1f}" for m in (3.0, 4.0, 5.0)) + " |")

    # One bin in still water and in waves.
    still = load(os.path.join(tables, "oloc_12_still.json"), c)
    waves = load(os.path.join(tables, "oloc_12_waves.json"), c)
    if still and waves:
        c.check(still.get("status") in ("success", "acceptable") and waves.get("status") in ("success", "acceptable"),
                f"the 12 m/s OLOCs converged ({still.get('status')}, {waves.get('status')})")
        c.check(still.get("sea_state") is None and isinstance(waves.get("sea_state"), dict),
                "the waves OLOC names its sea state; the still-water one has none")
        lines += ["", f"12 m/s bin: P_out {still['p_out_w'] / 1e6:.4f} MW in still water, "
                      f"{waves['p_out_w'] / 1e6:.4f} MW in waves; max tower stress {still['max_stress_pa'] / 1e6:.2f} / "
                      f"{waves['max_stress_pa'] / 1e6:.2f} MPa"]

    # The gap decomposition.
    gaps = [("the spec's model", "baseline_aep.json"), ("drag in dynamics only", "gap_1_drag_dynamics.json"),
            ("no tower drag", "gap_2_drag_none.json"), ("+ paper ballast", "gap_3_ballast.json"),
            ("+ free final rotor speed", "gap_4_free_final.json")]
    lines += ["", "## The baseline gap, one switch at a time", "", "| step | AEP [GWh] |", "|---|---|"]
    for label, f in gaps:
        j = load(os.path.join(tables, f), c)
        if j:
            lines.append(f"| {label} | {j['aep_gwh']:.3f} |")

    lines += ["", f"{c.passed} checks passed, {len(c.failed)} failed"]
    lines += [f"- FAILED: {f}" for f in c.failed]
    print("\n".join(lines))
    sys.exit(1 if c.failed else 0)


if __name__ == "__main__":
    main()
