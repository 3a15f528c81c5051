#!/usr/bin/python3
"""How fast can the Acrobot swing up at all? An open-loop reference for the swing-up's decision counts.

Searches bang-bang torque sequences from the hanging start (τ = ±1, switching sign after each of `--segments`
segment lengths) with the cross-entropy method, and reports the earliest decision at which one reaches the capture
region. This is a plan for one start, not a policy: it says how far the evolved controllers (79-80 decisions under
the printed capture rule, docs/results.md) are from what the dynamics allow, as Boone's A* (82) does in the paper.

The search runs its own vectorised copy of the dynamics (docs/design.md §3: Table 1 with lc = 0.5, RK4 with
dt = 0.05 s, 4 steps per decision, θ1 wrapped to [0, 2π) and θ2 to [−π, π)), which agrees with the task's to
rounding. The sequence it finds is then played by `neuroevo simulate` on the task itself, and only the decision the
task reports counts.

    scripts/open_loop_swingup.py --rule any --out results/open_loop_any.txt
    scripts/open_loop_swingup.py --rule all --out results/open_loop_all.txt
"""
import argparse
import csv
import io
import math
import pathlib
import subprocess
import sys

import numpy as np

HANGING = 3 * math.pi / 2
UP = math.pi / 2


class Acrobot:
    """The swing-up's dynamics and capture test (docs/design.md §3), over columns of states."""

    def __init__(self, rule, position_tolerance=0.3, velocity_tolerance=0.3, velocity_limit=2.0):
        m1 = m2 = 1.0
        l1, lc1, lc2, i1, i2, g = 1.0, 0.5, 0.5, 1.0, 1.0, 9.8
        self.d1_const = m1 * lc1 ** 2 + m2 * (l1 ** 2 + lc2 ** 2) + i1 + i2
        self.d1_cos = 2 * m2 * l1 * lc2
        self.d2_const = m2 * lc2 ** 2 + i2
        self.d2_cos = m2 * l1 * lc2
        self.h = m2 * l1 * lc2
        self.g1 = (m1 * lc1 + m2 * l1) * g
        self.g2 = m2 * lc2 * g
        self.a2_den = m2 * lc2 ** 2 + i2
        self.rule = rule
        self.position_tolerance = position_tolerance
        self.velocity_tolerance = velocity_tolerance
        self.velocity_limit = velocity_limit

    def derivatives(self, s, tau):
        th1, th2, w1, w2 = s
        c1, s1, c2, s2 = np.cos(th1), np.sin(th1), np.cos(th2), np.sin(th2)
        c12 = c1 * c2 - s1 * s2
        d1 = self.d1_const + self.d1_cos * c2
        d2 = self.d2_const + self.d2_cos * c2
        phi2 = self.g2 * c12
        hs2 = self.h * s2
        phi1 = -(hs2 * w2 * w2) - 2.0 * hs2 * w2 * w1 + self.g1 * c1 + phi2
        a2 = (tau + d2 / d1 * phi1 - hs2 * w1 * w1 - phi2) / (self.a2_den - d2 * d2 / d1)
        a1 = -(d2 * a2 + phi1) / d1
        return np.array([w1, w2, a1, a2])

    def decide(self, s, tau, dt=0.05, substeps=4):
        for _ in range(substeps):
            k1 = self.derivatives(s, tau)
            k2 = self.derivatives(s + dt / 2 * k1, tau)
            k3 = self.derivatives(s + dt / 2 * k2, tau)
            k4 = self.derivatives(s + dt * k3, tau)
            s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        s = s.copy()
        s[0] = np.mod(s[0], 2 * math.pi)
        s[1] = np.mod(s[1] + math.pi, 2 * math.pi) - math.pi
        return s

    @staticmethod
    def off(angle, target):
        return np.abs(np.mod(angle - target + math.pi, 2 * math.pi) - math.pi)

    def judge(self, s):
        """(in the capture region, a shaped closeness to it) for each column."""
        th1, th2, w1, w2 = s
        miss = self.off(th1, UP) + self.off(th1 + th2, UP)
        window = (self.off(th1, UP) <= self.position_tolerance) & (self.off(th1 + th2, UP) <= self.position_tolerance)
        v1, v2 = np.abs(w1), np.abs(w2)
        too_fast = (v1 > self.velocity_limit) | (v2 > self.velocity_limit)
        small = (v1 < self.velocity_tolerance) | (v2 < self.velocity_tolerance)
        if self.rule == "all":
            small = (v1 < self.velocity_tolerance) & (v2 < self.velocity_tolerance)
        fp = np.where(window, 1.0, (np.sin(th1) + np.sin(th1 + th2) + 2) / 4)  # Eq. 2
        partial = (2 * self.velocity_limit - v1 - v2) / (2 * self.velocity_limit)
        fv = np.where(~window | too_fast, 0.0, np.where(small, 1.0, partial))  # Eq. 3
        return window & ~too_fast & small, fp + fv - 0.2 * miss


def sequences(lengths, first, horizon):
    """Bang-bang torque sequences: segment k of lengths[:, k] decisions, signs alternating from `first`."""
    n = lengths.shape[0]
    actions = np.empty((n, horizon))
    for row in range(n):
        t, sign = 0, first[row]
        for length in lengths[row]:
            actions[row, t:t + length] = sign
            t += length
            sign = -sign
            if t >= horizon:
                break
        actions[row, t:] = sign
    return actions


def play(model, actions):
    """Earliest capture decision (0: none within the horizon) and the best shaped closeness of each sequence."""
    n, horizon = actions.shape
    s = np.tile(np.array([[HANGING], [0.0], [0.0], [0.0]]), (1, n))
    first = np.zeros(n, dtype=int)
    best = np.full(n, -np.inf)
    for t in range(horizon):
        s = model.decide(s, actions[:, t])
        captured, closeness = model.judge(s)
        first[captured & (first == 0)] = t + 1
        best = np.maximum(best, closeness)
    return first, best


def search(model, horizon, segments, samples, iterations, elite, rng):
    """Cross-entropy search over segment lengths; returns (decision, actions) of the earliest capture, or None."""
    mean = np.full(segments, 6.0)
    spread = np.full(segments, 2.0)
    found = None
    for _ in range(iterations):
        lengths = np.clip(np.round(mean + spread * rng.standard_normal((samples, segments))), 1, 25).astype(int)
        first = rng.choice([-1.0, 1.0], size=samples)
        actions = sequences(lengths, first, horizon)
        captured, closeness = play(model, actions)
        hit = np.flatnonzero(captured)
        if hit.size:
            k = hit[np.argmin(captured[hit])]
            if found is None or captured[k] < found[0]:
                found = (int(captured[k]), actions[k, :captured[k]].astype(int))
        order = np.argsort(-closeness)[:elite]
        mean = lengths[order].mean(axis=0)
        spread = np.maximum(lengths[order].std(axis=0), 0.6)
    return found


def simulate(executable, rule, actions):
    """The decision at which the task itself (neuroevo simulate) reports the capture region, or None."""
    text = "\n".join(str(a) for a in actions) + "\n"
    out = subprocess.run([executable, "simulate", "--task", "acrobot_swingup", "--set", f"velocity_rule={rule}",
                          "--start", repr(HANGING), "--actions", "-"], input=text, capture_output=True, text=True,
                         check=True).stdout
    for row in csv.DictReader(io.StringIO(out)):
        if row["in_capture_region"] == "1":
            return int(row["step"])
    return None


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rule", choices=["any", "all"], default="any",
                    help="capture rule: any (Eq. 3 as printed, one small velocity) or all (both)")
    ap.add_argument("--horizon", type=int, default=82, help="decisions searched (default: Boone's A*, 82)")
    ap.add_argument("--segments", type=int, default=14, help="bang-bang segments (default 14)")
    ap.add_argument("--samples", type=int, default=3000, help="sequences per iteration (default 3000)")
    ap.add_argument("--iterations", type=int, default=60, help="iterations per restart (default 60)")
    ap.add_argument("--restarts", type=int, default=4, help="independent searches (default 4)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--neuroevo", default=None, help="the neuroevo executable (default: build/bin/neuroevo)")
    ap.add_argument("--out", type=pathlib.Path, default=None, help="write the best sequence here, one action a line")
    args = ap.parse_args(argv)
    executable = args.neuroevo or str(pathlib.Path(__file__).resolve().parent.parent / "build" / "bin" / "neuroevo")
    model = Acrobot(args.rule)
    rng = np.random.default_rng(args.seed)
    best = None
    for restart in range(args.restarts):
        found = search(model, args.horizon, args.segments, args.samples, args.iterations, args.samples // 20, rng)
        print(f"restart {restart + 1}: " + (f"capture at decision {found[0]}" if found else "no capture"), flush=True)
        if found and (best is None or found[0] < best[0]):
            best = found
    if best is None:
        print(f"no bang-bang sequence reached the capture region within {args.horizon} decisions")
        return 1
    confirmed = simulate(executable, args.rule, best[1])
    print(f"best: capture at decision {best[0]} (velocity_rule: {args.rule}); neuroevo simulate: "
          + (f"capture at decision {confirmed}" if confirmed else "no capture"))
    print("actions: " + " ".join(str(a) for a in best[1]))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text("\n".join(str(a) for a in best[1]) + "\n")
        print(f"written to {args.out}")
    return 0 if confirmed == best[0] else 1


if __name__ == "__main__":
    sys.exit(main())
