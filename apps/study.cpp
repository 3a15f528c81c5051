// `neuroevo study`: runs a study's runs as child processes (`neuroevo run`), as many at once as asked, then writes
// runs.csv and calls the analysis step (scripts/study_analyze.py: scipy.stats, matplotlib, Graphviz).
#include "study.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/cluster.hpp"
#include "neuroevo/host/io.hpp"
#include "neuroevo/host/study.hpp"

extern char** environ;

namespace neuroevo::cli {
namespace {

using Clock = std::chrono::steady_clock;

std::filesystem::path self_executable() {
  return std::filesystem::read_symlink("/proc/self/exe");
}

// Starts `program args...` with stdout and stderr appended to `log` (or inherited when empty). Returns the pid.
pid_t spawn(const std::filesystem::path& program, const std::vector<std::string>& args,
            const std::filesystem::path& log) {
  std::vector<std::string> all{program.string()};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  argv.reserve(all.size() + 1);
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!log.empty()) {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(fmt::format("cannot start {}: {}", program.string(), std::strerror(rc)));
  return pid;
}

int exit_code(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

std::string duration(double seconds) {
  if (seconds < 90) return fmt::format("{:.0f} s", seconds);
  if (seconds < 5400) return fmt::format("{:.0f} min", seconds / 60);
  return fmt::format("{:.1f} h", seconds / 3600);
}

// The analysis step: NEUROEVO_STUDY_ANALYZE, else the installed script, else the source tree's.
std::filesystem::path analysis_script() {
  if (const char* env = std::getenv("NEUROEVO_STUDY_ANALYZE"); env != nullptr && *env != '\0') return env;
  auto installed = self_executable().parent_path().parent_path() / "share" / "neuroevo" / "study_analyze.py";
  if (std::filesystem::exists(installed)) return installed;
  return std::filesystem::path(NEUROEVO_SOURCE_DIR) / "scripts" / "study_analyze.py";
}

int analyze(const std::filesystem::path& dir) {
  const auto script = analysis_script();
  if (!std::filesystem::exists(script))
    throw std::runtime_error(fmt::format("the analysis script {} is missing", script.string()));
  const pid_t pid = spawn("/usr/bin/python3", {script.string(), dir.string()}, {});
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const int code = exit_code(status);
  if (code == 2) return 2;  // the analysis found bad input and said why
  if (code != 0)
    throw std::runtime_error(
        fmt::format("the analysis step failed (exit {}); runs.csv is complete: once fixed, "
                    "redraw with neuroevo study --analyze {}",
                    code, dir.string()));
  return 0;
}

// Where a run goes: this process's own child (rank 0 of a cluster, or the only process), or a cluster rank.
struct Slot {
  int rank = 0;  // 0: a child of this process
  const StudyRun* run = nullptr;
  pid_t pid = -1;
  Clock::time_point started;
};

std::string log_name(const StudySpec& spec, const StudyRun& run) {
  return fmt::format("{}-run-{:03}.log", spec.arms[run.arm].name, run.index);
}

// Waits for the child without hanging: the exit code once it ended, nothing while it runs.
std::optional<int> child_exit(pid_t pid) {
  int status = 0;
  const pid_t got = waitpid(pid, &status, WNOHANG);
  if (got == pid) return exit_code(status);
  if (got < 0 && errno != EINTR) return 1;
  return std::nullopt;
}

}  // namespace

int serve_study(Cluster& cluster) {
  const auto self = self_executable();
  for (;;) {
    const ClusterMessage m = cluster.receive(0);
    if (m.tag == kTagEnd) return 0;
    if (m.tag == kTagStudyStop) continue;  // meant for a run that ended as rank 0 sent it
    if (m.tag != kTagStudyRun) throw std::runtime_error(fmt::format("study: unexpected message {} from rank 0", m.tag));
    const auto job = nlohmann::json::parse(m.bytes);
    auto args = job.at("args").get<std::vector<std::string>>();
    args.insert(args.end(), {"--threads", std::to_string(cluster.threads(0))});
    const auto started = Clock::now();
    const pid_t pid = spawn(self, args, job.at("log").get<std::string>());
    std::optional<int> code;
    bool over = false;  // rank 0 ended the study while this run went on (it failed): stop the run, then leave
    while (!(code = child_exit(pid))) {
      if (const auto m2 = cluster.poll()) {
        if (m2->tag == kTagStudyStop || m2->tag == kTagEnd) kill(pid, SIGINT);
        over = over || m2->tag == kTagEnd;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (over) return 0;
    const double seconds = std::chrono::duration<double>(Clock::now() - started).count();
    cluster.send(0, kTagStudyDone, nlohmann::json{{"code", *code}, {"seconds", seconds}}.dump());
  }
}

int study_command(const Registry& registry, const StudyOptions& options, const std::atomic<bool>& stop,
                  Cluster* cluster) {
  // Every other rank waits for runs until this object tells it the study is over, whatever happens here.
  struct EndCluster {
    Cluster* cluster;
    ~EndCluster() {
      if (cluster == nullptr) return;
      try {
        for (int r = 1; r < cluster->size(); ++r) cluster->send(r, kTagEnd, {});
      } catch (const std::exception& e) {  // a destructor must not throw: the job cannot end cleanly, so end it
        fmt::print(stderr, "neuroevo: failed: cannot tell the other ranks the study is over: {}\n", e.what());
        cluster->abort(1);
      }
    }
  } const end_cluster{cluster};
  if (options.analyze) {
    if (!std::filesystem::exists(*options.analyze / "runs.csv") ||
        !std::filesystem::exists(*options.analyze / "study.json"))
      throw UsageError(fmt::format("{}: not a study folder (no runs.csv and study.json)", options.analyze->string()));
    return analyze(*options.analyze);
  }
  const StudyPlan plan = plan_study(load_study(options.file), options.out, options.runs, registry);
  const auto& spec = plan.spec;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<const StudyRun*> todo;
  for (const auto& r : plan.runs)
    if (r.state != StudyRun::State::Done) todo.push_back(&r);
  // One process: --jobs children at once, the cores shared among them. A cluster: one run per rank, each rank using
  // its share of its node's cores (--jobs does not apply).
  const int ranks = cluster != nullptr ? cluster->size() : 1;
  const int jobs = cluster != nullptr
                       ? ranks
                       : std::max(1, std::min<int>(options.jobs.value_or(spec.jobs > 0 ? spec.jobs : cores),
                                                   std::max<int>(1, static_cast<int>(todo.size()))));
  const int threads = cluster != nullptr ? cluster->threads(0) : std::max(1, cores / jobs);

  FolderLock::refuse_if_held(plan.out);
  std::filesystem::create_directories(plan.out / "logs");
  const FolderLock lock(plan.out, "neuroevo study");
  write_file_atomic(plan.out / "study.yaml", spec.text);
  write_json_atomic(plan.out / "study.json", spec.to_json());
  const auto total = plan.runs.size();
  const auto done_before = total - todo.size();
  fmt::print(stderr, "study {}: {} arms × {} runs = {} runs{}; {} × {} thread{} → {}\n", spec.name, spec.arms.size(),
             spec.runs, total, done_before > 0 ? fmt::format(" ({} already done)", done_before) : std::string(),
             cluster != nullptr ? fmt::format("{} MPI ranks", ranks) : fmt::format("{} at once", jobs), threads,
             threads == 1 ? "" : "s", plan.out.string());

  const auto self = options.program ? *options.program : self_executable();
  const auto study_started = Clock::now();
  std::vector<Slot> slots;
  if (cluster != nullptr) {
    for (int r = 0; r < ranks; ++r) slots.push_back(Slot{r, nullptr, -1, {}});
  } else {
    slots.resize(static_cast<std::size_t>(jobs));
  }
  const auto busy = [&] {
    return std::count_if(slots.begin(), slots.end(), [](const Slot& s) { return s.run != nullptr; });
  };
  std::size_t unstarted = todo.size(), finished = 0, failed = 0;
  // Per run of the plan: 1 finished (before or here), −1 failed or skipped, 0 not yet; a run with a source (`from`)
  // starts once its source has finished.
  std::vector<int> result(plan.runs.size(), 0);
  for (std::size_t i = 0; i < plan.runs.size(); ++i)
    if (plan.runs[i].state == StudyRun::State::Done) result[i] = 1;
  const auto index_of = [&](const StudyRun* run) { return static_cast<std::size_t>(run - plan.runs.data()); };
  std::vector<std::uint8_t> started(todo.size(), 0);
  const auto next_ready = [&]() -> const StudyRun* {
    for (std::size_t t = 0; t < todo.size(); ++t) {
      if (started[t] != 0) continue;
      const StudyRun* run = todo[t];
      if (run->after && result[*run->after] == 0) continue;  // its source is still to finish
      started[t] = 1;
      --unstarted;
      if (run->after && result[*run->after] < 0) {
        ++failed;
        result[index_of(run)] = -1;
        const StudyRun& source = plan.runs[*run->after];
        fmt::print(stderr, "study {}: {}/run-{:03} skipped: it starts from {}/run-{:03}, which failed\n", spec.name,
                   spec.arms[run->arm].name, run->index, spec.arms[source.arm].name, source.index);
        continue;
      }
      return run;
    }
    return nullptr;
  };
  double busy_seconds = 0.0;  // wall time of the runs finished here
  bool interrupted = false, forwarded = false;

  // A run ended with `code` after `seconds`.
  auto ended = [&](Slot& slot, int code, double seconds) {
    const StudyRun* run = slot.run;
    slot.run = nullptr;
    slot.pid = -1;
    const auto name = fmt::format("{}/run-{:03}", spec.arms[run->arm].name, run->index);
    if (code == 130) {
      interrupted = true;
      return;
    }
    result[index_of(run)] = code == 0 ? 1 : -1;
    if (code != 0) {
      ++failed;
      fmt::print(stderr, "study {}: {} (seed {}) failed with exit code {}{}: see {}\n", spec.name, name, run->seed,
                 code, slot.rank > 0 ? fmt::format(" on rank {}", slot.rank) : std::string(),
                 (plan.out / "logs" / log_name(spec, *run)).string());
      return;
    }
    ++finished;
    busy_seconds += seconds;
    write_runs_csv(plan);
    const auto remaining = todo.size() - finished - failed;
    const double eta = busy_seconds / static_cast<double>(finished) * static_cast<double>(remaining) / jobs;
    fmt::print(stderr, "study {}: {}/{} runs done · {} in {} · {} running{}\n", spec.name, done_before + finished,
               total, name, duration(seconds), busy(),
               remaining > 0 ? fmt::format(" · ETA {}", duration(eta)) : std::string());
  };

  while ((!interrupted && unstarted > 0) || busy() > 0) {
    if (stop.load() && !forwarded) {
      interrupted = forwarded = true;
      for (const Slot& slot : slots) {
        if (slot.run == nullptr) continue;
        if (slot.rank == 0)
          kill(slot.pid, SIGINT);
        else
          cluster->send(slot.rank, kTagStudyStop, {});
      }
    }
    for (Slot& slot : slots) {
      if (interrupted || unstarted == 0) break;
      if (slot.run != nullptr) continue;
      const StudyRun* run = next_ready();
      if (run == nullptr) break;  // the rest wait for runs still going
      std::vector<std::string> args;
      for (const auto& p : options.plugins) args.insert(args.end(), {"--plugin", p.string()});
      args.insert(args.end(), run->command.begin(), run->command.end());
      std::filesystem::create_directories(run->dir.parent_path());
      const auto log = plan.out / "logs" / log_name(spec, *run);
      slot.run = run;
      slot.started = Clock::now();
      if (slot.rank == 0) {
        args.insert(args.end(), {"--threads", std::to_string(threads)});
        slot.pid = spawn(self, args, log);
      } else {
        cluster->send(slot.rank, kTagStudyRun, nlohmann::json{{"args", args}, {"log", log.string()}}.dump());
      }
    }
    bool progressed = false;
    for (Slot& slot : slots) {
      if (slot.run == nullptr || slot.rank != 0) continue;
      if (const auto code = child_exit(slot.pid)) {
        ended(slot, *code, std::chrono::duration<double>(Clock::now() - slot.started).count());
        progressed = true;
      }
    }
    if (cluster != nullptr) {
      while (const auto m = cluster->poll()) {
        if (m->tag != kTagStudyDone || m->source <= 0 || m->source >= ranks ||
            slots[static_cast<std::size_t>(m->source)].run == nullptr)
          throw std::runtime_error(fmt::format("study: unexpected message {} from rank {}", m->tag, m->source));
        const auto report = nlohmann::json::parse(m->bytes);
        ended(slots[static_cast<std::size_t>(m->source)], report.at("code").get<int>(),
              report.at("seconds").get<double>());
        progressed = true;
      }
    }
    if (!progressed) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  const int rows = write_runs_csv(plan);
  const std::string took = duration(std::chrono::duration<double>(Clock::now() - study_started).count());
  if (interrupted) {
    fmt::print(stderr,
               "study {}: stopped after {} with {} of {} runs done; continue with: neuroevo study {} --out {}\n",
               spec.name, took, rows, total, options.file.string(), plan.out.string());
    return 130;
  }
  if (failed > 0) {
    fmt::print(stderr, "study {}: {} runs failed; runs.csv holds the {} that finished\n", spec.name, failed, rows);
    return 1;
  }
  const int code = analyze(plan.out);
  if (code == 0)
    fmt::print("study {}: {} runs ({} here); report in {}, statistics in {}, figures in {}\n", spec.name, rows, took,
               (plan.out / "report.md").string(), (plan.out / "statistics.json").string(),
               (plan.out / "figures").string());
  return code;
}

}  // namespace neuroevo::cli
