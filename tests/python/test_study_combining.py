"""scripts/combining.py and scripts/phases.py on the golden quick two-level swing-up champion: their counts are those
`neuroevo evaluate` gives for the tree and for each host played alone, every counted start (combining.py) and every
decision of the swing-up (phases.py) is one of the root's hosts'. Needs the executable (NEUROEVO_EXECUTABLE, set by
CTest), not the compiled module."""

import csv
import json
import math
import os
import shutil
import subprocess
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TREE = ROOT / "tests" / "data" / "golden" / "quick" / "acrobot_swingup_hsbb" / "champion.json"


def evaluate(exe, policy, trajectory=None):
    args = [exe, "evaluate", str(policy), "--task", "acrobot_swingup", "--set", "lc=0.5"]
    if trajectory is not None:
        args += ["--trajectory", trajectory]
    out = subprocess.run(args, capture_output=True, text=True, check=True)
    if trajectory is not None:
        return list(csv.DictReader(out.stdout.splitlines()))
    return json.loads(out.stdout)


def run_script(script, exe, *args):
    """Runs scripts/`script` with `args` and the executable `exe`; returns the finished process."""
    return subprocess.run(["/usr/bin/python3", str(ROOT / "scripts" / script), *map(str, args), "--neuroevo", exe],
                          capture_output=True, text=True)


def run_folder(tmp):
    """A run folder: the golden champion and its config's task section."""
    run = tmp / "quick" / "run-000"
    run.mkdir(parents=True)
    (run / "champion.json").write_text(TREE.read_text())
    (run / "config.yaml").write_text("task:\n  name: acrobot_swingup\n  lc: 0.5\n  velocity_rule: any\n")
    return run


@unittest.skipUnless(os.environ.get("NEUROEVO_EXECUTABLE"), "needs the neuroevo executable (NEUROEVO_EXECUTABLE)")
class Combining(unittest.TestCase):
    def test_the_counts_are_the_tree_s_and_each_host_s_alone(self):
        exe = os.environ["NEUROEVO_EXECUTABLE"]
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            run = run_folder(tmp)
            done = run_script("combining.py", exe, run, "--out", tmp / "out")
            self.assertEqual(done.returncode, 0, done.stderr)
            report = json.loads((tmp / "out" / "combining.json").read_text())
            whole = evaluate(exe, TREE)
            self.assertEqual(report["counted"], whole["test_counted"])
            self.assertEqual(report["tree_solved"], whole["test_champion_solved"])
            tree = json.loads(TREE.read_text())
            root_hosts = sorted({s["action"] for s in tree["root"]["symbionts"]})
            self.assertEqual(sorted(h["host"] for h in report["hosts"]), root_hosts)
            self.assertEqual(sum(h["decides"] for h in report["hosts"]), report["counted"])
            # One host alone, played here without the script: the count the script reports for it.
            host = report["hosts"][0]
            part = dict(tree, levels=[], root=tree["levels"][0][host["host"]])
            (tmp / "part.json").write_text(json.dumps(part))
            self.assertEqual(host["alone_solves"], evaluate(exe, tmp / "part.json")["test_champion_solved"])
            self.assertLessEqual(report["solved_by_no_host_alone"], report["tree_solved"])
            self.assertLessEqual(report["best_host_alone_solved"], report["hosts_alone_union_solved"])
            self.assertTrue((tmp / "out" / "regions.png").stat().st_size > 0)
            if report["solved_by_no_host_alone"] > 0:
                self.assertTrue((tmp / "out" / "trajectory.png").stat().st_size > 0)
            # Two runs: a folder each and one row each in champions.csv.
            other = tmp / "quick" / "run-001"
            shutil.copytree(run, other)
            done = run_script("combining.py", exe, run, other, "--out", tmp / "both")
            self.assertEqual(done.returncode, 0, done.stderr)
            with open(tmp / "both" / "champions.csv") as f:
                rows = list(csv.DictReader(f))
            self.assertEqual([(r["arm"], r["run"]) for r in rows], [("quick", "run-000"), ("quick", "run-001")])
            self.assertEqual({int(r["tree_solved"]) for r in rows}, {report["tree_solved"]})
            self.assertTrue((tmp / "both" / "quick-run-001" / "combining.json").exists())

    def test_the_phases_are_the_swing_up_s_deciding_hosts(self):
        exe = os.environ["NEUROEVO_EXECUTABLE"]
        with tempfile.TemporaryDirectory() as tmp:
            tmp = Path(tmp)
            run = run_folder(tmp)
            done = run_script("phases.py", exe, run, "--out", tmp / "out")
            self.assertEqual(done.returncode, 0, done.stderr)
            report = json.loads((tmp / "out" / "phases.json").read_text())
            self.assertAlmostEqual(report["start"], 1.5 * math.pi)
            rows = evaluate(exe, TREE, trajectory=repr(1.5 * math.pi))
            self.assertEqual(report["decisions"], len(rows))
            reached = [int(r["step"]) for r in rows if r["in_capture_region"] == "1"]
            self.assertEqual(report["reaches_in"], reached[0] if reached else None)
            # The phases cover the episode, decision by decision, with the trajectory's deciding host.
            deciding = [int(r["level0_host"]) for r in rows]
            self.assertEqual([p["host"] for p in report["phases"] for _ in range(p["length"])], deciding)
            self.assertEqual(report["host_changes"], sum(1 for a, b in zip(deciding, deciding[1:]) if a != b))
            self.assertEqual(sum(h["decisions"] for h in report["hosts"]), len(rows))
            tree = json.loads(TREE.read_text())
            self.assertEqual(sorted(h["host"] for h in report["hosts"]),
                             sorted({s["action"] for s in tree["root"]["symbionts"]}))
            # A host alone, played here without the script.
            host = report["hosts"][0]
            part = dict(tree, levels=[], root=tree["levels"][0][host["host"]])
            (tmp / "part.json").write_text(json.dumps(part))
            own = evaluate(exe, tmp / "part.json", trajectory=repr(1.5 * math.pi))
            alone = [int(r["step"]) for r in own if r["in_capture_region"] == "1"]
            self.assertEqual(host["alone_reaches_in"], alone[0] if alone else None)
            self.assertEqual(host["alone_plays_the_tree_s_actions"],
                             [float(r["action"]) for r in own] == [float(r["action"]) for r in rows])
            self.assertTrue((tmp / "out" / "trajectory.png").stat().st_size > 0)

            # --test-set: the decisions of the tree's episodes from the counted starts it solves, by the feet's height.
            done = run_script("phases.py", exe, run, "--out", tmp / "set", "--test-set")
            self.assertEqual(done.returncode, 0, done.stderr)
            report = json.loads((tmp / "set" / "phases.json").read_text())
            points = evaluate(exe, TREE)["test_points"]
            solved = [p["start"][0] for p in points if p["counts"] and p["solved"]]
            self.assertEqual(report["test_starts_solved"], len(solved))
            self.assertGreater(len(solved), 0)
            lengths = [len(evaluate(exe, TREE, trajectory=repr(s))) for s in solved]
            self.assertEqual(sum(n for band in report["by_height"] for n in band["decisions"].values()), sum(lengths))
            self.assertEqual(len(report["by_height"]), 8)
            self.assertIn(report["start"], solved + [1.5 * math.pi])
            self.assertTrue((tmp / "set" / "phases_by_height.png").stat().st_size > 0)


if __name__ == "__main__":
    unittest.main()
