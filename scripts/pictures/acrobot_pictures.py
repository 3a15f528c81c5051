"""The Acrobot's picture (Task::pictures): trajectory.png, the champion's episode from the hanging start (θ1, the
second link's angle, F_p, G so far and the torque by decision; for a policy tree also the host that decides each
decision at every level below its root, the trajectory's level<l>_host columns, named as in champion.dot, h<l>_<index>).
Called by neuroevo.analysis.run with draw(run_dir, out, task)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from neuroevo.analysis.tables import read_numbers as read_csv  # noqa: E402  (run.draw puts the package on the path)


def draw(run, out, task):
    draw_trajectory(read_csv(run / "champion_trajectory.csv"), out, "champion from the hanging start")


def draw_trajectory(rows, out, title):
    """One episode's picture from its trajectory rows (champion_trajectory.csv, or `neuroevo evaluate --trajectory`)."""
    steps = [r["step"] for r in rows]
    levels = sorted((c for c in (rows[0] if rows else {}) if c.startswith("level") and c.endswith("_host")),
                    reverse=True)
    if levels:
        fig, (a1, a2, a3) = plt.subplots(3, 1, figsize=(7, 8), sharex=True, gridspec_kw={"height_ratios": [3, 3, 2]})
    else:
        fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(steps, [r["theta1"] for r in rows], label="θ1")
    a1.plot(steps, [(r["theta1"] + r["theta2"]) % (2 * math.pi) for r in rows], label="θ1+θ2 (wrapped)")
    a1.axhline(math.pi / 2, color="grey", lw=0.8, ls="--", label="upright")
    a1.set_ylabel("angle (rad)")
    a1.legend(loc="upper right")
    a2.plot(steps, [r["Fp"] for r in rows], label="F_p")
    a2.plot(steps, [r["G"] for r in rows], label="G so far")
    a2.step(steps, [r["action"] for r in rows], where="post", label="torque", alpha=0.5)
    a2.legend(loc="upper left")
    if levels:
        # One row per level; each decision's marker is coloured by the host that took it and labelled at its first use.
        colours = plt.get_cmap("tab10")
        for y, column in enumerate(levels):
            level = column[len("level"):-len("_host")]
            hosts = [int(r[column]) for r in rows]
            order = list(dict.fromkeys(hosts))
            for n, host in enumerate(order):
                xs = [s for s, h in zip(steps, hosts) if h == host]
                a3.scatter(xs, [y] * len(xs), s=12, marker="s", color=colours(n % 10),
                           label=f"h{level}_{host}: {len(xs)} decisions")
        a3.set_yticks(range(len(levels)), [f"level {c[len('level'):-len('_host')]}" for c in levels])
        a3.set_ylim(-0.5, len(levels) - 0.5)
        a3.set_ylabel("deciding host")
        a3.legend(loc="upper left", fontsize="small", ncol=2)
        a3.set_xlabel("decision")
    else:
        a2.set_xlabel("decision")
    done = rows and rows[-1]["in_capture_region"] == 1
    a1.set_title(f"{title}: {'capture region at step ' + str(int(steps[-1])) if done else 'not captured'}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
