#!/usr/bin/env python3
"""How one generation of a run over MPI ranks scales, from figures measured on one machine.

    benchmarks/mpi_model.py results/bench/mpi/measures.json     (written by benchmarks/mpi_scaling.sh)

Input (per generation of a paper-length SBB level, measured at 1 process x 1 thread and at 2 ranks x 1 thread):
the generation time at one thread, rank 0's time on its own share of the episodes, its time encoding and sending
the work, the bytes of candidates, points and outcomes, the pieces of work and the episodes.

Model of a generation at K ranks (one thread each, of the measured machine's speed), as the design stands:
  T(K) = S + enc + alpha (K - 1) + (Bc + Bp) / beta + ceil(P / K) (E / P + dec) + alpha + Bo / K / beta
  S     the serial part on rank 0 (breeding, bookkeeping): T(1) - E
  E     every episode of the generation at one thread: twice rank 0's own share at 2 ranks
  enc   encoding the new candidates (JSON -> MessagePack) on rank 0, measured; dec the same per piece on a rank
  P     pieces of work (a policy on at most batch_width points); a rank works through ceil(P/K) of them
  alpha, beta  a cluster network: 2 us per message, 12.5 GB/s (100 Gb/s InfiniBand); rank 0 sends K-1 messages
A task 100x more expensive per episode multiplies E by 100 and nothing else. The "changed design" rows assume what
docs/performance.md proposes at scale: policies in a binary form 10x cheaper to encode and decode than JSON, and
pieces only as wide as it takes to give every rank work (down to one episode; narrower lockstep batches cost more
per episode, lane_penalty).
"""
import json
import math
import sys

ALPHA = 2e-6  # seconds per message
BETA = 12.5e9  # bytes per second


# Cost of an episode in a lockstep batch of `lanes` lanes against one of 64 (docs/performance.md, Kernels: physics
# 769 / 199 / 101 / 99 / 95 ns per decision at 1 / 4 / 8 / 16 / 64 lanes; programs gain less, so 5x at one lane).
def lane_penalty(lanes):
    for limit, factor in ((1, 5.0), (2, 3.0), (4, 2.0), (8, 1.1)):
        if lanes <= limit:
            return factor
    return 1.0


def generation_seconds(m, ranks, episode_factor=1.0, changed=False):
    t1 = m["gen_ms_1x1"] / 1000
    episodes_s = 2 * m["local_ms"] / 1000  # rank 0 had about half the pieces at 2 ranks
    serial = max(t1 - episodes_s, 0.0)
    episodes_s *= episode_factor
    enc = m["send_ms"] / 1000 * (0.1 if changed else 1.0)
    pieces = m["pieces"]
    if changed:  # pieces as narrow as it takes to give every rank work, never wider than 64 lanes
        lanes = min(64, max(1, int(m["episodes"] // ranks)))
        pieces = max(pieces, math.ceil(m["episodes"] / lanes))
        episodes_s *= lane_penalty(lanes)
    if ranks == 1:
        return serial + episodes_s
    dec_per_piece = enc / pieces  # decoding costs what encoding does, spread over the pieces
    per_rank = math.ceil(pieces / ranks)
    send = ALPHA * (ranks - 1) + (m["candidate_bytes"] + m["point_bytes"]) / BETA
    back = ALPHA + m["outcome_bytes"] / BETA
    return serial + enc + send + per_rank * (episodes_s / pieces + dec_per_piece) + back


def main():
    m = json.load(open(sys.argv[1]))
    t1 = m["gen_ms_1x1"] / 1000
    print(f"Measured per generation: {t1 * 1000:.1f} ms at 1 thread, of which episodes "
          f"{2 * m['local_ms']:.1f} ms; rank 0 encodes and sends {m['candidate_bytes'] / 1000:.1f} kB of candidates "
          f"in {m['send_ms']:.2f} ms; {m['pieces']:.0f} pieces, {m['episodes']:.0f} episodes; "
          f"at 2 ranks x 1 thread {m['gen_ms_2x1']:.1f} ms (1 process x 2 threads {m['gen_ms_1x2']:.1f} ms).")
    print()
    print("| task | design | K = 1 | K = 2 | K = 64 | K = 1 024 | speed-up at 64 (over 1 thread) | at 1 024 |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for task, factor in (("Acrobot (measured)", 1.0), ("100x per episode", 100.0)):
        base = generation_seconds(m, 1, factor)
        for design, changed in (("as built", False), ("changed", True)):
            t = {k: generation_seconds(m, k, factor, changed) for k in (1, 2, 64, 1024)}
            print(f"| {task} | {design} | " + " | ".join(f"{t[k] * 1000:.1f} ms" for k in (1, 2, 64, 1024)) +
                  f" | {base / t[64]:.1f} | {base / t[1024]:.1f} |")


if __name__ == "__main__":
    main()
