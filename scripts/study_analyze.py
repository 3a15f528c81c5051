#!/usr/bin/python3
"""The analysis step of `neuroevo study` (what `neuroevo study --analyze STUDY_DIR` runs): neuroevo.analysis.study
from the source tree's python/ or, installed, from share/neuroevo/python.

Usage: study_analyze.py STUDY_DIR
"""
import sys
from pathlib import Path

here = Path(__file__).resolve().parent
for candidate in (here.parent / "python", here / "python"):
    if (candidate / "neuroevo" / "analysis").is_dir():
        sys.path.insert(0, str(candidate))
        break
from neuroevo.analysis.study import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main(sys.argv))
