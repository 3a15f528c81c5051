"""The Acrobot's picture (Task::pictures): trajectory.png, the champion's episode from the hanging start (θ1, the
second link's angle, F_p, G so far and the torque by decision). Called by neuroevo.analysis.run with
draw(run_dir, out, task)."""
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from neuroevo.analysis.tables import read_numbers as read_csv  # noqa: E402  (run.draw puts the package on the path)


def draw(run, out, task):
    rows = read_csv(run / "champion_trajectory.csv")
    steps = [r["step"] for r in rows]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    a1.plot(steps, [r["theta1"] for r in rows], label="θ1")
    a1.plot(steps, [(r["theta1"] + r["theta2"]) % (2 * math.pi) for r in rows], label="θ1+θ2 (wrapped)")
    a1.axhline(math.pi / 2, color="grey", lw=0.8, ls="--", label="upright")
    a1.set_ylabel("angle (rad)")
    a1.legend(loc="upper right")
    a2.plot(steps, [r["Fp"] for r in rows], label="F_p")
    a2.plot(steps, [r["G"] for r in rows], label="G so far")
    a2.step(steps, [r["action"] for r in rows], where="post", label="torque", alpha=0.5)
    a2.set_xlabel("decision")
    a2.legend(loc="upper left")
    done = rows and rows[-1]["in_capture_region"] == 1
    a1.set_title(f"champion from the hanging start: {'capture region at step ' + str(int(steps[-1])) if done else 'not captured'}")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
