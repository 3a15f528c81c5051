"""neuroevo.analysis: reading run and study folders, their statistics, figures and reports.

    from neuroevo.analysis import study, run
    result = study.analyze(Path("results/study_generalization"))   # report.md, statistics.json, figures/
    spec, rows, labels, result, tables, measures = study.compute(Path(...))   # the statistics alone
    run.draw(Path("results/quickstart"))                                # a run's pictures

Modules: tables (loading: runs.csv, study.json, a run's CSV files), stats (the paper's statistics on scipy.stats),
study (a study's statistics and report), figures (a study's figures), run (a run's pictures: the generic ones and
those the task declares in pictures.json). Needs numpy, scipy and matplotlib (Debian's python3-* packages), not the
compiled module: `PYTHONPATH=python` from the source tree works as well as an installed or built package.
"""
