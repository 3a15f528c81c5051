#pragma once
// Studies (`neuroevo study`): arms (an experiment config plus overrides) × runs (seeds), each run an ordinary run
// folder, and a table of every run's summary for the analysis step (scripts/study_analyze.py).
//
// A study file (YAML; unknown keys, wrong types and out-of-range values are errors naming file, line and key):
//   name: paper_swingup            # default output folder results/<name>
//   runs: 100                      # runs per arm; run i of every arm uses seed first_seed + i
//   first_seed: 1
//   jobs: 0                        # runs at once (0: one per core); --jobs overrides
//   set: {experiment.test_every: 10}   # overrides for every arm (then each arm's own)
//   arms:
//     - name: sbb0                 # folder name
//       label: SBB 0               # in the report and the figures (default: name)
//       config: acrobot_swingup_sbb.yaml   # relative to the study file
//       set: {algorithm.levels: 1}
//       from: sbb0                 # optional: each run starts from the same seed's finished run of that (earlier)
//                                  # arm, which this arm's experiment continues (`neuroevo run --from`): a two-level
//                                  # SBB arm from a one-level one. The results are those of runs from the start.
//   analysis:                      # read by the analysis step
//     measures: [swing_up_steps]   # summary fields to describe and compare (default: the test-set readings)
//     success: solved              # the summary field that says a run succeeded
//     reference: 82                # a line on the first measure's figure (Boone's A* for the swing-up)
//     reference_label: "Boone's A*"
//     lower_is_better: [swing_up_steps]   # for the sentences and the best run
//     paper: {sbb0: {success: 0.95, swing_up_steps: 102, generalization: 4.92}}   # the paper's figures, compared
//     paired: [[sbb0, sbb1]]       # arms also compared seed by seed (Wilcoxon signed-rank on the differences)
//     settings: {literal: [sbb0, sbb1, neat], fresh: [sbb0_fresh, sbb1_fresh, neat_fresh]}   # readings of the paper,
//     settings_measure: test_population_mean_solved   # each a set of arms, ranked by how near they land to its figures
//     gains: [[[sbb0, sbb1], [sbb0_fresh, sbb1_fresh]]]   # does the gain of D over C differ from B over A, by seed
//
// Output folder: study.yaml (the file as given), study.json (as resolved), <arm>/run-NNN/ (the runs), logs/,
// runs.csv (one row per finished run: arm, run, seed, every summary field and the run's identity), then the analysis
// step's report.md, statistics.json and figures/.
//
// runs.csv is also the study's record: a run whose folder is gone (a study carried to another machine with only its
// runs.csv) counts as finished when runs.csv holds its arm, run and seed with a matching identity, and its row is
// kept. Only an arm that starts `from` it needs the folder again: then it is run again (same seed, same result). A
// record is never dropped: one of another experiment, or one the plan does not take, is a UsageError.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/host/runner.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo {

struct StudyArm {
  std::string name;
  std::string label;
  std::filesystem::path config;
  std::vector<std::string> sets;    // "section.key=value": the study's, then the arm's
  std::optional<std::size_t> from;  // index of the arm whose finished runs this arm's runs start from
  std::string where;                // file:line of the arm's entry, for messages
};

struct StudySpec {
  std::filesystem::path file;
  std::string text;  // the file as read
  std::string name;
  int runs = 0;
  std::uint64_t first_seed = 1;
  int jobs = 0;
  std::vector<StudyArm> arms;
  nlohmann::json analysis = nlohmann::json::object();
  nlohmann::json to_json() const;
};

// Reads and checks a study file. Throws UsageError (ConfigError naming file, line and key) for bad input.
StudySpec load_study(const std::filesystem::path& file);

struct StudyRun {
  std::size_t arm = 0;  // index into spec.arms
  int index = 0;
  std::uint64_t seed = 0;
  std::filesystem::path dir;
  enum class State { Pending, Partial, Done } state = State::Pending;
  std::string identity;  // run_identity of the run's experiment
  // A finished run known only by its row of runs.csv (its folder is gone): the row's cells by column.
  std::map<std::string, std::string> recorded;
  std::vector<std::string> command;  // `neuroevo` arguments that make (or continue) the run, without --threads
  // The run (index into StudyPlan::runs) that must be finished before this one starts (StudyArm::from).
  std::optional<std::size_t> after;
};

struct StudyPlan {
  StudySpec spec;
  std::filesystem::path out;
  std::vector<StudyRun> runs;  // run 0 of every arm, then run 1, ...: an unfinished study stays balanced
};

// The rows of a study's runs.csv, each as column → cell (a header, then cells quoted where they hold a comma, a quote
// or a line break). Throws UsageError naming `source` (the file) and the line of a malformed row.
std::vector<std::map<std::string, std::string>> parse_runs_csv(const std::string& text, const std::string& source);

// Plans every run: checks each arm's config and overrides as `neuroevo run` would (trial build included) and that a
// run folder already there was made by the same experiment. Writes nothing; throws UsageError.
StudyPlan plan_study(StudySpec spec, const std::optional<std::filesystem::path>& out, std::optional<int> runs,
                     const Registry& registry);

// Writes <out>/runs.csv from the finished runs' summary.json files (atomically). Returns the number of rows.
int write_runs_csv(const StudyPlan& plan);

}  // namespace neuroevo
