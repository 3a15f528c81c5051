"""The Python package and the Python-task bridge, on the repository's Gymnasium-API environments (gym_envs.py);
the comparisons with the real gymnasium run only where it is importable.

Run by CTest (Python.Package) with PYTHONPATH holding build/python and this folder, and NEUROEVO_EXECUTABLE
naming the build's executable.
"""
import copy
import csv
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import gym_envs
import neuroevo

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
TEST_SEED_BASE = 2**30

try:
    import gymnasium  # noqa: F401
    HAVE_GYMNASIUM = True
except ImportError:
    HAVE_GYMNASIUM = False


def cartpole_config(algorithm="sbb", generations=4, **task):
    """A short run on the repository's CartPole (the `python` task)."""
    algo = {"name": algorithm, "generations": generations}
    if algorithm == "sbb":
        algo.update(host_population=20, host_gap=10, point_population=8, point_gap=4)
    else:
        algo.update(population=20, point_population=8, point_gap=4)
    return {"experiment": {"name": "py_cartpole", "seed": 5, "threads": 1},
            "task": {"name": "python", "class": "gym_envs:CartPole", "path": str(HERE), "test_seeds": 4,
                     "max_steps": 200, **task},
            "algorithm": algo}


def without_wall(summary):
    s = copy.deepcopy(summary)
    for key in ("wall_seconds", "evaluations_per_second", "output"):
        s.pop(key, None)
    return s


class PackageTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_list_and_describe_name_the_python_tasks(self):
        entries = neuroevo.list()
        for task in ("python", "gymnasium", "acrobot_swingup"):
            self.assertIn(task, entries["tasks"])
        self.assertIn("sbb", entries["algorithms"])
        keys = {p["key"]: p for p in neuroevo.describe("gymnasium")["params"]}
        self.assertEqual(keys["kwargs"]["type"], "map")
        self.assertEqual(keys["test_seeds"]["default"], "100")
        self.assertEqual(neuroevo.describe("experiment")["kind"], "experiment")
        with self.assertRaisesRegex(neuroevo.UsageError, "no_such"):
            neuroevo.describe("no_such")

    def test_a_run_from_a_dict_reports_progress_and_repeats_at_any_thread_count(self):
        seen = []
        first = neuroevo.run(cartpole_config(), out=self.dir / "a", progress=seen.append)
        self.assertEqual([p["generation"] for p in seen], [1, 2, 3, 4])
        self.assertTrue(all(p["generations"] == 4 for p in seen))
        summary = first["summary"]
        self.assertEqual(summary["generations"], 4)
        self.assertEqual(summary["task"], "python")
        # Every host meets every point each generation: evaluations are counted, not guessed.
        self.assertGreater(summary["evaluations"], 0)
        self.assertTrue((self.dir / "a" / "champion.json").exists())
        again = neuroevo.run(cartpole_config(), out=self.dir / "b", threads=2, quiet=True)
        self.assertEqual(without_wall(again["summary"]), without_wall(summary))

    def test_the_command_line_gives_the_package_s_result(self):
        config = self.dir / "cartpole.yaml"
        import yaml
        config.write_text(yaml.safe_dump(cartpole_config()))
        from_package = neuroevo.run(config, out=self.dir / "pkg", quiet=True)["summary"]
        env = dict(os.environ, NEUROEVO_PLUGIN_PATH=str(pathlib.Path(neuroevo._core.__file__).parents[2] / "plugins"))
        done = subprocess.run([neuroevo.executable(), "run", str(config), "--out", str(self.dir / "cli"), "--quiet"],
                              env=env, capture_output=True, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)
        from_cli = json.loads((self.dir / "cli" / "summary.json").read_text())
        self.assertEqual(without_wall(from_cli), without_wall(from_package))

    def test_the_champion_acts_in_python_as_it_did_in_the_run(self):
        result = neuroevo.run(cartpole_config(generations=6), out=self.dir / "run", quiet=True)
        policy = neuroevo.load_policy(self.dir / "run" / "champion.json")
        self.assertEqual(policy.observation_size, 4)
        returns = []
        for i in range(4):  # the test seeds, played here step by step with the champion
            env = gym_envs.CartPole()
            obs, _ = env.reset(seed=TEST_SEED_BASE + i)
            total, steps, done = 0.0, 0, False
            while not done and steps < 200:
                action = policy.act(np.asarray(obs, dtype=np.float64))
                obs, reward, terminated, truncated, _ = env.step(int(action))
                total, steps, done = total + reward, steps + 1, terminated or truncated
            returns.append(total)
        self.assertAlmostEqual(result["summary"]["test_mean_return"], sum(returns) / 4, places=12)
        batch = policy.act(np.zeros((5, 4)))
        self.assertEqual(batch.shape, (5,))
        with self.assertRaisesRegex(neuroevo.UsageError, "4 values"):
            policy.act(np.zeros((2, 3)))

    def test_a_policy_tree_names_the_host_that_decides(self):
        neuroevo.run(str(ROOT / "configs/quick/acrobot_swingup_hsbb.yaml"), out=self.dir / "tree", quiet=True)
        policy = neuroevo.load_policy(self.dir / "tree" / "champion.json")
        self.assertEqual(policy.trace_names, ["level0_host"])
        rows = list(csv.DictReader(open(self.dir / "tree" / "champion_trajectory.csv")))
        # Row t holds the state after decision t and the host that took decision t: the host of decision t + 1 is the
        # trace of row t's state.
        for before, after in zip(rows, rows[1:]):
            state = [float(before[k]) for k in ("theta1", "theta2", "dtheta1", "dtheta2")]
            self.assertEqual(policy.trace(state), [float(after["level0_host"])])
        with self.assertRaisesRegex(neuroevo.UsageError, "4 values"):
            policy.trace([0.0])

    def test_a_vector_environment_plays_the_same_episodes(self):
        single = neuroevo.run(cartpole_config(), out=self.dir / "single", quiet=True)["summary"]
        vector = neuroevo.run(cartpole_config(**{"class": "gym_envs:VectorCartPole", "vector": True}),
                              out=self.dir / "vector", quiet=True)["summary"]
        self.assertEqual(without_wall(vector), without_wall(single))

    def test_box_actions_for_neat_and_for_sbb_through_action_levels(self):
        pendulum = {"name": "python", "class": "gym_envs:Pendulum", "path": str(HERE), "test_seeds": 2,
                    "return_low": -2000}
        neat = cartpole_config("neat", generations=2)
        neat["task"] = pendulum
        s = neuroevo.run(neat, out=self.dir / "neat", quiet=True)["summary"]
        self.assertEqual(s["generations"], 2)
        self.assertLessEqual(s["test_mean_return"], 0.0)
        sbb = cartpole_config("sbb", generations=2)
        sbb["task"] = dict(pendulum, action_levels=5)
        s = neuroevo.run(sbb, out=self.dir / "sbb", quiet=True)["summary"]
        self.assertLessEqual(s["test_mean_return"], 0.0)

    def test_bad_environments_are_named_and_nothing_is_half_written(self):
        for fault, message in (("raise", "step raised RuntimeError: the cart fell off the table"),
                               ("shape", "observation of 3 values; the observation space has 4"),
                               ("nan", "observation with nan"),
                               ("four", "step must return .observation, reward, terminated, truncated, info.")):
            with self.subTest(fault=fault):
                config = cartpole_config(**{"class": "gym_envs:Faulty", "kwargs": {"fault": fault}})
                with self.assertRaisesRegex(RuntimeError, r"task python \(gym_envs:Faulty\): .*" + message):
                    neuroevo.run(config, out=self.dir / fault, quiet=True)
        with self.assertRaisesRegex(neuroevo.UsageError, "cannot import module 'no_such_module'"):
            neuroevo.run(cartpole_config(**{"class": "no_such_module:Env"}), out=self.dir / "missing", quiet=True)
        self.assertFalse((self.dir / "missing").exists())
        with self.assertRaisesRegex(neuroevo.UsageError, "unknown key"):
            neuroevo.run(cartpole_config(colour="red"), out=self.dir / "key", quiet=True)

    def test_a_missing_module_is_exit_code_2_on_the_command_line(self):
        import yaml
        config = self.dir / "missing.yaml"
        config.write_text(yaml.safe_dump(cartpole_config(**{"class": "no_such_module:Env"})))
        env = dict(os.environ, NEUROEVO_PLUGIN_PATH=str(pathlib.Path(neuroevo._core.__file__).parents[2] / "plugins"))
        done = subprocess.run([neuroevo.executable(), "run", str(config), "--out", str(self.dir / "x")], env=env,
                              capture_output=True, text=True)
        self.assertEqual(done.returncode, 2)
        self.assertIn("cannot import module 'no_such_module'", done.stderr)

    def test_ctrl_c_checkpoints_and_resume_finishes_the_same_run(self):
        whole = neuroevo.run(cartpole_config(generations=6), out=self.dir / "whole", quiet=True)["summary"]

        def interrupt(progress):
            if progress["generation"] == 2:
                os.kill(os.getpid(), signal.SIGINT)

        with self.assertRaises(KeyboardInterrupt):
            neuroevo.run(cartpole_config(generations=6), out=self.dir / "cut", progress=interrupt)
        self.assertTrue((self.dir / "cut" / "checkpoint.json").exists())
        self.assertFalse((self.dir / "cut" / "summary.json").exists())
        resumed = neuroevo.resume(self.dir / "cut", quiet=True)["summary"]
        self.assertEqual(without_wall(resumed), without_wall(whole))

    def test_ctrl_c_on_the_command_line_while_python_steps_checkpoints_and_resumes(self):
        # The CLI embeds the interpreter without Python's signal handlers: SIGINT reaches the runner while an
        # environment's step runs in Python, the generation ends, a checkpoint is written (exit 130), and --resume
        # finishes the run the uninterrupted one is.
        import time
        import yaml
        config = self.dir / "slow.yaml"
        config.write_text(yaml.safe_dump(cartpole_config(generations=4, max_steps=100,
                                                         **{"class": "gym_envs:SlowCartPole"})))
        env = dict(os.environ, NEUROEVO_PLUGIN_PATH=str(pathlib.Path(neuroevo._core.__file__).parents[2] / "plugins"))
        whole = subprocess.run([neuroevo.executable(), "run", str(config), "--out", str(self.dir / "whole"), "--quiet"],
                               env=env, capture_output=True, text=True)
        self.assertEqual(whole.returncode, 0, whole.stderr)
        run = subprocess.Popen([neuroevo.executable(), "run", str(config), "--out", str(self.dir / "cut"), "--quiet"],
                               env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        log = self.dir / "cut" / "generations.csv"
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not (log.exists() and len(log.read_text().splitlines()) >= 2):
            time.sleep(0.01)  # the first generation is logged: the run is in its episodes now
        run.send_signal(signal.SIGINT)
        _, err = run.communicate(timeout=120)
        self.assertEqual(run.returncode, 130, err)
        self.assertTrue((self.dir / "cut" / "checkpoint.json").exists())
        self.assertFalse((self.dir / "cut" / "summary.json").exists())
        resumed = subprocess.run([neuroevo.executable(), "run", "--resume", str(self.dir / "cut"), "--quiet"],
                                 env=env, capture_output=True, text=True)
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertEqual(without_wall(json.loads((self.dir / "cut" / "summary.json").read_text())),
                         without_wall(json.loads((self.dir / "whole" / "summary.json").read_text())))

    def test_an_exception_in_the_progress_callback_stops_the_run_after_a_checkpoint(self):
        def fail(progress):
            if progress["generation"] == 1:
                raise ArithmeticError("from the callback")

        with self.assertRaisesRegex(ArithmeticError, "from the callback"):
            neuroevo.run(cartpole_config(), out=self.dir / "cb", progress=fail)
        self.assertTrue((self.dir / "cb" / "checkpoint.json").exists())


@unittest.skipUnless(HAVE_GYMNASIUM, "gymnasium is not importable (it is not a Debian package)")
class RealGymnasiumTest(unittest.TestCase):
    def test_the_repository_s_cartpole_is_gymnasium_s(self):
        import gymnasium
        real, ours = gymnasium.make("CartPole-v1"), gym_envs.CartPole()
        for seed in (0, 7, TEST_SEED_BASE):
            a, _ = real.reset(seed=seed)
            b, _ = ours.reset(seed=seed)
            np.testing.assert_array_equal(a, b)
            for t in range(60):
                action = (t * 7 + seed) % 2
                ra, rb = real.step(action), ours.step(action)
                np.testing.assert_array_equal(ra[0], rb[0])
                self.assertEqual(ra[1:4], rb[1:4])
                if ra[2]:
                    break

    def test_the_bridge_on_cartpole_v1_gives_the_python_task_s_result(self):
        with tempfile.TemporaryDirectory() as tmp:
            ours = neuroevo.run(cartpole_config(), out=pathlib.Path(tmp) / "ours", quiet=True)["summary"]
            gym = cartpole_config()
            gym["task"] = {"name": "gymnasium", "id": "CartPole-v1", "test_seeds": 4, "max_steps": 200}
            real = neuroevo.run(gym, out=pathlib.Path(tmp) / "real", quiet=True)["summary"]
        for key in ("evaluations", "episodes", "champion_fitness", "test_mean_return"):
            self.assertEqual(real.get(key), ours.get(key), key)


if __name__ == "__main__":
    unittest.main()
