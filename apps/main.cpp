// neuroevo: the command line (SPEC §2). Exit codes: 0 success, 1 run-time failure, 2 bad usage or bad input,
// 130 interrupted by Ctrl-C (after a checkpoint was written; continue with --resume).
#include <csignal>
#include <iostream>

#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/plugin.hpp"
#include "neuroevo/runner.hpp"

namespace {

void on_interrupt(int /*signal*/) {
  neuroevo::stop_requested().store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C stops at once
}

int run_cli(int argc, char** argv) {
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
  simulate->add_option("--start", sim_start, "Start point (Acrobot: θ1, or θ1,θ2,θ̇1,θ̇2)")->required();
  simulate->add_option("--actions", sim_actions, "File with one action per line, or - for stdin")->required();

  auto* evaluate = app.add_subcommand("evaluate", "Run a saved policy on a task's test set; prints JSON");
  std::string eval_file;
  std::string eval_task;
  std::vector<std::string> eval_sets;
  evaluate->add_option("CHAMPION", eval_file, "A champion.json")->required();
  evaluate->add_option("--task", eval_task, "Task name")->required();
  evaluate->add_option("--set", eval_sets, "Task parameter KEY=VALUE (repeatable)");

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

  auto logger = spdlog::stderr_color_mt("neuroevo");
  logger->set_pattern("neuroevo: %l: %v");
  logger->set_level(spdlog::level::from_str(quiet && log_level == "info" ? std::string("warn") : log_level));
  spdlog::set_default_logger(logger);

  auto& registry = neuroevo::Registry::global();
  for (const auto& p : neuroevo::plugins_on_search_path()) neuroevo::load_plugin(p, registry);
  for (const auto& p : plugins) neuroevo::load_plugin(p, registry);

  if (app.got_subcommand("list")) return neuroevo::cli::list_command(std::cout);
  if (app.got_subcommand("describe")) return neuroevo::cli::describe_command(describe_name, std::cout);
  if (app.got_subcommand("simulate"))
    return neuroevo::cli::simulate_command(sim_task, sim_sets, sim_start, sim_actions, std::cout);
  if (app.got_subcommand("evaluate"))
    return neuroevo::cli::evaluate_command(eval_file, eval_task, eval_sets, std::cout);

  run_options.config = config;
  if (seed_opt->count() > 0) run_options.seed = seed;
  if (threads_opt->count() > 0) run_options.threads = threads;
  if (out_opt->count() > 0) run_options.out = out;
  if (resume_opt->count() > 0) run_options.resume = resume;
  if (stop_opt->count() > 0) run_options.stop_after = stop_after;
  run_options.progress = !quiet;
  std::signal(SIGINT, on_interrupt);
  const auto outcome = neuroevo::run_experiment(run_options);
  if (outcome.interrupted) {
    fmt::print(stderr, "stopped after a checkpoint; continue with: neuroevo run --resume {}\n",
               outcome.out_dir.string());
    return 130;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const neuroevo::UsageError& e) {
    fmt::print(stderr, "neuroevo: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "neuroevo: failed: {}\n", e.what());
    return 1;
  }
}
