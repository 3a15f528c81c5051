"""The statistics of a study, as the paper uses them (Doucette et al., GECCO 2012, section 4), on scipy.stats.

Per arm: n, mean, sd, median, IQR, Shapiro-Wilk. Omnibus: one-way ANOVA when every arm passes Shapiro-Wilk and
Levene's test finds the variances equal, else Kruskal-Wallis. Pairwise: Student's t-test when both arms pass
Shapiro-Wilk (Welch's when Levene rejects equal variances), else the Mann-Whitney U test; p-values Bonferroni-
corrected over the pairs; effect size Vargha-Delaney A12 = P(X > Y) + P(X = Y) / 2. Success rates with Wilson 95 %
intervals (scipy.stats.binomtest).
"""

from __future__ import annotations

import itertools
import math
import warnings

import numpy as np
from scipy import stats

ALPHA = 0.05


def _clean(values):
    a = np.asarray([v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))], dtype=float)
    return a


def describe(values) -> dict:
    """n, mean, sd (ddof 1), median, q1, q3, iqr, min, max, Shapiro-Wilk W and p (None below n = 3 or constant)."""
    a = _clean(values)
    d = {"n": int(a.size)}
    if a.size == 0:
        return d | {k: None for k in ("mean", "sd", "median", "q1", "q3", "iqr", "min", "max", "shapiro_w", "shapiro_p",
                                      "normal")}
    q1, med, q3 = (float(x) for x in np.percentile(a, [25, 50, 75]))
    d |= {"mean": float(a.mean()), "sd": float(a.std(ddof=1)) if a.size > 1 else None, "median": med, "q1": q1,
          "q3": q3, "iqr": q3 - q1, "min": float(a.min()), "max": float(a.max())}
    if a.size >= 3 and np.ptp(a) > 0:
        w, p = stats.shapiro(a)
        p = min(1.0, max(0.0, float(p)))  # scipy's n = 3 formula can return a tiny negative p with tied values
        d |= {"shapiro_w": float(w), "shapiro_p": p, "normal": bool(p > ALPHA)}
    else:
        d |= {"shapiro_w": None, "shapiro_p": None, "normal": False}
    return d


def success_rate(successes: int, n: int) -> dict:
    """The share of successful runs with its Wilson score 95 % interval."""
    if n == 0:
        return {"successes": 0, "n": 0, "rate": None, "low": None, "high": None}
    ci = stats.binomtest(successes, n).proportion_ci(confidence_level=0.95, method="wilson")
    return {"successes": int(successes), "n": int(n), "rate": successes / n, "low": float(ci.low),
            "high": float(ci.high)}


def a12(x, y) -> float:
    """Vargha-Delaney A12: the probability that a value of x exceeds one of y, ties counting half (U / (n m))."""
    x, y = _clean(x), _clean(y)
    u = stats.mannwhitneyu(x, y, alternative="two-sided").statistic
    return float(u) / (x.size * y.size)


def mean_ci(values) -> tuple:
    """The mean's 95 % t-interval (None below two values)."""
    a = _clean(values)
    if a.size < 2:
        return (None, None)
    if np.ptp(a) == 0:
        return (float(a[0]), float(a[0]))
    low, high = stats.t.interval(0.95, a.size - 1, loc=a.mean(), scale=stats.sem(a))
    return (float(low), float(high))


def _normal(a) -> bool:
    return a.size >= 3 and np.ptp(a) > 0 and stats.shapiro(a).pvalue > ALPHA


def omnibus(groups: dict) -> dict:
    """ANOVA when every group is normal and Levene's test accepts equal variances, else Kruskal-Wallis."""
    arrays = {k: _clean(v) for k, v in groups.items()}
    arrays = {k: a for k, a in arrays.items() if a.size > 0}
    if len(arrays) < 2:
        return {"test": None, "reason": "fewer than two arms with values"}
    values = list(arrays.values())
    if np.ptp(np.concatenate(values)) == 0:
        return {"test": None, "reason": "every value is the same"}
    all_normal = all(_normal(a) for a in values)
    levene_p = None
    if all(a.size >= 2 for a in values):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            levene_p = float(stats.levene(*values).pvalue)
    if all_normal and levene_p is not None and levene_p > ALPHA:
        r = stats.f_oneway(*values)
        return {"test": "ANOVA", "statistic": float(r.statistic), "p": float(r.pvalue), "levene_p": levene_p,
                "significant": bool(r.pvalue < ALPHA)}
    r = stats.kruskal(*values)
    return {"test": "Kruskal-Wallis", "statistic": float(r.statistic), "p": float(r.pvalue), "levene_p": levene_p,
            "all_normal": all_normal, "significant": bool(r.pvalue < ALPHA)}


def pairwise(groups: dict) -> list[dict]:
    """Every pair of groups: t-test (both normal) or Mann-Whitney U, Bonferroni-corrected, with A12."""
    arrays = {k: _clean(v) for k, v in groups.items()}
    names = [k for k, a in arrays.items() if a.size > 0]
    pairs = list(itertools.combinations(names, 2))
    out = []
    for a, b in pairs:
        x, y = arrays[a], arrays[b]
        entry = {"a": a, "b": b, "n_a": int(x.size), "n_b": int(y.size), "comparisons": len(pairs)}
        if np.ptp(np.concatenate([x, y])) == 0:
            out.append(entry | {"test": None, "p": None, "p_bonferroni": None, "a12": 0.5, "significant": False,
                                "reason": "every value is the same"})
            continue
        if _normal(x) and _normal(y):
            equal_var = stats.levene(x, y).pvalue > ALPHA
            r = stats.ttest_ind(x, y, equal_var=equal_var)
            test = "t-test" if equal_var else "Welch t-test"
        else:
            r = stats.mannwhitneyu(x, y, alternative="two-sided")
            test = "Mann-Whitney U"
        p = float(r.pvalue)
        corrected = min(1.0, p * len(pairs))
        out.append(entry | {"test": test, "statistic": float(r.statistic), "p": p, "p_bonferroni": corrected,
                            "a12": a12(x, y), "significant": bool(corrected < ALPHA)})
    return out


def ratio_of_means(x: list, y: list) -> dict:
    """mean(y) / mean(x) of paired samples (the paper's "×1.62" of a second level over its first), with a 95 %
    bootstrap interval over the pairs (scipy.stats.bootstrap, paired, BCa; percentile where BCa cannot be had; a
    fixed generator, so the report is the same each time). None where x's mean is 0 or fewer than 3 pairs."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.size == 0 or x.mean() == 0:
        return {"ratio": None, "ratio_low": None, "ratio_high": None}
    ratio = float(y.mean() / x.mean())
    if x.size < 3 or not (np.any(x != x[0]) or np.any(y != y[0])):
        return {"ratio": ratio, "ratio_low": None, "ratio_high": None}

    def of_means(a, b, axis=-1):
        ma = np.mean(a, axis=axis)
        return np.mean(b, axis=axis) / np.where(ma == 0, np.nan, ma)

    low, high = paired_interval((x, y), of_means)
    return {"ratio": ratio, "ratio_low": low, "ratio_high": high}


def paired_interval(samples: tuple, statistic) -> tuple:
    """A 95 % bootstrap interval of a vectorized statistic of paired samples (scipy.stats.bootstrap, BCa; percentile
    where BCa gives no finite interval; a fixed generator, so a report is the same each time). (None, None) if
    neither gives one."""
    for method in ("BCa", "percentile"):
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = stats.bootstrap(samples, statistic, paired=True, vectorized=True, n_resamples=9999,
                                confidence_level=0.95, method=method, random_state=np.random.default_rng(12345))
        low, high = float(r.confidence_interval.low), float(r.confidence_interval.high)
        if math.isfinite(low) and math.isfinite(high):
            return low, high
    return None, None


def paired(x: dict, y: dict) -> dict:
    """Two arms run on the same seeds (x and y map seed to value): the Wilcoxon signed-rank test on the per-seed
    differences y - x (seeds with no difference dropped first, so scipy's exact distribution applies to small
    samples), with the counts of seeds where y is higher, lower and equal, the mean difference and the ratio of the
    means with its bootstrap interval (ratio_of_means). Seeds found in only one arm are left out."""
    seeds = sorted(k for k in x if k in y and x[k] is not None and y[k] is not None)
    d = np.asarray([float(y[k]) - float(x[k]) for k in seeds], dtype=float)
    out = {"n": int(d.size), "higher": int((d > 0).sum()), "lower": int((d < 0).sum()), "equal": int((d == 0).sum()),
           "mean_difference": float(d.mean()) if d.size else None}
    out |= ratio_of_means([float(x[k]) for k in seeds], [float(y[k]) for k in seeds])
    if not np.any(d != 0):
        return out | {"test": None, "p": None, "significant": False, "reason": "no seed differs"}
    r = stats.wilcoxon(d[d != 0])
    return out | {"test": "Wilcoxon signed-rank", "statistic": float(r.statistic), "p": float(r.pvalue),
                  "significant": bool(r.pvalue < ALPHA)}


def gain_contrast(a: dict, b: dict, c: dict, d: dict) -> dict:
    """Whether one arm's gain over its base differs from another's, seed by seed (a, b, c, d map seed to value; the
    gains are b - a and d - c on the seeds all four ran, as a second level over its first under two settings): the
    Wilcoxon signed-rank test on the per-seed differences (d - c) - (b - a), the counts of seeds where d - c is
    higher, lower and equal, both mean gains, both ratios of means and their quotient (d/c) / (b/a) with a 95 %
    bootstrap interval over the seeds (paired, BCa, else percentile; a fixed generator)."""
    seeds = sorted(k for k in set(a) & set(b) & set(c) & set(d) if None not in (a[k], b[k], c[k], d[k]))
    v = [np.asarray([float(m[k]) for k in seeds], dtype=float) for m in (a, b, c, d)]
    g1, g2 = v[1] - v[0], v[3] - v[2]
    diff = g2 - g1
    n = len(seeds)
    out = {"n": n, "higher": int((diff > 0).sum()), "lower": int((diff < 0).sum()), "equal": int((diff == 0).sum()),
           "gain_first": float(g1.mean()) if n else None, "gain_second": float(g2.mean()) if n else None,
           "ratio_first": None, "ratio_second": None, "ratio_of_ratios": None, "low": None, "high": None}
    if n and v[0].mean() != 0 and v[2].mean() != 0 and v[1].mean() != 0:
        out["ratio_first"] = float(v[1].mean() / v[0].mean())
        out["ratio_second"] = float(v[3].mean() / v[2].mean())
        out["ratio_of_ratios"] = out["ratio_second"] / out["ratio_first"]
        if n >= 3:
            def quotient(w, x, y, z, axis=-1):
                mw, mx, my = (np.mean(t, axis=axis) for t in (w, x, y))
                return (np.mean(z, axis=axis) / my) / (mx / mw)

            out["low"], out["high"] = paired_interval(tuple(v), quotient)
    if not np.any(diff != 0):
        return out | {"test": None, "p": None, "significant": False, "reason": "no seed differs"}
    r = stats.wilcoxon(diff[diff != 0])
    return out | {"test": "Wilcoxon signed-rank", "statistic": float(r.statistic), "p": float(r.pvalue),
                  "significant": bool(r.pvalue < ALPHA)}


def sentence(measure: str, c: dict, labels: dict, lower_is_better: bool) -> str:
    """What one comparison says, in words."""
    a, b = labels.get(c["a"], c["a"]), labels.get(c["b"], c["b"])
    if c["test"] is None:
        return f"{measure}: {a} and {b} do not differ ({c.get('reason', 'no test')})."
    higher = c["a12"] > 0.5
    better = a if higher != lower_is_better else b
    direction = (f"{a} tends to {'higher' if higher else 'lower'} values than {b} (A12 = {c['a12']:.2f})"
                 if c["a12"] != 0.5 else f"neither {a} nor {b} tends to higher values (A12 = 0.50)")
    verdict = (f"significant at 0.05 ({c['test']}, Bonferroni-corrected p = {c['p_bonferroni']:.3g} over "
               f"{c['comparisons']} comparison{'s' if c['comparisons'] != 1 else ''}): {better} is better"
               if c["significant"] else
               f"not significant at 0.05 ({c['test']}, Bonferroni-corrected p = {c['p_bonferroni']:.3g} over "
               f"{c['comparisons']} comparison{'s' if c['comparisons'] != 1 else ''})")
    return f"{measure}: {direction}; {verdict}."
