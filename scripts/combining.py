#!/usr/bin/python3
"""What a policy tree's hosts do alone and together: does the tree combine them?

    /usr/bin/python3 scripts/combining.py RUN... --out FOLDER [--neuroevo build/bin/neuroevo]

Each RUN is a run folder of a policy-tree algorithm (hsbb) holding champion.json (or champion.json.gz) and the run's
config.yaml (its task section names the task and every task parameter). The script asks `neuroevo evaluate` for the
champion's outcome on every test start and the host of the level below the root that took most of each episode's
decisions (`level<l>_host`), then plays alone every host the root can hand a decision to (its symbionts' actions;
the host as the root of a tree of the levels below it; indices as in champion.dot, h<l>_<index>). For one RUN it
writes to FOLDER, for several to FOLDER/<arm>-<run>/ each, plus FOLDER/champions.csv (one row per run):
  combining.json   the counted test starts the champion solves (`tree_solved`), in how many of its episodes more than
                   one host decides, the best host's count alone, the union of the hosts' counts alone, the starts the
                   champion solves that no host solves alone; per host the counted starts where it took most
                   decisions, how many of those the champion solves, and how many counted starts it solves alone;
  regions.png      the counted test starts by θ1: the champion's deciding host and outcome, and each host alone;
  trajectory.png   the champion's episode from the start, among those no host solves alone, where the deciding host
                   changes most often (the Acrobot's trajectory picture, deciding host marked at every decision);
  policy_tree.png  champion.dot drawn by Graphviz's dot, when the run has one and dot is installed.
"""
import argparse
import collections
import csv
import gzip
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "python"))
sys.path.insert(0, str(ROOT / "scripts" / "pictures"))
from acrobot_pictures import draw_trajectory  # noqa: E402
from neuroevo.analysis.tables import read_numbers  # noqa: E402


def task_arguments(config):
    task = yaml.safe_load(pathlib.Path(config).read_text())["task"]
    sets = []
    for key, value in task.items():
        if key == "name":
            continue
        text = ("true" if value else "false") if isinstance(value, bool) else str(value)
        sets += ["--set", f"{key}={text}"]
    return ["--task", task["name"]] + sets


def evaluate(neuroevo, policy, task_args, trajectory=None):
    args = [neuroevo, "evaluate", str(policy)] + task_args
    if trajectory is not None:
        args += ["--trajectory", trajectory]
    out = subprocess.run(args, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"combining.py: {' '.join(args)} failed: {out.stderr.strip()}")
    return out.stdout if trajectory is not None else json.loads(out.stdout)


def champion_file(run):
    for name in ("champion.json", "champion.json.gz"):
        if (run / name).exists():
            return run / name
    sys.exit(f"{pathlib.Path(sys.argv[0]).name}: {run} holds no champion.json")


def load_tree(run):
    """The run's champion: its file, the policy tree, and the level just below its root."""
    champion_path = champion_file(run)
    opener = gzip.open if champion_path.suffix == ".gz" else open
    with opener(champion_path, "rt") as f:
        tree = json.load(f)
    if tree.get("kind") != "sbb_policy_tree" or not tree.get("levels"):
        sys.exit(f"{pathlib.Path(sys.argv[0]).name}: {champion_path} is not a policy tree with a level below its root")
    return champion_path, tree, len(tree["levels"]) - 1


def host_alone(tree, level, host):
    """The host `host` of level `level` as the root of a tree of the levels below it."""
    return dict(tree, levels=tree["levels"][:level], root=tree["levels"][level][host])


def draw_policy_tree(run, out):
    """out/policy_tree.png: the run's champion.dot drawn by Graphviz's dot, when it has one and dot is installed."""
    dot = run / "champion.dot"
    if dot.exists() and shutil.which("dot"):
        subprocess.run(["dot", "-Tpng", str(dot), "-o", str(out / "policy_tree.png")], check=True)


def arguments(doc):
    """The command line both scripts share: RUN..., --out FOLDER and --neuroevo."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+", metavar="RUN")
    ap.add_argument("--out", required=True)
    ap.add_argument("--neuroevo", default=str(ROOT / "build" / "bin" / "neuroevo"))
    return ap


def each_run(runs, out, one, fields, table, order=None):
    """Calls one(run, folder) for every run folder, into out/<arm>-<run>/, and writes out/`table`: a row per run of
    its arm, its run and the report's `fields` (a list's length), in `order` (a key of a row) when given."""
    rows = []
    for run in runs:
        report = one(run, out / f"{run.parent.name}-{run.name}")
        rows.append([run.parent.name, run.name] +
                    [len(report[f]) if isinstance(report[f], list) else report[f] for f in fields])
    if order is not None:
        rows.sort(key=order)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / table, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["arm", "run"] + fields)
        w.writerows(rows)
    return rows


def combine(run, out, neuroevo):
    """Writes FOLDER's files for one run folder and returns its combining.json."""
    out.mkdir(parents=True, exist_ok=True)
    champion_path, tree, level = load_tree(run)
    column = f"level{level}_host"
    task_args = task_arguments(run / "config.yaml")
    work = pathlib.Path(tempfile.mkdtemp(prefix="combining-"))
    try:
        whole = work / "tree.json"
        whole.write_text(json.dumps(tree))
        points = evaluate(neuroevo, whole, task_args)["test_points"]
        counted = [k for k, p in enumerate(points) if p.get("counts", True)]
        counted_set = set(counted)
        solved = {k for k in counted if points[k]["solved"]}
        decides = collections.defaultdict(set)  # counted starts by the host that took most of their decisions
        for k in counted:
            decides[points[k][column]].add(k)
        # Every host the root can hand a decision to (its symbionts' actions), most deciding first.
        used = sorted({s["action"] for s in tree["root"]["symbionts"]}, key=lambda h: (-len(decides.get(h, ())), h))
        alone = {}
        for host in used:
            file = work / f"host{host}.json"
            file.write_text(json.dumps(host_alone(tree, level, host)))
            alone[host] = {k for k, p in enumerate(evaluate(neuroevo, file, task_args)["test_points"])
                           if k in counted_set and p["solved"]}
        union = set().union(*alone.values())
        combined = sorted(solved - union)
        report = {
            "champion": str(champion_path),
            "level": level,
            "counted": len(counted),
            "tree_solved": len(solved),
            "tree_episodes_with_several_hosts": sum(1 for k in counted if points[k][column + "s"] > 1),
            "hosts_alone_union_solved": len(union),
            "best_host_alone_solved": max(len(s) for s in alone.values()),
            "solved_by_no_host_alone": len(combined),
            "hosts": [{"host": h, "decides": len(decides[h]), "tree_solves_there": len(decides[h] & solved),
                       "alone_solves": len(alone[h]), "alone_solves_there": len(alone[h] & decides[h])}
                      for h in alone],
        }
        # The start the tree solves and no host alone does, with the most changes of deciding host.
        best = None
        for k in combined:
            start = ",".join(repr(v) for v in points[k]["start"])
            rows_csv = evaluate(neuroevo, whole, task_args, trajectory=start)
            rows_file = work / "trajectory.csv"
            rows_file.write_text(rows_csv)
            rows = read_numbers(rows_file)
            changes = sum(1 for r0, r1 in zip(rows, rows[1:]) if r0[column] != r1[column])
            if best is None or changes > best[0]:
                best = (changes, k, start, rows)
        if best is not None:
            changes, k, start, rows = best
            report["trajectory"] = {"start": points[k]["start"], "host_changes": changes, "decisions": len(rows)}
            draw_trajectory(rows, out / "trajectory.png", f"policy tree from θ1 = {float(start.split(',')[0]):.3f}")
        (out / "combining.json").write_text(json.dumps(report, indent=2) + "\n")
        draw_regions(points, counted, solved, decides, alone, column, out / "regions.png")
        draw_policy_tree(run, out)
    finally:
        shutil.rmtree(work)
    return report


def main():
    a = arguments(__doc__).parse_args()
    out = pathlib.Path(a.out)
    runs = [pathlib.Path(r) for r in a.runs]
    if len(runs) == 1:
        print(json.dumps(combine(runs[0], out, a.neuroevo), indent=2))
        return
    fields = ["tree_solved", "tree_episodes_with_several_hosts", "best_host_alone_solved",
              "hosts_alone_union_solved", "solved_by_no_host_alone", "hosts"]
    rows = each_run(runs, out, lambda run, folder: combine(run, folder, a.neuroevo), fields, "champions.csv")
    print(f"{len(rows)} champions: {out / 'champions.csv'}")


def draw_regions(points, counted, solved, decides, alone, column, file):
    colours = plt.get_cmap("tab10")
    hosts = list(alone)
    fig, ax = plt.subplots(figsize=(8, 1.2 + 0.45 * (len(hosts) + 1)))
    theta = {k: points[k]["start"][0] for k in counted}
    for n, h in enumerate(hosts):
        for faint, mine in ((False, sorted(decides[h] & solved)), (True, sorted(decides[h] - solved))):
            if mine:
                ax.scatter([theta[k] for k in mine], [0] * len(mine), s=14, marker="s", color=colours(n % 10),
                           alpha=0.25 if faint else 1.0)
        got = sorted(alone[h])
        ax.scatter([theta[k] for k in got], [n + 1] * len(got), s=10, marker="o", color=colours(n % 10))
    ax.set_yticks(range(len(hosts) + 1), ["tree (deciding host;\nfaint: not solved)"] + [f"h_{h} alone" for h in hosts])
    ax.invert_yaxis()
    ax.set_xlabel("θ1 of the test start (rad)")
    ax.set_title(f"counted test starts solved: tree {len(solved)}, hosts alone {len(set().union(*alone.values()))} "
                 f"together, best host {max(len(s) for s in alone.values())}")
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
