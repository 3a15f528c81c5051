#pragma once
// `neuroevo study STUDY.yaml [--out DIR] [--jobs N] [--runs N]` and `neuroevo study --analyze DIR`.
#include <atomic>
#include <filesystem>
#include <optional>
#include <vector>

#include "neuroevo/host/cluster.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo::cli {

struct StudyOptions {
  std::filesystem::path file;
  std::optional<std::filesystem::path> out;
  std::optional<int> jobs;
  std::optional<int> runs;
  std::optional<std::filesystem::path> analyze;  // redraw the report of this study folder
  std::vector<std::filesystem::path> plugins;    // --plugin files, passed on to every run
  // The `neuroevo` executable each run starts as (default: this process's own; the Python package names it).
  std::optional<std::filesystem::path> program;
};

// Runs (or continues) a study and its analysis. Returns the exit code: 0, 1 (a run or the analysis failed),
// 2 (bad input, also thrown as UsageError) or 130 (stopped by Ctrl-C or SIGTERM: every run under way checkpointed).
// With `cluster` (rank 0 of an MPI job) the runs are handed out to the ranks as they become free, rank 0 included.
int study_command(const Registry& registry, const StudyOptions& options, const std::atomic<bool>& stop,
                  Cluster* cluster = nullptr);

// Ranks > 0 of an MPI study: run what rank 0 hands out, one run at a time, until it says the study is over.
int serve_study(Cluster& cluster);

}  // namespace neuroevo::cli
