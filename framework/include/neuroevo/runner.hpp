#pragma once
// The experiment runner behind `neuroevo run`: builds task and algorithm from a resolved config, runs the
// generations, logs them, writes checkpoints and results into the output folder, and resumes from a checkpoint.
//
// Output folder (one per run; with experiment.runs > 1 the folder holds run-000, run-001, ... and runs.json):
//   config.yaml       the fully resolved config          generations.csv  one row per generation
//   checkpoint.json   state to resume from               champion.json    the champion policy (loadable)
//   summary.json      the result (SPEC §2)               plus files the task or algorithm adds
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace neuroevo {

struct RunOptions {
  std::filesystem::path config;                 // empty when resuming
  std::vector<std::string> sets;                // --set section.key=value
  std::optional<std::uint64_t> seed;            // --seed
  std::optional<int> threads;                   // --threads
  std::optional<std::filesystem::path> out;     // --out
  std::optional<std::filesystem::path> resume;  // --resume DIR
  std::optional<int> stop_after;                // stop as if interrupted once this many generations are done
  bool progress = true;                         // progress display on stderr
};

struct RunOutcome {
  bool interrupted = false;
  std::filesystem::path out_dir;
  nlohmann::json summary;  // of the last run finished (or runs.json content for several runs)
};

// Runs (or resumes) an experiment. Throws UsageError for bad input before anything is written.
RunOutcome run_experiment(const RunOptions& options);

// Set by the SIGINT handler: the runner finishes the current generation, checkpoints and stops.
std::atomic<bool>& stop_requested();

}  // namespace neuroevo
