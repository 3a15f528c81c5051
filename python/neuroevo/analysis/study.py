"""The analysis step of `neuroevo study`: statistics, report and figures of a study folder.

Usage: python3 -m neuroevo.analysis.study STUDY_DIR   (scripts/study_analyze.py STUDY_DIR; what `neuroevo study
--analyze STUDY_DIR` runs)

Reads STUDY_DIR/study.json (the resolved study), STUDY_DIR/runs.csv (one row per finished run) and, for the figures,
each run folder's generations.csv, training_points.csv, champion_test.csv, population_test.csv and champion.dot.
Writes report.md, statistics.json and figures/*.png + *.svg. Exit code 2 (with a message) for a folder that is not a
study. `compute` does the statistics (scipy.stats, no drawing); neuroevo.analysis.figures draws; `write_report`
writes the report.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

from . import stats as st
from .tables import (DEFAULT_MEASURES, GENERALIZATION, SPREAD, BadInput, arm_tables, as_percent, by_seed, fmt,
                     load, per_start_tables, per_start_values, values)


def training_curves(study_dir: Path, rows: list, labels: dict) -> dict:
    """Each arm's runs' generations.csv rows, for the runs that log the training points' spread."""
    return arm_tables(study_dir, rows, labels, "generations.csv", "points_distinct")


def training_spread(curves: dict) -> dict:
    """The spread columns at each run's last generation, described per arm."""
    return {arm: {col: st.describe([run[-1][col] for run in runs if isinstance(run[-1].get(col), float)])
                  for col, _ in SPREAD if col in runs[0][0]} for arm, runs in curves.items()}


def per_start_statistics(tables: dict, labels: dict) -> dict:
    """The paper's Fig. 6 statistic: the sample is the counted test starts, the value of each the percentage of
    individuals (final hosts / genomes over every run of the arm) solving it; the same tests as per run. Only
    where every arm has the same test starts."""
    out = {}
    xs = list(tables["xs"].values())
    if not xs or any(x != xs[0] for x in xs):
        return out
    for reading, per_arm in (("population", tables["population"]), ("champion", tables["champion"])):
        if len(per_arm) < 2:
            continue
        groups = {arm: per_start_values(tables, arm, rate) for arm, rate in per_arm.items()}
        entry = {"starts": len(next(iter(groups.values()))),
                 "per_arm": {arm: st.describe(v) | {"mean_ci95": st.mean_ci(v)} for arm, v in groups.items()},
                 "omnibus": st.omnibus(groups), "pairwise": st.pairwise(groups)}
        entry["sentences"] = [st.sentence(f"{reading} share per test start", c, labels, False)
                              for c in entry["pairwise"]]
        out[reading] = entry
    return out

def paper_comparisons(paper, result):
    """The paper's figures against ours: is each inside our 95 % interval of the mean? A key names a measure of the
    study (or success); `generalization`, when the study has no measure of that name, stands for the three test-set
    readings (the Acrobot paper's percentages). A figure with nothing to compare is a BadInput."""
    comparisons = []
    for arm, figs in paper.items():
        for key, value in figs.items():
            if key == "success":
                s = result["arms"].get(arm, {}).get("success")
                if s:
                    comparisons.append({"arm": arm, "measure": "success", "paper": value, "ours": s["rate"],
                                        "low": s["low"], "high": s["high"],
                                        "inside": s["low"] <= value <= s["high"]})
                continue
            if key in result["measures"]:
                targets = [key]
            elif key == "generalization":
                targets = [g for g, _ in GENERALIZATION if g in result["measures"]]
            else:
                targets = []
            if not targets:
                raise BadInput(f"analysis.paper.{arm}.{key}: the study has no measure {key!r} to compare")
            for t in targets:
                d = result["measures"][t]["per_arm"].get(arm)
                low, high = d["mean_ci95"]
                comparisons.append({"arm": arm, "measure": t, "paper": value, "ours": d["mean"], "low": low,
                                    "high": high, "inside": low is not None and low <= value <= high})
    return comparisons

def setting_comparisons(analysis: dict, result: dict) -> dict:
    """analysis.settings: each a reading of the paper as a set of arms. Per setting, each arm's settings_measure
    against the paper's figure for it (its own key, or `generalization` for a test-set reading), whether the figure
    is inside our 95 % interval and how far off it is (|ours / paper − 1|); each analysis.paired pair inside the
    setting as the ratio of its means against the paper's ratio. The settings are ranked: most figures inside first,
    then the smaller mean relative error of the arms."""
    measure = analysis.get("settings_measure")
    if not analysis.get("settings") or not measure:
        return {}
    if measure not in result["measures"]:
        raise BadInput(f"analysis.settings_measure: '{measure}' is not a measure of this study")
    paper = analysis.get("paper", {})

    def figure(arm):
        figs = paper.get(arm, {})
        if measure in figs:
            return figs[measure]
        return figs.get("generalization") if measure in dict(GENERALIZATION) else None

    out = {"measure": measure, "settings": {}}
    for name, arms in analysis["settings"].items():
        rows = []
        for arm in arms:
            d = result["measures"][measure]["per_arm"].get(arm)
            value = figure(arm)
            if d is None or value is None or d["mean"] is None:
                rows.append({"arm": arm, "paper": value, "ours": d["mean"] if d else None, "low": None,
                             "high": None, "inside": None, "relative_error": None})
                continue
            low, high = d["mean_ci95"]
            rows.append({"arm": arm, "paper": value, "ours": d["mean"], "low": low, "high": high,
                         "inside": low is not None and low <= value <= high,
                         "relative_error": abs(d["mean"] / value - 1) if value else None})
        ratios = []
        for p in result.get("paired", []):
            if p["measure"] != measure or p["a"] not in arms or p["b"] not in arms:
                continue
            fa, fb = figure(p["a"]), figure(p["b"])
            if not fa or fb is None or p.get("ratio") is None:
                continue
            want = fb / fa
            ratios.append({"a": p["a"], "b": p["b"], "paper": want, "ours": p["ratio"], "low": p.get("ratio_low"),
                           "high": p.get("ratio_high"),
                           "inside": p.get("ratio_low") is not None and p["ratio_low"] <= want <= p["ratio_high"]})
        judged = [r for r in rows if r["inside"] is not None] + ratios
        errors = [r["relative_error"] for r in rows if r["relative_error"] is not None]
        out["settings"][name] = {"arms": rows, "ratios": ratios, "inside": sum(1 for r in judged if r["inside"]),
                                 "figures": len(judged),
                                 "mean_relative_error": sum(errors) / len(errors) if errors else None}
    def rank(name):
        e = out["settings"][name]
        err = e["mean_relative_error"]
        return -e["inside"], err if err is not None else float("inf")

    out["ranked"] = sorted(out["settings"], key=rank)
    return out


def compute(study_dir: Path) -> tuple[dict, list, dict, dict, dict, list]:
    """The statistics of a study: (spec, rows, labels, result, per-start tables, measures). No figure is drawn."""
    spec, rows = load(study_dir)
    analysis = spec.get("analysis", {})
    labels = {a["name"]: a["label"] for a in spec["arms"]}
    arms = list(labels)
    measures = analysis.get("measures") or [m for m in DEFAULT_MEASURES if any(m in r for r in rows)] or [
        "champion_fitness"]
    lower = set(analysis.get("lower_is_better", []))
    success_key = analysis.get("success", "solved")
    paper = analysis.get("paper", {})

    result = {"study": spec["name"], "runs_per_arm": spec["runs"], "arms": {}, "measures": {}}
    for arm in arms:
        mine = [r for r in rows if r["arm"] == arm]
        successes = sum(1 for r in mine if r.get(success_key) == 1.0)
        result["arms"][arm] = {"label": labels[arm], "runs": len(mine),
                               "success": st.success_rate(successes, len(mine)) if any(
                                   success_key in r for r in mine) else None}
    for m in measures:
        if not any(m in r for r in rows):
            raise BadInput(f"analysis.measures: '{m}' is not a field of runs.csv")
        pct = as_percent(rows, m)
        groups = {arm: values(rows, arm, m, pct) for arm in arms}
        entry = {"percent_of_counted_test_starts": pct, "lower_is_better": m in lower,
                 "per_arm": {arm: st.describe(v) | {"mean_ci95": st.mean_ci(v)} for arm, v in groups.items()},
                 "omnibus": st.omnibus(groups), "pairwise": st.pairwise(groups)}
        entry["sentences"] = [st.sentence(m, c, labels, m in lower) for c in entry["pairwise"]]
        result["measures"][m] = entry

    # Arms run on the same seeds where one builds on the other (SBB 1 on SBB 0): seed by seed, B - A.
    result["paired"] = []
    for a, b in analysis.get("paired", []):
        for m in measures:
            result["paired"].append({"a": a, "b": b, "measure": m} | st.paired(by_seed(rows, a, m),
                                                                              by_seed(rows, b, m)))
    # Does one arm's gain over its base differ from another's (the second level's gain under two settings)?
    result["gains"] = []
    for (a, b), (c, d) in analysis.get("gains", []):
        for m in measures:
            result["gains"].append({"first": [a, b], "second": [c, d], "measure": m} | st.gain_contrast(
                *(by_seed(rows, arm, m) for arm in (a, b, c, d))))
    result["paper"] = paper_comparisons(paper, result)
    result["settings"] = setting_comparisons(analysis, result)
    tables = per_start_tables(study_dir, rows, arms)
    result["per_test_start"] = per_start_statistics(tables, labels)
    curves = training_curves(study_dir, rows, labels)
    result["training_spread"] = training_spread(curves)
    result["_training_curves"] = curves  # for the figures; not written to statistics.json
    # The best run of each arm: the best value of the first measure (ties, and runs without one: the higher champion
    # fitness); its champion is drawn (the paper's Fig. 3 for SBB's policy trees).
    first = measures[0]
    sign = 1 if first in lower else -1

    def rank(r):
        v = r.get(first)
        return (0, sign * v, -(r.get("champion_fitness") or 0)) if isinstance(v, float) else (
            1, 0, -(r.get("champion_fitness") or 0))

    result["best_runs"] = {}
    for arm in arms:
        mine = [r for r in rows if r["arm"] == arm]
        if mine:
            best = min(mine, key=rank)
            result["best_runs"][arm] = {"run": int(best["run"]), "seed": int(best["seed"]), first: best.get(first)}
    return spec, rows, labels, result, tables, measures


def analyze(study_dir: Path) -> dict:
    """compute, then the figures, report.md and statistics.json."""
    from . import figures  # matplotlib only here

    spec, rows, labels, result, tables, measures = compute(study_dir)
    made, notes = figures.measure_figures(study_dir, spec, rows, labels, result, tables, measures)
    result.pop("_training_curves", None)
    result["figures"] = made
    result["notes"] = notes
    write_report(study_dir, spec, result, labels, measures)
    (study_dir / "statistics.json").write_text(json.dumps(result, indent=1) + "\n")
    return result


def tests_section(e: dict, labels: dict, sample: str) -> list[str]:
    """One measure's table per arm (n is the sample: runs or test starts), its omnibus test and its sentences."""
    L = [f"| arm | {sample} | mean (95 % CI) | sd | median | IQR | min – max | Shapiro–Wilk p |",
         "|---|---:|---|---:|---:|---:|---|---:|"]
    for arm, d in e["per_arm"].items():
        lo, hi = d["mean_ci95"]
        ci = f" ({fmt(lo)} – {fmt(hi)})" if lo is not None else ""
        L.append(f"| {labels[arm]} | {d['n']} | {fmt(d['mean'])}{ci} | {fmt(d['sd'])} | {fmt(d['median'])} | "
                 f"{fmt(d['iqr'])} | {fmt(d['min'])} – {fmt(d['max'])} | {fmt(d['shapiro_p'])} |")
    o = e["omnibus"]
    L += ["", f"Omnibus: {o['test']}, statistic {fmt(o['statistic'])}, p = {fmt(o['p'])}"
              f" ({'significant' if o['significant'] else 'not significant'} at 0.05)." if o["test"] else
          f"Omnibus: no test ({o['reason']}).", ""]
    return L + [f"- {s}" for s in e["sentences"]]

def write_report(study_dir, spec, result, labels, measures):
    L = [f"# Study {spec['name']}", "",
         f"Made by `neuroevo study {spec['file']}`, redrawn by `neuroevo study --analyze {study_dir}`; "
         f"{spec['runs']} runs per arm planned, seeds {spec['first_seed']} … {spec['first_seed'] + spec['runs'] - 1}.",
         "Statistics: Shapiro–Wilk per arm; ANOVA when every arm is normal and Levene accepts equal variances, else "
         "Kruskal–Wallis; pairwise t-tests (both arms normal) or Mann–Whitney U, Bonferroni-corrected; "
         "Vargha–Delaney A12 (scipy.stats).", "", "## Arms", "",
         "| arm | config | runs | success (95 % Wilson interval) |", "|---|---|---:|---|"]
    for a in spec["arms"]:
        r = result["arms"][a["name"]]
        s = r["success"]
        succ = f"{s['successes']}/{s['n']} = {100 * s['rate']:.1f} % ({100 * s['low']:.1f} – {100 * s['high']:.1f})" \
            if s and s["n"] else "–"
        extra = (" " + " ".join(f"`--set {x}`" for x in a["set"])) if a["set"] else ""
        L.append(f"| {a['label']} | `{a['config']}`{extra} | {r['runs']} | {succ} |")
    for m in measures:
        e = result["measures"][m]
        unit = " (% of counted test starts)" if e["percent_of_counted_test_starts"] else ""
        L += ["", f"## {m}{unit}", ""] + tests_section(e, labels, "n")
    gen = [(g, n) for g, n in GENERALIZATION if g in result["measures"]]
    if gen:
        L += ["", "## Generalization, three readings", "",
              "Per run: the champion's share of the counted test starts solved; the mean share over every host / "
              "genome of the final population; the share solved by at least one of them (the union).", "",
              "| arm | " + " | ".join(n for _, n in gen) + " |", "|---|" + "---:|" * len(gen)]
        for arm in labels:
            L.append(f"| {labels[arm]} | " + " | ".join(
                f"{fmt(result['measures'][g]['per_arm'][arm]['mean'])} %" for g, _ in gen) + " |")
    for reading, e in result.get("per_test_start", {}).items():
        what = "the mean share of the final populations" if reading == "population" else "the share of runs' champions"
        paper = (" This is the paper's Fig. 6 statistic ('average solution rates per point'): its mean over the starts "
                 "equals the per-run population mean reading, but the tests see the starts, not the runs."
                 if reading == "population" else "")
        L += ["", f"## Per test start: {what} solving it (%)", "",
              f"The sample is the {e['starts']} counted test starts, not the runs.{paper}", ""] + tests_section(
            e, labels, "starts")
    if result.get("paired"):
        L += ["", "## Paired by seed", "",
              "Arm B against arm A on the seeds both ran: the Wilcoxon signed-rank test on the differences B − A "
              "(seeds with no difference left out), in runs.csv's unit (test starts, for the test counts); and the "
              "ratio of B's mean to A's over those seeds (the paper's ×1.62 for SBB 1 over SBB 0) with a 95 % "
              "bootstrap interval over the seeds (BCa, 9 999 resamples).", "",
              "| A | B | measure | seeds | B higher / lower / equal | mean difference | Wilcoxon p | B / A (95 % CI) |",
              "|---|---|---|---:|---|---:|---:|---|"]
        for c in (c for c in result["paired"] if c["n"]):
            verdict = " (significant at 0.05)" if c["significant"] else ""
            ratio = "–" if c.get("ratio") is None else f"×{fmt(c['ratio'])}" + (
                f" ({fmt(c['ratio_low'])} – {fmt(c['ratio_high'])})" if c.get("ratio_low") is not None else "")
            L.append(f"| {labels[c['a']]} | {labels[c['b']]} | {c['measure']} | {c['n']} | {c['higher']} / "
                     f"{c['lower']} / {c['equal']} | {fmt(c['mean_difference'])} | {fmt(c['p'])}{verdict} | "
                     f"{ratio} |")
    if result.get("gains"):
        L += ["", "## Gains compared", "",
              "Does the gain of one arm over its base (B over A) change under another setting (D over C)? Seed by seed "
              "on the seeds all four arms ran: the Wilcoxon signed-rank test on (D − C) − (B − A), in runs.csv's unit; "
              "and the quotient of the ratios of means, (D / C) / (B / A), with a 95 % bootstrap interval over the "
              "seeds (BCa, 9 999 resamples): above 1 where the relative gain grows.", "",
              "| B over A | D over C | measure | seeds | D − C larger / smaller / equal | mean gains | Wilcoxon p | "
              "B / A, D / C | quotient (95 % CI) |", "|---|---|---|---:|---|---|---:|---|---|"]
        for c in (c for c in result["gains"] if c["n"]):
            (a, b), (cc, d) = c["first"], c["second"]
            p = "–" if c["p"] is None else fmt(c["p"]) + (" (significant at 0.05)" if c["significant"] else "")
            ratios = "–" if c["ratio_first"] is None else f"×{fmt(c['ratio_first'])}, ×{fmt(c['ratio_second'])}"
            q = "–" if c["ratio_of_ratios"] is None else f"×{fmt(c['ratio_of_ratios'])}" + (
                f" ({fmt(c['low'])} – {fmt(c['high'])})" if c["low"] is not None else "")
            L.append(f"| {labels[b]} over {labels[a]} | {labels[d]} over {labels[cc]} | {c['measure']} | {c['n']} | "
                     f"{c['higher']} / {c['lower']} / {c['equal']} | {fmt(c['gain_first'])}, {fmt(c['gain_second'])} | "
                     f"{p} | {ratios} | {q} |")
    if result["paper"]:
        L += ["", "## Against the paper", "",
              "| arm | measure | paper | ours: mean (95 % CI) | paper's value inside? |", "|---|---|---:|---|---|"]
        for c in result["paper"]:
            L.append(f"| {labels.get(c['arm'], c['arm'])} | {c['measure']} | {fmt(c['paper'])} | {fmt(c['ours'])} "
                     f"({fmt(c['low'])} – {fmt(c['high'])}) | {'yes' if c['inside'] else 'no'} |")
        gen_rows = [c for c in result["paper"] if c["measure"] in dict(GENERALIZATION)]
        for arm in dict.fromkeys(c["arm"] for c in gen_rows):
            mine = [c for c in gen_rows if c["arm"] == arm]
            close = min(mine, key=lambda c: abs(c["ours"] - c["paper"]) if c["ours"] is not None else 1e9)
            inside = [dict(GENERALIZATION)[c["measure"]] for c in mine if c["inside"]]
            L.append("")
            L.append(f"{labels.get(arm, arm)}: the paper's generalization figure ({fmt(close['paper'])} %) is closest "
                     f"to the {dict(GENERALIZATION)[close['measure']]} reading ({fmt(close['ours'])} %); inside the "
                     f"95 % interval of: {', '.join(inside) if inside else 'none'}.")
    if result.get("settings"):
        sc = result["settings"]
        L += ["", "## Settings against the paper", "",
              f"Each setting is a reading of the paper as a set of arms (analysis.settings), set against the paper's "
              f"figures on {sc['measure']}: each arm's mean with its 95 % interval, and each seed-by-seed pair's "
              f"ratio of means with its bootstrap interval. Ranked: most figures inside their intervals first, then "
              f"the smaller mean relative error |ours / paper − 1| of the arms.", "",
              "| setting | arm or pair | paper | ours (95 % CI) | inside? | off by |", "|---|---|---:|---|---|---:|"]
        for name in sc["ranked"]:
            e = sc["settings"][name]
            for r in e["arms"]:
                off = "–" if r["relative_error"] is None else f"{100 * r['relative_error']:.0f} %"
                inside = "–" if r["inside"] is None else ("yes" if r["inside"] else "no")
                ours = "–" if r["ours"] is None else f"{fmt(r['ours'])} ({fmt(r['low'])} – {fmt(r['high'])})"
                L.append(f"| {name} | {labels.get(r['arm'], r['arm'])} | {fmt(r['paper'])} | {ours} | {inside} | {off} |")
            for r in e["ratios"]:
                ours = f"×{fmt(r['ours'])}" + (f" ({fmt(r['low'])} – {fmt(r['high'])})" if r["low"] is not None else "")
                L.append(f"| {name} | {labels.get(r['b'], r['b'])} / {labels.get(r['a'], r['a'])} | ×{fmt(r['paper'])} | "
                         f"{ours} | {'yes' if r['inside'] else 'no'} | – |")
        best = sc["settings"][sc["ranked"][0]]
        err = best["mean_relative_error"]
        L += ["", f"Nearest the paper: **{sc['ranked'][0]}**, with {best['inside']} of its {best['figures']} figures "
                  f"inside our intervals" + (f" and its arms off by {100 * err:.0f} % on average." if err is not None
                                             else ".")]
    if result.get("training_spread"):
        spread = result["training_spread"]
        cols = [(c, n) for c, n in SPREAD if any(c in v for v in spread.values())]
        L += ["", "## The training points at the end", "",
              "Each run's last row of generations.csv: median (interquartile range) over the runs.", "",
              "| arm | " + " | ".join(n for _, n in cols) + " |", "|---|" + "---:|" * len(cols)]
        for arm, v in spread.items():
            cells = [f"{fmt(v[c]['median'])} ({fmt(v[c]['q1'])} – {fmt(v[c]['q3'])})" if c in v and v[c]["n"] else "–"
                     for c, _ in cols]
            L.append(f"| {labels[arm]} | " + " | ".join(cells) + " |")
    if result.get("best_runs"):
        first = measures[0]
        L += ["", "Best run of each arm (by " + first + "; its champion is drawn below): " + "; ".join(
            f"{labels[a]} run {b['run']} (seed {b['seed']}, {first} {fmt(b[first])})"
            for a, b in result["best_runs"].items()) + "."]
    L += ["", "## Figures", ""] + [f"![{f}](figures/{f}.png)" for f in result["figures"]]
    L += ["", *result["notes"]] if result["notes"] else []
    (study_dir / "report.md").write_text("\n".join(L) + "\n")

def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    try:
        result = analyze(Path(argv[1]))
    except BadInput as e:
        print(f"neuroevo study: error: {e}", file=sys.stderr)
        return 2
    n = sum(a["runs"] for a in result["arms"].values())
    print(f"analysis: {n} runs, {len(result['figures'])} figures, report {Path(argv[1]) / 'report.md'}")
    return 0
if __name__ == "__main__":
    sys.exit(main(sys.argv))
