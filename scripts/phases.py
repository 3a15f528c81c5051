#!/usr/bin/python3
"""Does a swing-up policy tree hand phases of its swing-up to different hosts (the paper's Figs. 3 and 4)?

    /usr/bin/python3 scripts/phases.py RUN... --out FOLDER [--neuroevo build/bin/neuroevo] [--start THETA1]
                                       [--test-set] [--share S]

Each RUN is a run folder of a policy-tree algorithm (hsbb) on an Acrobot task, holding champion.json (or .gz) and
config.yaml. The script asks `neuroevo evaluate --trajectory` for the champion's episode from the hanging start
(θ1 = 3π/2, or --start) and reads which host of the level below the root took each decision (`level<l>_host`).
Then it plays alone, from the same start, every host the root can hand a decision to (the host as the root of a
tree of the levels below it; indices as in champion.dot, h<l>_<index>). For one RUN it writes to FOLDER, for
several to FOLDER/<arm>-<run>/ each, plus FOLDER/phases.csv (one row per run, the runs that combine first):
  phases.json      the tree's decisions to the capture region (null: not within the episode), how often the deciding
                   host changes, the phases (runs of one deciding host: first decision, length, host), and per host
                   its decisions in the tree, its own decisions to the capture region alone (null: never) and
                   whether alone it plays the tree's very actions, decision for decision (a clone on this start);
                   `combines` is true when at least two hosts take at least `--share` of the decisions each and the
                   tree reaches the capture region sooner than any of its hosts alone;
  trajectory.png   the episode with the deciding host marked at every decision;
  policy_tree.png  champion.dot drawn by Graphviz's dot, when the run has one and dot is installed.
With --test-set the script also plays the tree from every counted test start it solves and counts, in
phases.json's `by_height`, each host's decisions by the height of the feet when it decided (sin θ1 + sin(θ1 + θ2),
−2 hanging, 2 upright, in eight bands): a tree that hands the low swings to one host and the approach to the top to
another shows it there, and in phases_by_height.png. The start analysed above is then, of those solved starts, the
one where two hosts take at least `--share` of the decisions each (one no host solves alone, if there is one) with
the fewest changes of deciding host per decision.
"""
import collections
import itertools
import json
import math
import pathlib
import shutil
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from combining import (arguments, draw_policy_tree, draw_trajectory, each_run, evaluate, host_alone,  # noqa: E402
                       load_tree, plt, read_numbers, task_arguments)

HANGING = 1.5 * math.pi


def episode(neuroevo, policy, task_args, start, work):
    """The policy's episode from `start`: its rows, and its decisions to the capture region (None: not reached)."""
    rows_file = work / "trajectory.csv"
    rows_file.write_text(evaluate(neuroevo, policy, task_args, trajectory=repr(start)))
    rows = read_numbers(rows_file)
    reached = next((int(r["step"]) for r in rows if r["in_capture_region"]), None)
    return rows, reached


def feet_height(theta1, theta2):
    return math.sin(theta1) + math.sin(theta1 + theta2)


def by_height(episodes, column, bands=8):
    """Each host's decisions by the feet's height before the decision, over (start θ1, rows) episodes."""
    counts = [collections.Counter() for _ in range(bands)]
    for start, rows in episodes:
        before = [(start, 0.0)] + [(r["theta1"], r["theta2"]) for r in rows[:-1]]
        for (theta1, theta2), row in zip(before, rows):
            band = min(int((feet_height(theta1, theta2) + 2.0) / 4.0 * bands), bands - 1)
            counts[band][int(row[column])] += 1
    return [{"low": -2.0 + 4.0 * b / bands, "high": -2.0 + 4.0 * (b + 1) / bands,
             "decisions": {str(h): n for h, n in sorted(c.items())}} for b, c in enumerate(counts)]


def draw_by_height(bands, file, title):
    hosts = sorted({h for b in bands for h in b["decisions"]}, key=int)
    colours = plt.get_cmap("tab10")
    fig, ax = plt.subplots(figsize=(7, 3.6))
    left = [0.0] * len(bands)
    for n, h in enumerate(hosts):
        share = [b["decisions"].get(h, 0) / max(1, sum(b["decisions"].values())) for b in bands]
        ax.barh(range(len(bands)), share, left=left, color=colours(n % 10), label=f"h_{h}")
        left = [a + s for a, s in zip(left, share)]
    ax.set_yticks(range(len(bands)), [f"{b['low']:+.1f} … {b['high']:+.1f} "
                                      f"({sum(b['decisions'].values())})" for b in bands])
    ax.set_ylabel("feet height (decisions)")
    ax.set_xlabel("share of the decisions")
    ax.set_title(title)
    ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    fig.savefig(file, dpi=110)
    plt.close(fig)


def example_start(episodes, column, share, alone):
    """Of the episodes, the start where two hosts take at least `share` of the decisions each: one that no host
    solves alone (`alone`: the starts some host solves alone) if there is one, then the fewest changes of deciding
    host per decision (None: no such episode)."""
    candidates = []
    for start, rows in episodes:
        deciding = [int(r[column]) for r in rows]
        top = collections.Counter(deciding).most_common(2)
        if len(top) == 2 and top[1][1] >= share * len(deciding):
            changes = sum(1 for a, b in zip(deciding, deciding[1:]) if a != b)
            candidates.append((start in alone, changes / len(deciding), start))
    return min(candidates)[2] if candidates else None


def phases_of(run, out, neuroevo, start, share, test_set=False):
    """Writes FOLDER's files for one run folder and returns its phases.json."""
    out.mkdir(parents=True, exist_ok=True)
    champion_path, tree, level = load_tree(run)
    column = f"level{level}_host"
    task_args = task_arguments(run / "config.yaml")
    work = pathlib.Path(tempfile.mkdtemp(prefix="phases-"))
    try:
        whole = work / "tree.json"
        whole.write_text(json.dumps(tree))
        host_files = {}  # every host the root can hand a decision to, as a policy file of its own
        for host in sorted({s["action"] for s in tree["root"]["symbionts"]}):
            host_files[host] = work / f"host{host}.json"
            host_files[host].write_text(json.dumps(host_alone(tree, level, host)))
        extra = {}
        if test_set:
            def counted_solved(policy):
                return [p["start"][0] for p in evaluate(neuroevo, policy, task_args)["test_points"]
                        if p.get("counts", True) and p["solved"]]
            solved = counted_solved(whole)
            episodes = [(s, episode(neuroevo, whole, task_args, s, work)[0]) for s in solved]
            solved_alone = set().union(*(counted_solved(f) for f in host_files.values()))
            extra = {"test_starts_solved": len(solved), "solved_by_no_host_alone": len(set(solved) - solved_alone),
                     "by_height": by_height(episodes, column)}
            draw_by_height(extra["by_height"], out / "phases_by_height.png",
                           f"the deciding host by the feet's height: {len(solved)} counted test starts solved")
            example = example_start(episodes, column, share, solved_alone)
            start = start if example is None else example
        rows, reached = episode(neuroevo, whole, task_args, start, work)
        deciding = [int(r[column]) for r in rows]
        actions = [r["action"] for r in rows]
        phases = []
        first = 1
        for host, group in itertools.groupby(deciding):
            length = sum(1 for _ in group)
            phases.append({"first": first, "length": length, "host": host})
            first += length
        hosts = []
        for host, file in host_files.items():
            own, reaches = episode(neuroevo, file, task_args, start, work)
            hosts.append({"host": host, "decisions": deciding.count(host), "alone_reaches_in": reaches,
                          "alone_plays_the_tree_s_actions": [r["action"] for r in own] == actions})
        hosts.sort(key=lambda h: (-h["decisions"], h["host"]))
        alone = [h["alone_reaches_in"] for h in hosts if h["alone_reaches_in"] is not None]
        major = [h for h in hosts if deciding and h["decisions"] >= share * len(deciding)]
        report = {
            "champion": str(champion_path),
            "level": level,
            "start": start,
            "decisions": len(deciding),
            "reaches_in": reached,
            "host_changes": len(phases) - 1,
            "hosts_deciding": sum(1 for h in hosts if h["decisions"] > 0),
            "second_share": (hosts[1]["decisions"] / len(deciding)) if len(hosts) > 1 and deciding else 0.0,
            "best_alone_reaches_in": min(alone) if alone else None,
            "combines": reached is not None and len(major) >= 2 and all(reached < a for a in alone),
            "hosts": hosts,
            "phases": phases,
        } | extra
        draw_trajectory(rows, out / "trajectory.png", f"policy tree from θ1 = {start:.3f}")
        (out / "phases.json").write_text(json.dumps(report, indent=2) + "\n")
        draw_policy_tree(run, out)
    finally:
        shutil.rmtree(work)
    return report


def main():
    ap = arguments(__doc__)
    ap.add_argument("--start", type=float, default=HANGING, help="θ1 of the start (default: hanging, 3π/2)")
    ap.add_argument("--test-set", action="store_true",
                    help="also the deciding host by the feet's height over the counted test starts the tree solves")
    ap.add_argument("--share", type=float, default=0.2,
                    help="the share of the decisions a host must take to count as one of the tree's phases' hosts")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    runs = [pathlib.Path(r) for r in a.runs]
    if len(runs) == 1:
        print(json.dumps(phases_of(runs[0], out, a.neuroevo, a.start, a.share, a.test_set), indent=2))
        return
    fields = ["combines", "reaches_in", "best_alone_reaches_in", "hosts_deciding", "second_share", "host_changes"]
    # The runs that combine first, then by the second host's share of the decisions, then by fewer changes.
    rows = each_run(runs, out, lambda run, folder: phases_of(run, folder, a.neuroevo, a.start, a.share, a.test_set), fields,
                    "phases.csv", order=lambda r: (not r[2], -r[6], r[7]))
    print(f"{len(rows)} champions, {sum(1 for r in rows if r[2])} combine: {out / 'phases.csv'}")


if __name__ == "__main__":
    main()
