#!/usr/bin/python3
"""Pictures of one run folder (neuroevo.analysis.run): fitness.png, test_set.png (every task with a test set) and the
pictures the task declares in pictures.json (the Acrobot's trajectory.png, the truck's truck_path.png, pinball's
pinball_path.png: each drawn by the script the task names).
Usage: scripts/plot_run.py RUN_DIR"""
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
for candidate in (here.parent / "python", here / "python"):
    if (candidate / "neuroevo" / "analysis").is_dir():
        sys.path.insert(0, str(candidate))
        break
from neuroevo.analysis.run import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv))
