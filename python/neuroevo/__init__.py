"""neuroevo from Python: run, resume and study experiments, list and describe what is registered, and act with a
saved champion. Built by the project's CMake (python/CMakeLists.txt) for the system python3; importable with
``PYTHONPATH=build/python`` (docs/python.md).

    import neuroevo
    result = neuroevo.run("configs/acrobot_swingup_sbb.yaml", seed=3, out="results/py-swingup",
                          progress=lambda p: print(p["generation"], p["best_fitness"]))
    print(result["summary"]["swing_up_steps"])

    policy = neuroevo.load_policy("results/py-swingup/champion.json")
    actions = policy.act(observations)          # numpy (lanes x observation_size) in, numpy out

A config is a YAML file's path or a dict with the same sections (``experiment``, ``task``, ``algorithm``). Runs go
on a C++ thread while Python waits without the GIL; Ctrl-C stops a run after its generation, with a checkpoint
(``neuroevo.resume(folder)`` goes on), and raises KeyboardInterrupt. Bad input raises ``neuroevo.UsageError``
(a ValueError) naming what and where, before anything is written.
"""
import csv
import os
import pathlib

try:
    from . import _core
except ImportError as _missing:  # the source tree without a build: neuroevo.analysis still works
    class UsageError(ValueError):
        pass

    class _NotBuilt:
        def __init__(self, why):
            self.why = why

        def __getattr__(self, name):
            raise ImportError(f"neuroevo.{name} needs the compiled module neuroevo._core, which is not built here "
                              f"({self.why}); build the project and use PYTHONPATH=build/python (docs/python.md)")

    _core = _NotBuilt(_missing)

    def __getattr__(name):
        return getattr(_core, name)
else:
    UsageError = _core.UsageError
    Policy = _core.Policy
    Controller = _core.Controller

__all__ = ["run", "resume", "study", "list", "describe", "load_policy", "load_plugin", "Policy", "Controller",
           "UsageError", "executable"]

_HERE = pathlib.Path(__file__).resolve().parent


def executable():
    """The ``neuroevo`` executable studies start their runs as: NEUROEVO_EXECUTABLE, else the build's own."""
    env = os.environ.get("NEUROEVO_EXECUTABLE")
    if env:
        return env
    from . import _paths  # written by CMake next to this file
    return _paths.EXECUTABLE


def _config_args(config):
    if isinstance(config, dict):
        if "extends" in config:
            raise UsageError("a config given as a dict cannot 'extends' a file: merge the dicts in Python")
        import yaml
        return None, yaml.safe_dump(config, sort_keys=False)
    if isinstance(config, (str, os.PathLike)):
        return os.fspath(config), None
    raise UsageError(f"config: expected a YAML file's path or a dict, got {type(config).__name__}")


def _sets(overrides):
    """{"task.max_steps": 100} or ["task.max_steps=100"] as --set assignments."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [f"{k}={v}" for k, v in overrides.items()]
    return [str(s) for s in overrides]


def run(config, *, seed=None, out=None, threads=None, overrides=None, from_run=None, stop_after=None, progress=None,
        quiet=False):
    """Runs an experiment (``neuroevo run``) and returns ``{"summary": ..., "out": folder, "headline": ...,
    "interrupted": bool}``; ``summary`` is summary.json's content (runs.json's for experiment.runs > 1).

    progress: called after every generation with a dict (generation, generations, best_fitness, mean_fitness,
    evaluations_per_second, run, and the algorithm's own columns); an exception it raises stops the run after a
    checkpoint and is raised here. Without it (and without quiet) progress shows on stderr as on the command line.
    """
    path, text = _config_args(config)
    return _core.run(config=path, config_text=text, sets=_sets(overrides), seed=seed,
                     threads=threads, out=None if out is None else os.fspath(out),
                     from_=None if from_run is None else os.fspath(from_run), stop_after=stop_after,
                     progress=progress, quiet=quiet)


def resume(folder, *, threads=None, overrides=None, stop_after=None, progress=None, quiet=False):
    """Continues the run in ``folder`` from its checkpoint (``neuroevo run --resume``); returns as run() does."""
    return _core.run(resume=os.fspath(folder), sets=_sets(overrides), threads=threads, stop_after=stop_after,
                     progress=progress, quiet=quiet)


def study(file, *, out=None, jobs=None, runs=None):
    """Runs (or continues) a study (``neuroevo study``) and returns runs.csv as a list of dicts, one per run.
    Raises RuntimeError when a run or the analysis failed."""
    import yaml
    file = os.fspath(file)
    code = _core.study(file=file, out=None if out is None else os.fspath(out), jobs=jobs, runs=runs,
                       program=executable())
    if code != 0:
        raise RuntimeError(f"study {file}: exit code {code} (see the study folder's logs)")
    if out is None:
        with open(file, encoding="utf-8") as f:
            out = pathlib.Path("results") / yaml.safe_load(f)["name"]
    with open(pathlib.Path(out) / "runs.csv", newline="", encoding="utf-8") as f:
        return [dict(row) for row in csv.DictReader(f)]


def list():  # noqa: A001 - the command's name
    """Every registered task and algorithm: ``{"tasks": {name: {summary, origin}}, "algorithms": {...},
    "policy_kinds": [...]}``."""
    return _core.list_entries()


def describe(name):
    """The parameters of a task, an algorithm or 'experiment': ``{"kind", "summary", "params": [{key, type,
    default, range, doc}], "text"}``."""
    return _core.describe(name)


def load_policy(file):
    """A saved policy (a champion.json) that acts on numpy observations."""
    return _core.load_policy(os.fspath(file))


def load_plugin(file):
    """Loads a plug-in library (as ``--plugin``)."""
    _core.load_plugin(os.fspath(file))
