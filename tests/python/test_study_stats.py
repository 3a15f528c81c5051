"""The study statistics (neuroevo.analysis.stats) and the analysis step (neuroevo.analysis.study, tables, figures) on
fixed data whose results are known by hand. Runs from the source tree: the compiled module is not needed."""

import math
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from neuroevo.analysis import stats as st  # noqa: E402
from neuroevo.analysis import tables as tb  # noqa: E402


class Describe(unittest.TestCase):
    def test_moments_and_quartiles(self):
        d = st.describe([1, 2, 3, 4, 5, 6, 7, 8, 9, None])  # a run without a value is left out
        self.assertEqual(d["n"], 9)
        self.assertAlmostEqual(d["mean"], 5.0)
        self.assertAlmostEqual(d["sd"], math.sqrt(7.5))  # sum of squares 60 over n - 1 = 8
        self.assertEqual((d["q1"], d["median"], d["q3"], d["iqr"]), (3.0, 5.0, 7.0, 4.0))
        self.assertTrue(d["normal"])  # evenly spaced values pass Shapiro-Wilk

    def test_a_skewed_sample_is_not_normal(self):
        d = st.describe([1, 2, 3, 4, 100])
        self.assertLess(d["shapiro_p"], 0.05)
        self.assertFalse(d["normal"])


class SuccessRate(unittest.TestCase):
    def test_wilson_interval_by_the_formula(self):
        n, k, z = 100, 95, 1.959963984540054
        p = k / n
        centre = (p + z * z / (2 * n)) / (1 + z * z / n)
        half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
        r = st.success_rate(k, n)
        self.assertEqual(r["rate"], 0.95)
        self.assertAlmostEqual(r["low"], centre - half, places=9)
        self.assertAlmostEqual(r["high"], centre + half, places=9)


class EffectSize(unittest.TestCase):
    def test_a12_counts_wins_and_half_ties(self):
        self.assertEqual(st.a12([1, 2, 3], [4, 5, 6]), 0.0)
        self.assertEqual(st.a12([4, 5, 6], [1, 2, 3]), 1.0)
        # x = 1, 2, 2 against y = 2, 3: no win, two ties among six pairs.
        self.assertAlmostEqual(st.a12([1, 2, 2], [2, 3]), 1 / 6)


class Omnibus(unittest.TestCase):
    def test_anova_when_every_arm_is_normal(self):
        # Means 2, 5, 8: between-group mean square 54 / 2 = 27, within 6 / 6 = 1, so F = 27; for F(2, 6) the
        # tail is (1 + 2F/6)^(-3) = 10^-3.
        r = st.omnibus({"a": [1, 2, 3], "b": [4, 5, 6], "c": [7, 8, 9]})
        self.assertEqual(r["test"], "ANOVA")
        self.assertAlmostEqual(r["statistic"], 27.0)
        self.assertAlmostEqual(r["p"], 1e-3)

    def test_kruskal_wallis_when_an_arm_is_not_normal(self):
        # Rank sums 23, 40, 57 of N = 15: H = 12 / (15 * 16) * (23² + 40² + 57²) / 5 - 3 * 16 = 5.78, and for two
        # degrees of freedom the chi-square tail is exp(-H / 2).
        groups = {"a": [1, 2, 3, 4, 100], "b": [5, 6, 7, 8, 200], "c": [9, 10, 11, 12, 300]}
        r = st.omnibus(groups)
        self.assertEqual(r["test"], "Kruskal-Wallis")
        self.assertAlmostEqual(r["statistic"], 5.78)
        self.assertAlmostEqual(r["p"], math.exp(-5.78 / 2))
        self.assertFalse(r["significant"])

    def test_identical_values_get_no_test(self):
        self.assertIsNone(st.omnibus({"a": [3, 3, 3], "b": [3, 3]})["test"])


class Pairwise(unittest.TestCase):
    def test_mann_whitney_exact_p_and_bonferroni(self):
        # [1..4, 100] is not normal: Mann-Whitney U. Against [5..8, 200] one value of x exceeds four of y.
        pairs = st.pairwise({"a": [1, 2, 3, 4, 100], "b": [5, 6, 7, 8, 200], "c": [9, 10, 11, 12, 300]})
        self.assertEqual([(c["a"], c["b"]) for c in pairs], [("a", "b"), ("a", "c"), ("b", "c")])
        ab = pairs[0]
        self.assertEqual(ab["test"], "Mann-Whitney U")
        self.assertEqual(ab["statistic"], 4.0)
        self.assertAlmostEqual(ab["a12"], 4 / 25)
        self.assertEqual(ab["comparisons"], 3)
        self.assertAlmostEqual(ab["p_bonferroni"], min(1.0, 3 * ab["p"]))
        # Exact two-sided p for U = 4 with n = m = 5: 2 * P(U <= 4) = 2 * 12 / 252.
        self.assertAlmostEqual(ab["p"], 24 / 252)

    def test_student_t_when_both_arms_are_normal(self):
        # Means 2 and 5, pooled variance 1: t = -3 / sqrt(2/3) = -3.674, two-sided p for 4 degrees of freedom 0.0213.
        (c,) = st.pairwise({"x": [1, 2, 3], "y": [4, 5, 6]})
        self.assertEqual(c["test"], "t-test")
        self.assertAlmostEqual(c["statistic"], -3 / math.sqrt(2 / 3))
        self.assertAlmostEqual(c["p"], 0.02131, places=4)
        self.assertEqual(c["p_bonferroni"], c["p"])  # one comparison
        self.assertTrue(c["significant"])
        text = st.sentence("steps", c, {"x": "SBB", "y": "NEAT"}, lower_is_better=True)
        self.assertIn("SBB tends to lower values than NEAT", text)
        self.assertIn("significant at 0.05", text)
        self.assertIn("SBB is better", text)


class Paired(unittest.TestCase):
    def test_signed_rank_on_seeds_both_arms_ran(self):
        x = {1: 10, 2: 20, 3: 30, 4: 40, 5: 50, 6: 60, 7: 70}
        y = {1: 11, 2: 22, 3: 33, 4: 44, 5: 55, 6: 66, 7: 70, 8: 1000}  # seed 8 has no partner, seed 7 ties
        r = st.paired(x, y)
        self.assertEqual((r["n"], r["higher"], r["lower"], r["equal"]), (7, 6, 0, 1))
        self.assertAlmostEqual(r["mean_difference"], 21 / 7)
        # six positive differences, the tie dropped: W = 0 and the exact two-sided p = 2 / 2^6
        self.assertEqual(r["statistic"], 0.0)
        self.assertAlmostEqual(r["p"], 2 / 64)
        self.assertTrue(r["significant"])

    def test_ratio_of_means_with_a_bootstrap_interval(self):
        x = {k: 10.0 + (k % 3) for k in range(1, 21)}
        y = {k: 2.0 * v + (1.0 if k % 2 else -1.0) for k, v in x.items()}
        r = st.paired(x, y)
        mx, my = sum(x.values()) / 20, sum(y.values()) / 20
        self.assertAlmostEqual(r["ratio"], my / mx)
        self.assertLess(r["ratio_low"], r["ratio"])
        self.assertGreater(r["ratio_high"], r["ratio"])
        self.assertGreater(r["ratio_low"], 1.8)  # y is about twice x in every seed: a narrow interval around 2
        self.assertLess(r["ratio_high"], 2.2)
        self.assertEqual(st.paired(x, y), r)  # the same interval each time
        self.assertIsNone(st.paired({1: 0, 2: 0}, {1: 1, 2: 2})["ratio"])  # no ratio over a mean of 0

    def test_gain_contrast_tests_the_difference_of_the_gains_by_seed(self):
        a = {k: 10.0 + k for k in range(1, 9)}
        b = {k: v + 1.0 for k, v in a.items()}  # gains 1
        c = {k: 20.0 + k for k in range(1, 10)}  # seed 9 is not in a and b
        d = {k: v + 3.0 + (k == 4) for k, v in c.items()}  # gains 3 (4 on seed 4)
        r = st.gain_contrast(a, b, c, d)
        self.assertEqual((r["n"], r["higher"], r["lower"], r["equal"]), (8, 8, 0, 0))
        self.assertAlmostEqual(r["gain_first"], 1.0)
        self.assertAlmostEqual(r["gain_second"], 3.125)
        self.assertAlmostEqual(r["p"], 2 / 2 ** 8)  # eight positive differences: the exact two-sided p
        ma, mc = sum(a.values()) / 8, sum(c[k] for k in a) / 8
        self.assertAlmostEqual(r["ratio_first"], (ma + 1) / ma)
        self.assertAlmostEqual(r["ratio_second"], (mc + 3.125) / mc)
        self.assertAlmostEqual(r["ratio_of_ratios"], r["ratio_second"] / r["ratio_first"])
        self.assertLess(r["low"], r["ratio_of_ratios"])
        self.assertGreater(r["high"], r["ratio_of_ratios"])

    def test_gain_contrast_of_equal_relative_gains_is_a_quotient_of_one(self):
        a = {k: 5.0 + (k % 4) for k in range(1, 21)}
        c = {k: 3.0 * v + (k % 3) for k, v in a.items()}
        r = st.gain_contrast(a, {k: 1.5 * v for k, v in a.items()}, c, {k: 1.5 * v for k, v in c.items()})
        self.assertAlmostEqual(r["ratio_of_ratios"], 1.0)
        self.assertLess(r["low"], 1.0 + 1e-9)
        self.assertGreater(r["high"], 1.0 - 1e-9)
        self.assertEqual(r["higher"], 20)  # the larger base gains more in absolute terms, which the test sees
        self.assertLess(r["p"], 1e-5)
        same = st.gain_contrast(a, a, c, c)
        self.assertIsNone(same["test"])
        self.assertEqual(same["equal"], 20)

    def test_identical_arms_have_no_test(self):
        r = st.paired({1: 3, 2: 4}, {1: 3, 2: 4})
        self.assertIsNone(r["test"])
        self.assertEqual(r["equal"], 2)


class PerTestStart(unittest.TestCase):
    """study_analyze's per-start tables on a task whose own test table names its success otherwise (the truck's
    `docked`): the population shares come from the framework's population_test.csv alone."""

    def test_shares_from_population_tables(self):
        import csv
        import tempfile
        from neuroevo.analysis import study as sa
        with tempfile.TemporaryDirectory() as tmp:
            study = Path(tmp)
            rows = []
            for arm, solved_by in (("a", [[2, 0, 4], [1, 1, 3]]), ("b", [[0, 0, 1], [4, 2, 0]])):
                for run, counts in enumerate(solved_by):
                    d = study / arm / f"run-{run:03d}"
                    d.mkdir(parents=True)
                    with open(d / "champion_test.csv", "w", newline="") as f:
                        w = csv.writer(f)
                        w.writerow(["x", "y", "docked", "steps", "fitness"])
                        for k in range(3):
                            w.writerow([25 * k, 0, 1, 100, 0.9])
                    with open(d / "population_test.csv", "w", newline="") as f:
                        w = csv.writer(f)
                        w.writerow(["point", "counts", "solved_by"])
                        for k, by in enumerate(counts):
                            w.writerow([k, 0 if k == 1 else 1, by])  # start 1 does not count
                    rows.append({"arm": arm, "run": float(run), "test_population_size": 4.0})
            tables = sa.per_start_tables(study, rows, ["a", "b"])
            self.assertEqual(tables["champion"], {})  # no `solved` column: no champion shares
            self.assertEqual(list(tables["population"]["a"]), [3 / 8, 1 / 8, 7 / 8])
            self.assertEqual(sa.per_start_values(tables, "a", tables["population"]["a"]), [37.5, 87.5])
            result = sa.per_start_statistics(tables, {"a": "A", "b": "B"})
            self.assertEqual(result["population"]["starts"], 2)
            self.assertAlmostEqual(result["population"]["per_arm"]["b"]["mean"], 100 * (4 / 8 + 1 / 8) / 2)


class AgainstThePaper(unittest.TestCase):
    @staticmethod
    def result(measures):
        return {"arms": {"a": {"success": {"rate": 0.9, "low": 0.6, "high": 0.98}}},
                "measures": {m: {"per_arm": {"a": {"mean": 10.0, "mean_ci95": (8.0, 12.0)}}} for m in measures}}

    def test_a_key_that_is_a_measure_compares_with_that_measure(self):
        from neuroevo.analysis import study as sa
        # A study measuring a run field named `generalization` (the non-Markov pole's) compares the paper's figure
        # with it, not with the Acrobot's three test-set readings.
        c = sa.paper_comparisons({"a": {"generalization": 13.0, "success": 1.0}},
                                 self.result(["generalization", "test_champion_solved"]))
        self.assertEqual([(x["measure"], x["inside"]) for x in c], [("generalization", False), ("success", False)])

    def test_generalization_stands_for_the_test_set_readings(self):
        from neuroevo.analysis import study as sa
        c = sa.paper_comparisons({"a": {"generalization": 9.0}},
                                 self.result(["test_champion_solved", "test_population_mean_solved"]))
        self.assertEqual([(x["measure"], x["inside"]) for x in c],
                         [("test_champion_solved", True), ("test_population_mean_solved", True)])

    def test_a_figure_with_no_measure_is_bad_input(self):
        from neuroevo.analysis import study as sa
        with self.assertRaisesRegex(sa.BadInput, r"analysis.paper.a.steps: the study has no measure 'steps'"):
            sa.paper_comparisons({"a": {"steps": 80}}, self.result(["test_champion_solved"]))


class SettingsAgainstThePaper(unittest.TestCase):
    def test_settings_ranked_by_figures_inside_then_by_error(self):
        from neuroevo.analysis import study as sa
        m = "test_population_mean_solved"
        per_arm = {"lit0": (2.8, 2.0, 3.6), "lit1": (3.5, 2.4, 4.6), "new0": (5.6, 4.3, 6.9),
                   "new1": (9.1, 6.9, 11.3), "off0": (4.0, 3.0, 6.0)}
        result = {"measures": {m: {"per_arm": {a: {"mean": v[0], "mean_ci95": (v[1], v[2])}
                                               for a, v in per_arm.items()}}},
                  "paired": [{"a": "lit0", "b": "lit1", "measure": m, "ratio": 1.25, "ratio_low": 1.1,
                              "ratio_high": 1.4},
                             {"a": "new0", "b": "new1", "measure": m, "ratio": 1.6, "ratio_low": 1.4,
                              "ratio_high": 1.8},
                             {"a": "new0", "b": "new1", "measure": "other", "ratio": 9.0}]}
        analysis = {"settings_measure": m, "paper": {a: {"generalization": 4.92 if a.endswith("0") else 7.95}
                                                     for a in per_arm},
                    "settings": {"literal": ["lit0", "lit1"], "new": ["new0", "new1"], "one": ["off0"]}}
        sc = sa.setting_comparisons(analysis, result)
        self.assertEqual(sc["ranked"], ["new", "one", "literal"])  # 3 of 3 inside; 1 of 1; 0 of 3
        new = sc["settings"]["new"]
        self.assertEqual((new["inside"], new["figures"]), (3, 3))
        self.assertAlmostEqual(new["ratios"][0]["paper"], 7.95 / 4.92)
        self.assertAlmostEqual(new["mean_relative_error"], (abs(5.6 / 4.92 - 1) + abs(9.1 / 7.95 - 1)) / 2)
        self.assertEqual([r["inside"] for r in sc["settings"]["literal"]["arms"]], [False, False])
        self.assertFalse(sc["settings"]["literal"]["ratios"][0]["inside"])  # 1.62 is outside 1.1 - 1.4
        self.assertEqual(sa.setting_comparisons({}, result), {})


class TestStartMaps(unittest.TestCase):
    def test_location_means_average_the_counted_starts_at_each_place(self):
        # Two headings at (25, 0), one at (50, 0); the third start at (25, 0) does not count.
        xs, ys = [25, 25, 25, 50], [0, 0, 0, 0]
        rate, counted = [1.0, 0.5, 0.0, 0.25], [True, True, False, True]
        self.assertEqual(sorted(tb.location_means(xs, ys, rate, counted)), [(25, 0, 0.75), (50, 0, 0.25)])


if __name__ == "__main__":
    unittest.main()


class TrainingPoints(unittest.TestCase):
    """study_analyze's training-point figures: the final spread per arm from generations.csv, and the θ1 map from
    training_points.csv, on two hand-made runs."""

    def test_final_spread_and_the_map(self):
        import tempfile
        from neuroevo.analysis import study as sa
        with tempfile.TemporaryDirectory() as tmp:
            study = Path(tmp)
            rows = []
            for run, (distinct, cover) in enumerate(((23, 0.2), (60, 0.8))):
                d = study / "a" / f"run-{run:03d}"
                d.mkdir(parents=True)
                (d / "generations.csv").write_text(
                    "generation,best_fitness,points_distinct,points_test_coverage,wall_seconds\n"
                    f"1,0.1,120,1.0,0.1\n2,0.2,{distinct},{cover},0.2\n")
                (d / "training_points.csv").write_text(
                    "generation,point,v0\n" + "".join(f"1,{k},{k * 0.5}\n" for k in range(4)) +
                    "".join(f"2,{k},1.0\n" for k in range(4)))
                rows.append({"arm": "a", "run": float(run)})
            figures = study / "figures"
            figures.mkdir()
            made = []
            from neuroevo.analysis import figures as fg
            curves = sa.training_curves(study, rows, {"a": "A"})
            final = sa.training_spread(curves)
            fg.training_spread(curves, {"a": "A"}, figures, made)
            self.assertEqual(final["a"]["points_distinct"]["median"], 41.5)
            self.assertAlmostEqual(final["a"]["points_test_coverage"]["mean"], 0.5)
            self.assertNotIn("points_theta1_sd", final["a"])
            fg.training_points_map(study, rows, {"a": "A"}, figures, made)
            self.assertEqual(made, ["training_spread", "training_points"])
            self.assertTrue((figures / "training_points.png").exists())


class LearningCurves(unittest.TestCase):
    """The learning curves come from the runs' generations.csv; a study analysed from its runs.csv alone, its run
    folders gone, draws none rather than empty axes."""

    def test_drawn_only_from_runs_that_kept_their_generations(self):
        import tempfile
        from neuroevo.analysis import figures as fg
        with tempfile.TemporaryDirectory() as tmp:
            study = Path(tmp)
            figures = study / "figures"
            figures.mkdir()
            rows = [{"arm": "a", "run": 0.0}, {"arm": "a", "run": 1.0}]
            made = []
            fg.learning_curves(study, {}, rows, {"a": "A"}, figures, made)
            self.assertEqual(made, [])
            self.assertFalse((figures / "learning_curves.png").exists())
            d = study / "a" / "run-001"
            d.mkdir(parents=True)
            (d / "generations.csv").write_text("generation,best_fitness,mean_fitness,wall_seconds\n"
                                               "1,0.25,0.125,0.1\n2,0.5,0.25,0.2\n")
            fg.learning_curves(study, {}, rows, {"a": "A"}, figures, made)
            self.assertEqual(made, ["learning_curves"])
            self.assertTrue((figures / "learning_curves.png").exists())


class RunPictures(unittest.TestCase):
    """neuroevo.analysis.run: the generic pictures of a run folder and the ones its task declares in pictures.json,
    each drawn by the script the task names."""

    def test_declared_pictures_are_drawn_by_their_scripts(self):
        import json
        import tempfile
        from neuroevo.analysis import run as rn
        with tempfile.TemporaryDirectory() as tmp:
            d = Path(tmp)
            (d / "generations.csv").write_text("generation,best_fitness,mean_fitness,champion_fitness,wall_seconds\n"
                                               "1,0.5,0.25,0.5,0.1\n2,0.75,0.5,0.75,0.2\n")
            (d / "champion_test.csv").write_text("x,y,counts,solved,steps,fitness\n0,0,1,1,5,0.9\n1,0,0,0,9,0.1\n")
            (d / "config.yaml").write_text("task:\n  name: mine\n  size: 3\n")
            script = d / "my_pictures.py"
            script.write_text("def draw(run, out, task):\n    out.write_text(f\"{task['name']} {task['size']}\")\n")
            (d / "pictures.json").write_text(json.dumps([{"file": "mine.png", "script": str(script)}]))
            made = rn.draw(d)
            self.assertEqual([p.name for p in made], ["fitness.png", "test_set.png", "mine.png"])
            self.assertEqual((d / "mine.png").read_text(), "mine 3")  # the script got the task's config section
            (d / "pictures.json").write_text(json.dumps([{"file": "x.png", "script": str(d / "gone.py")}]))
            self.assertEqual(rn.main(["run", str(d)]), 2)
