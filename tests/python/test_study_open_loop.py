"""scripts/open_loop_swingup.py: its copy of the Acrobot's dynamics follows the task's (neuroevo simulate) decision
by decision along the stored 80-decision swing-up, and a short search's sequence reaches the capture region at the
decision the task itself reports. Needs the executable (NEUROEVO_EXECUTABLE, set by CTest)."""

import contextlib
import csv
import importlib.util
import io
import os
import subprocess
import tempfile
import unittest
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
SPEC = importlib.util.spec_from_file_location("open_loop_swingup", ROOT / "scripts" / "open_loop_swingup.py")
open_loop = importlib.util.module_from_spec(SPEC)
SPEC.loader.exec_module(open_loop)


@unittest.skipUnless(os.environ.get("NEUROEVO_EXECUTABLE"), "needs NEUROEVO_EXECUTABLE (run through CTest)")
class OpenLoopSwingUp(unittest.TestCase):
    def setUp(self):
        self.exe = os.environ["NEUROEVO_EXECUTABLE"]

    def test_its_dynamics_follow_the_tasks_along_the_stored_swing_up(self):
        actions = [int(a) for a in (ROOT / "tests" / "data" / "swingup_80_actions.txt").read_text().split()]
        out = subprocess.run([self.exe, "simulate", "--task", "acrobot_swingup", "--start", repr(open_loop.HANGING),
                              "--actions", "-"], input="\n".join(map(str, actions)) + "\n", capture_output=True,
                             text=True, check=True).stdout
        rows = list(csv.DictReader(io.StringIO(out)))
        self.assertEqual(len(rows), 80)  # the episode ends in the capture region at decision 80
        model = open_loop.Acrobot("any")
        s = np.array([[open_loop.HANGING], [0.0], [0.0], [0.0]])
        for t, (a, row) in enumerate(zip(actions, rows), start=1):
            s = model.decide(s, np.array([float(a)]))
            task = [float(row[k]) for k in ("theta1", "theta2", "dtheta1", "dtheta2")]
            np.testing.assert_allclose(s[:, 0], task, rtol=0, atol=1e-9, err_msg=f"decision {t}")
            captured, _ = model.judge(s)
            self.assertEqual(bool(captured[0]), row["in_capture_region"] == "1", f"decision {t}")
        # The same state under the strict rule is not in the capture region: θ̇2 = 1.99 rad/s is not small.
        self.assertFalse(open_loop.Acrobot("all").judge(s)[0][0])

    def test_a_short_search_reaches_the_capture_region_where_the_task_says(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = Path(tmp) / "actions.txt"
            printed = io.StringIO()
            with contextlib.redirect_stdout(printed):
                code = open_loop.main(["--horizon", "95", "--samples", "400", "--iterations", "15", "--restarts", "1",
                                       "--neuroevo", self.exe, "--out", str(out)])
            self.assertEqual(code, 0, printed.getvalue())
            actions = [int(a) for a in out.read_text().split()]
            self.assertLessEqual(len(actions), 95)
            self.assertTrue(set(actions) <= {-1, 1})
            self.assertEqual(open_loop.simulate(self.exe, "any", actions), len(actions))
            self.assertIn(f"neuroevo simulate: capture at decision {len(actions)}", printed.getvalue())


if __name__ == "__main__":
    unittest.main()
