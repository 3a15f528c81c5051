// neuroevo: the command line (docs/design.md §2). Exit codes: 0 success, 1 run-time failure, 2 bad usage or bad input,
// 130 interrupted by Ctrl-C or SIGTERM (after a checkpoint was written; continue with --resume).
//
// Started by mpirun / srun (a build with MPI), every rank parses the same command line: rank 0 does what one process
// would, the other ranks serve it (episode work for `run`, whole runs for `study`; docs/cluster.md).
//
// The app owns what the library leaves to it: the registry (built-ins plus plug-ins), the Ctrl-C flag, and
// everything a user reads on stdout and stderr.
#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "neuroevo/builtins.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/host/cluster.hpp"
#include "neuroevo/host/io.hpp"
#include "neuroevo/host/runner.hpp"
#include "progress.hpp"
#include "study.hpp"

namespace {

std::atomic<bool> g_stop{false};  // set by the SIGINT handler, read by the runner between generations
std::atomic<std::int64_t> g_first_interrupt_ns{0};
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

std::int64_t monotonic_ns() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);  // async-signal-safe (POSIX)
  return static_cast<std::int64_t>(now.tv_sec) * 1'000'000'000 + now.tv_nsec;
}

// The first SIGINT or SIGTERM (what a cluster's scheduler sends before it kills a job) asks for a stop after the
// generation under way (checkpoint, exit 130). A second one stops at once, but only when it comes at least a second
// later: `timeout -s INT` and `kill -INT -PGID` deliver the same interrupt twice within microseconds (to the process
// and to its group), and that is one request, not two.
void on_interrupt(int signal) {
  const std::int64_t now = monotonic_ns();
  if (!g_stop.exchange(true)) {
    g_first_interrupt_ns.store(now);
    return;
  }
  if (now - g_first_interrupt_ns.load() >= 1'000'000'000) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

// Progress on stderr while a run goes; its result lines on stdout when it ends.
class ConsoleObserver final : public neuroevo::RunObserver {
 public:
  explicit ConsoleObserver(bool progress) : progress_enabled_(progress) {}

  void run_started(const neuroevo::RunPlan& run, int first_generation, int planned) override {
    progress_ = std::make_unique<neuroevo::Progress>(progress_enabled_, run.config.settings().progress_every,
                                                     first_generation, planned);
  }
  void generation_done(int done, const neuroevo::GenerationReport& report, double evaluations_per_second) override {
    if (progress_) progress_->update(done, report.best_fitness, evaluations_per_second);
  }
  void run_interrupted(const std::filesystem::path& /*dir*/) override { end_progress(); }
  void run_finished(const nlohmann::json& s, const std::string& headline, const std::filesystem::path& dir) override {
    end_progress();
    fmt::print("run finished: {} on {}, seed {}: {} generations, {} evaluations, {} episodes, {:.1f} s\n",
               s.at("algorithm").get<std::string>(), s.at("task").get<std::string>(), s.at("seed").get<std::uint64_t>(),
               s.at("generations").get<int>(), s.at("evaluations").get<std::uint64_t>(),
               s.at("episodes").get<std::uint64_t>(), s.at("wall_seconds").get<double>());
    if (!headline.empty()) fmt::print("{}\n", headline);
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != neuroevo::kFolderLockName)
        files.push_back(e.path().filename().string());
    std::sort(files.begin(), files.end());
    fmt::print("results in {}/: {}\n", dir.string(), fmt::join(files, ", "));
    std::fflush(stdout);
  }

 private:
  void end_progress() {
    if (progress_) progress_->finish();
    progress_.reset();
  }
  bool progress_enabled_;
  std::unique_ptr<neuroevo::Progress> progress_;
};

void stop_on_signals() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

int run_cli(int argc, char** argv, neuroevo::Registry& registry, neuroevo::Cluster* cluster) {
  CLI::App app{"neuroevo: neuroevolution and symbiotic bid-based GP on reinforcement-learning tasks"};
  app.require_subcommand(1);
  std::vector<std::string> plugins;
  app.add_option("--plugin", plugins, "Load a plug-in library (repeatable); NEUROEVO_PLUGIN_PATH folders load too")
      ->check(CLI::ExistingFile);
  std::string log_level = "info";
  app.add_option("--log-level", log_level, "Diagnostics on stderr: debug, info, warn, error or off")
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "off"}));
  app.fallthrough();

  app.add_subcommand("list", "List every registered algorithm and task");

  auto* describe = app.add_subcommand("describe", "Show the parameters of an algorithm or a task (or 'experiment')");
  std::string describe_name;
  describe->add_option("NAME", describe_name, "Algorithm or task name")->required();

  auto* run = app.add_subcommand("run", "Run an experiment from a YAML config");
  neuroevo::RunOptions run_options;
  std::string config;
  std::uint64_t seed = 0;
  int threads = 0;
  std::string out;
  std::string resume;
  std::string from;
  int stop_after = 0;
  bool quiet = false;
  run->add_option("CONFIG", config, "Experiment config (YAML)");
  run->add_option("--set", run_options.sets, "Override a config key: section.key=value (repeatable)");
  auto* seed_opt = run->add_option("--seed", seed, "Run seed (overrides experiment.seed)");
  auto* threads_opt =
      run->add_option("--threads", threads, "Evaluation threads (0 = all cores); never changes a result")
          ->check(CLI::Range(0, 1024));
  auto* out_opt = run->add_option("--out", out, "Output folder (overrides experiment.output)");
  auto* resume_opt = run->add_option("--resume", resume, "Continue the run in this output folder from its checkpoint");
  auto* from_opt = run->add_option("--from", from,
                                   "Start from the finished run in this folder, which CONFIG continues (e.g. a "
                                   "one-level SBB run of the same seed for two levels); the folder is only read");
  auto* stop_opt = run->add_option("--stop-after", stop_after,
                                   "Stop as Ctrl-C would (checkpoint, exit 130) once this many generations are done")
                       ->check(CLI::PositiveNumber);
  run->add_flag("--quiet", quiet, "No progress display");

  auto* simulate = app.add_subcommand("simulate", "Play a fixed action sequence and print the trajectory as CSV");
  std::string sim_task;
  std::vector<std::string> sim_sets;
  std::string sim_start;
  std::string sim_actions;
  simulate->add_option("--task", sim_task, "Task name")->required();
  simulate->add_option("--set", sim_sets, "Task parameter KEY=VALUE (repeatable)");
  simulate->add_option("--start", sim_start, "Start point (Acrobot: θ1, or θ1,θ2,θ̇1,θ̇2)");
  simulate->add_option("--actions", sim_actions, "File with one action per line, or - for stdin")->required();

  auto* study = app.add_subcommand("study", "Run a study (arms × runs) and its statistics, report and figures");
  neuroevo::cli::StudyOptions study_options;
  std::string study_file;
  std::string study_out;
  std::string study_analyze;
  int study_jobs = 0;
  int study_runs = 0;
  study->add_option("STUDY", study_file, "Study file (YAML)");
  auto* study_out_opt = study->add_option("--out", study_out, "Study folder (default results/<name>)");
  auto* study_jobs_opt =
      study->add_option("--jobs", study_jobs, "Runs at once (default: the study's jobs, else one per core)")
          ->check(CLI::Range(1, 1024));
  auto* study_runs_opt =
      study->add_option("--runs", study_runs, "Runs per arm (overrides the study's runs; more extend a study)")
          ->check(CLI::PositiveNumber);
  auto* study_analyze_opt =
      study->add_option("--analyze", study_analyze, "Redraw the report of this study folder from its runs.csv");

  auto* evaluate = app.add_subcommand("evaluate", "Run a saved policy on a task's test set; prints JSON");
  std::string eval_file;
  std::string eval_task;
  std::vector<std::string> eval_sets;
  evaluate->add_option("CHAMPION", eval_file, "A champion.json")->required();
  evaluate->add_option("--task", eval_task, "Task name")->required();
  evaluate->add_option("--set", eval_sets, "Task parameter KEY=VALUE (repeatable)");
  std::string eval_trajectory;
  evaluate->add_option(
      "--trajectory", eval_trajectory,
      "Print the policy's episode from this start point as CSV instead (Acrobot: θ1, or θ1,θ2,θ̇1,θ̇2; a "
      "policy tree's columns name the deciding host at each level)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  const bool worker = cluster != nullptr && cluster->rank() > 0;
  auto logger = spdlog::stderr_color_mt("neuroevo");
  logger->set_pattern(worker ? fmt::format("neuroevo: rank {}: %l: %v", cluster->rank()) : "neuroevo: %l: %v");
  logger->set_level(
      spdlog::level::from_str((quiet || worker) && log_level == "info" ? std::string("warn") : log_level));
  spdlog::set_default_logger(logger);

  neuroevo::register_builtins(registry);
  for (const auto& p : neuroevo::cli::plugins_on_search_path()) registry.load_plugin(p);
  for (const auto& p : plugins) registry.load_plugin(p);

  using namespace neuroevo::cli;
  if (worker) {
    // Rank 0 decides when to stop (it finishes the generation and checkpoints), then tells the others.
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    if (app.got_subcommand("run")) return neuroevo::serve_runs(*cluster, registry);
    if (app.got_subcommand("study")) return serve_study(*cluster);  // until rank 0 ends the study, whatever it does
    return 0;                                                       // the other commands are rank 0's alone
  }
  if (app.got_subcommand("list")) return list_command(registry, std::cout);
  if (app.got_subcommand("describe")) return describe_command(registry, describe_name, std::cout);
  if (app.got_subcommand("simulate"))
    return simulate_command(registry, sim_task, sim_sets, sim_start, sim_actions, std::cout);
  if (app.got_subcommand("evaluate"))
    return evaluate_command(registry, eval_file, eval_task, eval_sets, eval_trajectory, std::cout);

  if (app.got_subcommand("study")) {
    if ((study_analyze_opt->count() > 0) == !study_file.empty())
      throw neuroevo::UsageError("study: give a study file, or --analyze DIR (not both)");
    study_options.file = study_file;
    if (study_out_opt->count() > 0) study_options.out = study_out;
    if (study_jobs_opt->count() > 0) study_options.jobs = study_jobs;
    if (study_runs_opt->count() > 0) study_options.runs = study_runs;
    if (study_analyze_opt->count() > 0) study_options.analyze = study_analyze;
    study_options.plugins.assign(plugins.begin(), plugins.end());
    stop_on_signals();
    return study_command(registry, study_options, g_stop, cluster);
  }

  run_options.config = config;
  if (seed_opt->count() > 0) run_options.seed = seed;
  if (threads_opt->count() > 0) run_options.threads = threads;
  if (out_opt->count() > 0) run_options.out = out;
  if (resume_opt->count() > 0) run_options.resume = resume;
  if (from_opt->count() > 0) run_options.from = from;
  if (stop_opt->count() > 0) run_options.stop_after = stop_after;
  stop_on_signals();  // from here a Ctrl-C or SIGTERM ends the run after a generation, with a checkpoint
  // Over MPI: built before anything can fail, so that the other ranks are told to stop whatever happens here.
  std::optional<neuroevo::ClusterEpisodes> episodes;
  if (cluster != nullptr) episodes.emplace(*cluster);
  const neuroevo::ExperimentPlan plan = neuroevo::plan_experiment(run_options, registry);
  ConsoleObserver observer(!quiet);
  const auto outcome = neuroevo::run_experiment(plan, registry, observer, g_stop, episodes ? &*episodes : nullptr);
  if (outcome.interrupted) {
    fmt::print(stderr, "stopped after a checkpoint; continue with: neuroevo run --resume {}\n",
               outcome.out_dir.string());
    return 130;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // A write past a file-size limit fails with EFBIG and is reported, instead of killing the process.
  std::signal(SIGXFSZ, SIG_IGN);
  std::unique_ptr<neuroevo::Cluster> cluster;
  try {
    cluster = neuroevo::join_cluster(argc, argv);
  } catch (const std::exception& e) {
    fmt::print(stderr, "neuroevo: failed: MPI: {}\n", e.what());
    return 1;
  }
  // A rank other than 0 that fails ends the whole job: rank 0 would otherwise wait for it forever.
  const auto fail = [&](const char* kind, const char* what, int code) {
    if (cluster != nullptr && cluster->rank() > 0) {
      fmt::print(stderr, "neuroevo: rank {}: {}: {}\n", cluster->rank(), kind, what);
      std::fflush(stderr);
      cluster->abort(code);
    }
    fmt::print(stderr, "neuroevo: {}: {}\n", kind, what);
    return code;
  };
  // Outside the try block: an exception thrown by a plug-in's code is reported while its library is still loaded.
  neuroevo::Registry registry;
  try {
    return run_cli(argc, argv, registry, cluster.get());
  } catch (const neuroevo::UsageError& e) {
    return fail("error", e.what(), 2);
  } catch (const std::exception& e) {
    return fail("failed", e.what(), 1);
  }
}
