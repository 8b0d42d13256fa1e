#!/usr/bin/env python3
"""Regenerates the tables and plots of docs/results.md from the JSON of scripts/reproduce-results.sh.

Usage: results-report.py RESULTS_DIR REPORT.md

Reads RESULTS_DIR/<scenario>.json (`acyclic bench -o`, with its per_run array),
RESULTS_DIR/calibration_hrp2_stairs.json (`acyclic calibrate --json`) and, when present,
RESULTS_DIR/story.json (the replanning story per seed, written by reproduce-results.sh) and
RESULTS_DIR/machine.json. Writes the PNG plots into RESULTS_DIR and replaces the text between
the markers <!-- BEGIN GENERATED --> and <!-- END GENERATED --> of REPORT.md (the rest of the
report, the analysis, is left as written). Needs python3-matplotlib (Debian) for the plots;
without it the tables are still written.
"""
import json
import os
import sys

# The paper's figures (Tonneau et al. 2018, Tables I-IV).
PAPER_SUCCESS = {"hrp2_stairs": 100, "hrp2_standing": 68, "hrp2_car_egress": 77, "hyq_rubble": 97, "hyq_race": 88}
PAPER_OUTCOMES = {  # success / kinematic / equilibrium (%)
    "hrp2_stairs": (99.5, 0.1, 0.4),
    "hrp2_standing": (87.8, 6.1, 6.1),
    "hrp2_car_egress": (66.2, 15.9, 17.9),
    "hyq_rubble": (97.54, 0.16, 2.3),
    "hyq_race": (92.4, 0.15, 7.45),
}
PAPER_TIMES = {  # (states, guide, equilibrium, collision, ik, total as (min, avg, max) ms, avg per step)
    "hrp2_stairs": (18, (5, 6, 18), (13, 32, 329), (1, 4, 38), (26, 127, 1345), (92, 261, 2174), 15),
    "hrp2_standing": (24, (65, 1086, 5227), (27, 144, 338), (2, 12, 37), (144, 1046, 2374), (371, 2257, 7671), 94),
    "hrp2_car_egress": (86, (320, 6971, 44002), (409, 1766, 14752), (297, 1187, 8483), (3154, 15323, 165541),
                        (5834, 31391, 281000), 365),
    "hyq_rubble": (82, (37, 573, 1685), (583, 2714, 9459), (491, 1971, 6273), (269, 706, 3118),
                   (1811, 7195, 23241), 86),
    "hyq_race": (134, (14, 51, 125), (455, 1359, 21045), (397, 923, 9924), (228, 471, 5415), (1436, 3343, 41446), 25),
}
PAPER_TABLE1 = {1: (76, 100), 1.1: (88, 96), 1.15: (93, 94), 1.2: (97, 92.5), 1.25: (98, 91.7), 1.5: (99, 90.5)}
SCENARIOS = ["hrp2_stairs", "hrp2_standing", "hrp2_car_egress", "hyq_rubble", "hyq_race", "hrp2_replanning"]
# Issue 17's terrains (benched with --verify) and their targets (% solved and verified).
TERRAINS = {"hyq_ramp_20": 95, "hyq_ramp_25": 95, "hyq_ramp_20_down": 95, "hrp2_gap_30": 95, "hrp2_gap_40": 95,
            "hrp2_steps_20": 95, "hyq_stepping_stones": 95, "hrp2_paper_polaris": 90,
            "hrp2_paper_stair_bauzil": 95, "hyq_paper_darpa": 95, "solo12_darpareduced": 95}
STAGES = [("guide", "guide"), ("equilibrium", "equilibrium"), ("collision", "collision"), ("ik", "IK"),
          ("total", "total")]


def load(path):
    with open(path) as f:
        return json.load(f)


def run_ms(run):
    """Per-run Table IV columns (ms) from a per_run record, as acyclic bench computes them."""
    ms = run.get("ms", {})
    total = ms.get("guide", 0.0) + ms.get("contacts", 0.0)
    return {
        "guide": ms.get("guide", 0.0),
        "equilibrium": ms.get("equilibrium", 0.0),
        "collision": ms.get("collision", 0.0),
        "ik": ms.get("generate", 0.0) + ms.get("maintain", 0.0),
        "total": total,
        "per_step": total / max(1, run.get("states", 0)),
    }


def solved_runs(bench):
    return [r for r in bench.get("per_run", []) if r["status"] == "solved"]


def fmt(v, digits=1):
    return "-" if v is None else f"{v:.{digits}f}"


def table_ii(benches):
    out = ["| scenario | runs (seeds) | solved | success | paper | target (≥ paper; ≥ 95 % standing, car) | failures by status |",
           "|---|---|---|---|---|---|---|"]
    for name in SCENARIOS:
        b = benches.get(name)
        if not b:
            continue
        rate = 100.0 * b["success_rate"]
        paper = PAPER_SUCCESS.get(name)
        if paper is None:
            target, verdict = None, "– (first plan only)"
        else:
            target = max(paper, 95) if name in ("hrp2_standing", "hrp2_car_egress") else paper
            verdict = ("met" if rate >= target else "**missed**") + f" ({rate - target:+.1f} points vs {target} %)"
        fails = ", ".join(f"{k} {v}" for k, v in sorted(b["statuses"].items()) if k != "solved") or "–"
        label = name + (" (first plan)" if name == "hrp2_replanning" else "")
        out.append(f"| {label} | {b['runs']} ({b['seed']}–{b['seed'] + b['runs'] - 1}) | {b['solved']} | "
                   f"**{rate:.1f} %** | {str(paper) + ' %' if paper is not None else '–'} | {verdict} | {fails} |")
    return out


def table_terrains(benches):
    out = ["| problem | runs (seeds) | solved | verified valid | success | target | failures by status |",
           "|---|---|---|---|---|---|---|"]
    for name, target in TERRAINS.items():
        b = benches.get(name)
        if not b:
            continue
        valid = b["solved"] - b.get("invalid", 0) if "verified" in b else None
        rate = 100.0 * (valid if valid is not None else b["solved"]) / b["runs"]
        verdict = ("met" if rate >= target else "**missed**") + f" (target {target} %)"
        fails = ", ".join(f"{k} {v}" for k, v in sorted(b["statuses"].items()) if k != "solved") or "–"
        out.append(f"| {name} | {b['runs']} ({b['seed']}–{b['seed'] + b['runs'] - 1}) | {b['solved']} | "
                   f"{'–' if valid is None else valid} | **{rate:.1f} %** | {verdict} | {fails} |")
    return out


def table_iii(benches):
    out = ["| scenario | success | kinematic | collision | equilibrium | unsupported | no candidates | paper (success / kinematic / equilibrium) |",
           "|---|---|---|---|---|---|---|---|"]
    for name in SCENARIOS:
        b = benches.get(name)
        if not b:
            continue
        s = b["outcome_shares"]
        p = PAPER_OUTCOMES.get(name)
        cells = " | ".join(f"{100 * s[k]:.1f}" for k in
                           ("success", "kinematic", "collision", "equilibrium", "unsupported", "no_candidates"))
        out.append(f"| {name} | {cells} | {' / '.join(str(x) for x in p) if p else '–'} |")
    return out


def table_iv(benches):
    out = ["| scenario (avg states; paper) | guide (P1) | equilibrium | collision | IK | total | avg per step | paper per step | target (≤ paper / 10) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name in SCENARIOS:
        b = benches.get(name)
        if not b:
            continue
        runs = solved_runs(b)
        states = sum(r["states"] for r in runs) / len(runs) if runs else 0
        p = PAPER_TIMES.get(name)
        cells = []
        for key, _ in STAGES:
            c = b["ms"].get(key)
            ours = "-" if c is None else f"{c['min']:.1f} / {c['avg']:.1f} / {c['max']:.1f}"
            if p:
                pp = p[1 + [k for k, _ in STAGES].index(key)]
                ours += f" ({pp[0]} / {pp[1]} / {pp[2]})"
            cells.append(ours)
        per = b["ms"].get("per_step")
        per_avg = per["avg"] if per else None
        if p:
            target = p[6] / 10.0
            verdict = ("met" if per_avg is not None and per_avg <= target else "**missed**") + \
                f" ({per_avg:.2f} vs {target:.2f} ms: {per_avg / target:.2f}×)"
            paper_step, paper_states = f"{p[6]}", f"; {p[0]}"
        else:
            verdict, paper_step, paper_states = "–", "–", ""
        out.append(f"| {name} ({states:.0f}{paper_states}) | " + " | ".join(cells) +
                   f" | **{fmt(per_avg, 2)}** | {paper_step} | {verdict} |")
    return out


def table_i(cal):
    rows = cal["rows"]
    head = "| s | " + " | ".join(f"{r['scale']:g}" for r in rows) + " |"
    sep = "|---|" + "---|" * len(rows)
    sens = "| sensitivity (ours) | " + " | ".join(f"{100 * r['sensitivity']:.1f} %" for r in rows) + " |"
    spec = "| specificity (ours) | " + " | ".join(f"{100 * r['specificity']:.1f} %" for r in rows) + " |"

    def paper(i):
        return " | ".join(f"{PAPER_TABLE1[r['scale']][i]} %" if r["scale"] in PAPER_TABLE1 else "–" for r in rows)

    inr = "| in C_reach (generated) | " + " | ".join(f"{r['in_reach']} ({r['generated_in_reach']})" for r in rows) + " |"
    outr = "| outside (none generated) | " + " | ".join(
        f"{r['out_of_reach']} ({r['none_out_of_reach']})" for r in rows) + " |"
    why = "| outside but generated: W0 hits / limbs miss | " + " | ".join(
        f"{r['generated_out_trunk_collision']} / {r['generated_out_no_limb_touch']}" for r in rows) + " |"
    miss = []
    if all("missed_in_reach" in r for r in rows):
        keys = ["trunk_collision", "no_candidates", "kinematic", "unsupported", "collision"]
        miss = ["| in C_reach but none generated: trunk hits / no candidates / kinematic / unsupported / collision | "
                + " | ".join(" / ".join(str(r["missed_in_reach"][k]) for k in keys) for r in rows) + " |"]
    return [f"{cal['problem']}, {cal['samples']} root configurations (seed {cal['seed']}); a contact configuration "
            f"generated for {cal['generated']} ({cal['in_equilibrium']} of them also in robust static equilibrium; "
            f"{cal['trunk_collisions']} trunk collisions); {cal['seconds']:.1f} s.", "",
            head, sep, sens, "| sensitivity (paper) | " + paper(0) + " |", spec,
            "| specificity (paper) | " + paper(1) + " |", inr, outr, why] + miss


def story_stage(s):
    """Where an incomplete story stopped."""
    if not s["first_solved"]:
        return "first plan failed" + (" (every replan solved)" if s["replans_solved"] == s["edits"] else "")
    return f"replan after edit {s['replans_solved'] + 1} failed"


def story_table(story):
    import re
    from collections import Counter, defaultdict
    seeds = story["seeds"]
    whole = [s for s in seeds if s["complete"]]
    out = [f"Whole story (first plan + {story['edits']} replans) solved for **{len(whole)} of {len(seeds)} seeds** "
           f"({seeds[0]['seed']}–{seeds[-1]['seed']}); plans written and checked by `acyclic verify`: "
           f"{sum(s['verified'] for s in seeds)} valid of {sum(s['plans'] for s in seeds)}.", ""]
    ms = [s["ms"] for s in whole]
    if ms:
        out += [f"Solved stories, time over all four plans (guide + P2, set-up excluded): min {min(ms):.0f} / avg "
                f"{sum(ms) / len(ms):.0f} / max {max(ms):.0f} ms.", ""]
    stages = defaultdict(list)
    reasons = defaultdict(Counter)
    for s in seeds:
        if s["complete"]:
            continue
        st = story_stage(s)
        stages[st].append(s["seed"])
        for f in s["failures"][:1]:
            # The reason without the key configuration / guide / state numbers.
            r = re.sub(r"^contact planning failed at key configuration \d+ of guide \d+( of the replan from state \d+)? ",
                       "", f)
            r = re.sub(r" \(last contact attempt.*\)$", "", r)
            r = re.sub(r"^\(limb (\w+)\): ", r"\1: ", r)
            reasons[st][r] += 1
    if stages:
        out += ["| where the story stopped | seeds | count | most frequent reasons (limb: reason, count) |",
                "|---|---|---|---|"]
        for st, ss in sorted(stages.items(), key=lambda kv: -len(kv[1])):
            shown = ", ".join(str(x) for x in ss[:15]) + (", ..." if len(ss) > 15 else "")
            top = "; ".join(f"{r} ({n})" for r, n in reasons[st].most_common(3))
            out.append(f"| {st} | {shown} | {len(ss)} | {top} |")
    return out


def plots(benches, cal, outdir):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("results-report: python3-matplotlib missing, no plots", file=sys.stderr)
        return []
    made = []
    names = [n for n in SCENARIOS if n in benches and solved_runs(benches[n])]
    # Time per stage, box plots per scenario (solved runs).
    cols = min(3, len(names))
    rows = (len(names) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3.6 * rows), squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, names):
        runs = [run_ms(r) for r in solved_runs(benches[name])]
        data = [[r[k] for r in runs] for k, _ in STAGES]
        ax.boxplot(data, labels=[lab for _, lab in STAGES], showfliers=True, flierprops={"markersize": 2})
        ax.set_yscale("log")
        ax.set_title(f"{name}\n({len(runs)} solved)", fontsize=9)
        ax.tick_params(axis="x", labelsize=7, rotation=45)
    for r in range(rows):
        axes[r][0].set_ylabel("ms per run (log)")
    fig.tight_layout()
    path = os.path.join(outdir, "stage_times.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    made.append(path)
    # Time per step, histograms, with the target (paper / 10).
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), squeeze=False)
    for ax in axes.flat[len(names):]:
        ax.set_visible(False)
    for ax, name in zip(axes.flat, names):
        per = [run_ms(r)["per_step"] for r in solved_runs(benches[name])]
        ax.hist(per, bins=40, color="tab:blue")
        if name in PAPER_TIMES:
            ax.axvline(PAPER_TIMES[name][6] / 10.0, color="tab:red", linestyle="--", label="paper / 10")
            ax.legend(fontsize=7)
        ax.set_title(name, fontsize=9)
        ax.set_xlabel("ms per step", fontsize=8)
    fig.tight_layout()
    path = os.path.join(outdir, "per_step.png")
    fig.savefig(path, dpi=90)
    plt.close(fig)
    made.append(path)
    if cal:
        rows = cal["rows"]
        s = [r["scale"] for r in rows]
        fig, ax = plt.subplots(figsize=(5, 3.5))
        ax.plot(s, [100 * r["sensitivity"] for r in rows], "o-", color="tab:blue", label="sensitivity (ours)")
        ax.plot(s, [100 * r["specificity"] for r in rows], "o-", color="tab:orange", label="specificity (ours)")
        ps = [x for x in s if x in PAPER_TABLE1]
        ax.plot(ps, [PAPER_TABLE1[x][0] for x in ps], "o--", color="tab:blue", alpha=0.5, label="sensitivity (paper)")
        ax.plot(ps, [PAPER_TABLE1[x][1] for x in ps], "o--", color="tab:orange", alpha=0.5,
                label="specificity (paper)")
        ax.set_xlabel("s")
        ax.set_ylabel("%")
        ax.legend(fontsize=7)
        ax.set_title("Table I, " + cal["problem"], fontsize=9)
        fig.tight_layout()
        path = os.path.join(outdir, "calibration.png")
        fig.savefig(path, dpi=90)
        plt.close(fig)
        made.append(path)
    return made


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    outdir, report = sys.argv[1], sys.argv[2]
    benches = {}
    for name in SCENARIOS + list(TERRAINS):
        p = os.path.join(outdir, name + ".json")
        if os.path.exists(p):
            benches[name] = load(p)
    calp = os.path.join(outdir, "calibration_hrp2_stairs.json")
    cal = load(calp) if os.path.exists(calp) else None
    storyp = os.path.join(outdir, "story.json")
    story = load(storyp) if os.path.exists(storyp) else None
    machp = os.path.join(outdir, "machine.json")
    mach = load(machp) if os.path.exists(machp) else None
    made = plots(benches, cal, outdir)
    rel = os.path.relpath(outdir, os.path.dirname(os.path.abspath(report)))
    g = []
    if mach:
        g += [f"Measured at commit `{mach['commit']}` on {mach['date']}: {mach['nproc']} cores, {mach['cpu']}; "
              f"load average before the runs {mach['load_before']}, after {mach['load_after']} (the machine is shared "
              f"with other builds, times are wall-clock of a single thread). Command: `{mach['command']}`.", ""]
    if cal:
        g += ["### Table I — calibration of s (HRP-2)", ""] + table_i(cal) + [""]
    g += ["### Table II — complete contact planning success rate", ""] + table_ii(benches) + [""]
    g += ["### Table III — contact generation outcomes (% of GenerateContact / MaintainContact calls)", ""]
    g += table_iii(benches) + [""]
    g += ["### Table IV — time in ms, min / avg / max over the solved runs (paper's in brackets)", ""]
    g += table_iv(benches) + [""]
    g += ["guide = P1 (all guides tried), IK = GenerateContact + MaintainContact (retrieval, IK and the generator's "
          "tests, which include its own equilibrium and collision calls), total = guide + P2, set-up (limb volumes, "
          "sample databases: once per process) excluded; per step = total / states.", ""]
    if any(name in benches for name in TERRAINS):
        g += ["### Issue 17 terrains (`bench --verify`; success = solved and verified)", ""]
        g += table_terrains(benches) + [""]
    if story:
        g += ["### Replanning story (hrp2_replanning, all three edits)", ""] + story_table(story) + [""]
    for p in made:
        g += [f"![{os.path.basename(p)}]({os.path.join(rel, os.path.basename(p))})", ""]
    begin, end = "<!-- BEGIN GENERATED -->", "<!-- END GENERATED -->"
    text = open(report).read() if os.path.exists(report) else f"# Results\n\n{begin}\n{end}\n"
    if begin not in text or end not in text:
        text += f"\n{begin}\n{end}\n"
    head, rest = text.split(begin, 1)
    _, tail = rest.split(end, 1)
    with open(report, "w") as f:
        f.write(head + begin + "\n" + "\n".join(g) + end + tail)
    print(f"results-report: {report} tables and {len(made)} plots regenerated from {outdir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
