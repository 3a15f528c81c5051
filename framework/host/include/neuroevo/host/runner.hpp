#pragma once
// The experiment runner behind `neuroevo run` (host side, not part of the plug-in SDK). Plan, then run:
//   plan_experiment   resolves everything a run needs before anything is written: the config once, each run's seed
//                     and folder, the --resume rules, and a trial build of task and algorithm;
//   run_experiment    executes a plan: builds task and algorithm from the registry, runs the generations, logs them,
//                     writes checkpoints and results into the output folder, resumes from a checkpoint.
// The library never prints to stdout: what a user sees goes through a RunObserver (the app's progress display and
// result lines); diagnostics go to spdlog (stderr).
//
// Output folder (one per run; with experiment.runs > 1 the folder holds run-000, run-001, ... and runs.json):
//   config.yaml       the fully resolved config          generations.csv  one row per generation
//   checkpoint.json   state to resume from               champion.json    the champion policy (loadable)
//   summary.json      the result (docs/design.md §2)               plus the task's tables (<name>.csv) and algorithm
//   files
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/algorithm.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/cluster.hpp"
#include "neuroevo/host/config.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo {

struct RunOptions {
  std::filesystem::path config;  // empty when resuming
  // The config as YAML text instead of a file (the Python package's dicts); it cannot `extends` another file, and
  // `config`, when given, only names it in messages.
  std::optional<std::string> config_text;
  std::vector<std::string> sets;                // --set section.key=value
  std::optional<std::uint64_t> seed;            // --seed
  std::optional<int> threads;                   // --threads
  std::optional<std::filesystem::path> out;     // --out
  std::optional<std::filesystem::path> resume;  // --resume DIR
  // --from DIR: start from the finished run in DIR, which this config continues (more levels of the same run: a
  // two-level SBB run from a one-level run of the same seed). The result is that of a run of this config from the
  // start; DIR is only read.
  std::optional<std::filesystem::path> from;
  std::optional<int> stop_after;  // stop as if interrupted once this many generations are done
};

// One run: its folder and its fully resolved experiment (runs = 1, its own seed).
struct RunPlan {
  std::filesystem::path dir;
  ResolvedExperiment config;
  // Resuming with --set: the experiment the checkpoint was written with.
  std::optional<ResolvedExperiment> previous;
  bool resume = false;  // continue from the folder (its checkpoint, or a restart if it was killed before one)
  // Start from this finished run's checkpoint (RunOptions::from); `previous` is the experiment it was made by.
  std::optional<std::filesystem::path> from;
};

struct ExperimentPlan {
  std::filesystem::path out;
  ResolvedExperiment config;  // the experiment as written (config.yaml of a folder with several runs)
  std::vector<RunPlan> runs;
  bool several = false;  // experiment.runs > 1: run folders and runs.json
  bool resume = false;
  std::optional<int> stop_after;
};

// Resolves `options` into a plan. Throws UsageError for bad input; writes nothing.
ExperimentPlan plan_experiment(const RunOptions& options, const Registry& registry);

// What a run tells its observer. Every callback runs on the caller's thread, between generations.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void run_started(const RunPlan& /*run*/, int /*first_generation*/, int /*planned_generations*/) {}
  virtual void generation_done(int /*generations_done*/, const GenerationReport& /*report*/,
                               double /*evaluations_per_second*/) {}
  // summary.json's content, the task's headline, the run folder.
  virtual void run_finished(const nlohmann::json& /*summary*/, const std::string& /*headline*/,
                            const std::filesystem::path& /*dir*/) {}
  // Stopped (Ctrl-C or --stop-after) after a checkpoint.
  virtual void run_interrupted(const std::filesystem::path& /*dir*/) {}
};

struct RunOutcome {
  bool interrupted = false;
  std::filesystem::path out_dir;
  nlohmann::json summary;  // of the last run finished (or runs.json content for several runs)
};

// What a checkpoint must match to be resumed: everything that can change a result (not threads, batch width, output
// folder or display settings), as text.
std::string run_identity(const ResolvedExperiment& resolved);
// Whether a stored identity (a checkpoint's) names the same experiment as `resolved`: equal, or equal once the keys
// the schemas gained since are added at their defaults (only keys `resolved` leaves at their default).
bool identity_matches(const std::string& stored, const ResolvedExperiment& resolved);

// Throws UsageError (naming `where`) unless a run of `next` can start from a finished run of `previous`: the same
// experiment but for its name, the algorithm's name and the parameters the algorithm accepts to change on the way
// (Algorithm::continue_from, e.g. more levels), with the algorithm's parameter keys the same.
void check_continuation(const ResolvedExperiment& previous, const ResolvedExperiment& next, const Registry& registry,
                        const std::string& where);

// Restores an algorithm's and an evaluator's state from a checkpoint's JSON, which must have been written by a run of
// `identity`; returns the generation it was written at. Throws UsageError for anything malformed (`--resume` and the
// checkpoint fuzzer both come through here).
int load_checkpoint(const nlohmann::json& checkpoint, const std::string& identity, Algorithm& algorithm,
                    Evaluator& evaluator, RunContext& ctx);

// Executes a plan. Throws UsageError for a checkpoint that does not fit, or for an output folder another live
// process holds (FolderLock). When `stop` becomes true (the app's Ctrl-C and SIGTERM handler sets it) the run
// finishes the current generation, checkpoints and returns interrupted. With `cluster` (rank 0 of an MPI job) every
// run's episodes are spread over the ranks; the results are the same bits.
RunOutcome run_experiment(const ExperimentPlan& plan, const Registry& registry, RunObserver& observer,
                          const std::atomic<bool>& stop, ClusterEpisodes* cluster = nullptr);

}  // namespace neuroevo
