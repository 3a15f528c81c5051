#include "neuroevo/host/runner.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/io.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/trajectory.hpp"

namespace neuroevo {

namespace {

constexpr const char* kCheckpointFormat = "neuroevo-checkpoint";
constexpr int kCheckpointVersion = 1;

std::filesystem::path output_folder(const ResolvedExperiment& r) {
  const auto& out = r.experiment.get_string("output");
  return out.empty() ? std::filesystem::path("results") / r.experiment.get_string("name") : std::filesystem::path(out);
}

// The experiment of one run: its own seed and runs = 1, so each run folder can be resumed alone.
ResolvedExperiment single_run(ResolvedExperiment r, std::uint64_t seed) {
  r.experiment.set("seed", static_cast<std::int64_t>(seed));
  r.experiment.set("runs", std::int64_t{1});
  return r;
}

// What a checkpoint must match to be resumed: everything that can change a result (not threads, batch width,
// output folder or display settings).
nlohmann::json identity_json(const ResolvedExperiment& r) {
  nlohmann::json experiment = r.experiment.to_json();
  for (const char* key : {"threads", "batch_width", "output", "progress_every", "checkpoint_every"})
    experiment.erase(key);
  nlohmann::json identity = {{"experiment", experiment},
                             {"task", r.task_name},
                             {"task_params", r.task.to_json()},
                             {"algorithm", r.algorithm_name},
                             {"algorithm_params", r.algorithm.to_json()}};
  if (r.action_levels != 0) identity["action_levels"] = r.action_levels;
  return identity;
}

// The task's test set and which of its points count in the generalization score.
struct TestSet {
  std::vector<Point> points;
  std::vector<std::uint8_t> counts;
  int counted = 0;
};

TestSet test_set(const Task& task) {
  TestSet t;
  if (const Starts* starts = task.starts()) t.points = starts->test_points();
  for (const Point& p : t.points) {
    t.counts.push_back(task.starts()->test_point_counts(p) ? 1 : 0);
    t.counted += t.counts.back();
  }
  return t;
}

}  // namespace

std::string run_identity(const ResolvedExperiment& r) {
  return identity_json(r).dump();
}

bool identity_matches(const std::string& stored, const ResolvedExperiment& r) {
  const nlohmann::json now = identity_json(r);
  if (stored == now.dump()) return true;
  nlohmann::json before = nlohmann::json::parse(stored, nullptr, false);
  if (!before.is_object()) return false;
  // A key its schema gained after the run was made, at its default here: a new option's default keeps the old
  // behaviour (docs/decisions.md), so the run is the same experiment.
  const std::array<std::pair<const char*, const Params*>, 3> sections{
      {{"experiment", &r.experiment}, {"task_params", &r.task}, {"algorithm_params", &r.algorithm}}};
  for (const auto& [name, params] : sections) {
    const auto it = before.find(name);
    if (it == before.end() || !it->is_object()) continue;
    for (const auto& [key, value] : now.at(name).items())
      if (!it->contains(key) && params->is_default(key)) (*it)[key] = value;
  }
  return before == now;
}

int load_checkpoint(const nlohmann::json& cp, const std::string& identity, Algorithm& algorithm, Evaluator& evaluator,
                    RunContext& ctx) {
  try {
    // Compared as JSON values: a version of another type is simply not equal.
    if (!cp.is_object() || cp.value("format", nlohmann::json()) != kCheckpointFormat ||
        cp.value("version", nlohmann::json()) != kCheckpointVersion)
      throw UsageError(fmt::format("not a neuroevo checkpoint of version {}", kCheckpointVersion));
    if (cp.at("identity").get<std::string>() != identity)
      throw UsageError("the checkpoint was written by a different config than the one it is resumed with");
    algorithm.load_state(cp.at("algorithm"), ctx);
    evaluator.load(cp.at("evaluator"));
    const int generation = json_int<int>(cp.at("generation"));
    if (generation < 0 || generation > algorithm.planned_generations())
      throw UsageError(fmt::format("generation {} is outside [0, {}]", generation, algorithm.planned_generations()));
    return generation;
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    throw UsageError(fmt::format("corrupt checkpoint: {}", e.what()));
  }
}

void check_continuation(const ResolvedExperiment& previous, const ResolvedExperiment& next, const Registry& registry,
                        const std::string& where) {
  auto before = identity_json(previous), now = identity_json(next);
  for (auto* j : {&before, &now}) {
    j->erase("algorithm");
    j->erase("algorithm_params");
    j->at("experiment").erase("name");
  }
  auto keys = [](const Params& p) {
    std::vector<std::string> k;
    for (const auto& [key, value] : p.values()) k.push_back(key);
    return k;
  };
  // The keys that differ, for the message ("task_params.max_steps", "experiment.seed").
  std::vector<std::string> differ;
  for (const auto& [section, value] : now.items()) {
    const auto was = before.find(section);
    if (was != before.end() && value.is_object() && was->is_object()) {
      for (const auto& [key, v] : value.items())
        if (!was->contains(key) || was->at(key) != v) differ.push_back(fmt::format("{}.{}", section, key));
    } else if (was == before.end() || *was != value) {
      differ.push_back(section);
    }
  }
  const bool same_keys = keys(previous.algorithm) == keys(next.algorithm);
  const bool accepted = same_keys && make_algorithm(next, registry)->continue_from(previous.algorithm);
  if (!differ.empty() || !accepted)
    throw UsageError(fmt::format(
        "{}: a run of algorithm '{}' cannot start from this run of '{}': {} (it must be the same experiment, with "
        "only the changes the algorithm accepts to continue a run, such as more levels)",
        where, next.algorithm_name, previous.algorithm_name,
        !differ.empty() ? fmt::format("{} differ", fmt::join(differ, ", "))
                        : std::string("the algorithm does not accept its parameters")));
}

namespace {

class SingleRun {
 public:
  SingleRun(const RunPlan& plan, const Registry& registry, RunObserver& observer, const std::atomic<bool>& stop,
            ClusterEpisodes* cluster)
      : plan_(plan),
        registry_(registry),
        resolved_(plan.config),
        previous_(plan.previous ? &*plan.previous : nullptr),
        dir_(plan.dir),
        settings_(resolved_.settings()),
        observer_(observer),
        stop_(stop),
        task_(make_task(resolved_, registry)),
        algorithm_(make_algorithm(resolved_, registry)),
        evaluator_(*task_, cluster != nullptr ? cluster->threads(settings_.threads) : settings_.threads,
                   settings_.batch_width),
        ctx_{*task_, evaluator_, settings_.seed},
        tests_(test_set(*task_)),
        cluster_(cluster) {
    if (cluster_ != nullptr) {
      cluster_->begin_run(resolved_);
      evaluator_.set_backend(cluster_);
    }
  }

  // Runs to the end (or until stopped). Returns true when the run finished.
  bool run(std::optional<int> stop_after, nlohmann::json& summary) {
    const bool resuming = plan_.resume;
    const std::string identity = run_identity(resolved_);
    int generation = 0;
    const bool changed = previous_ != nullptr && run_identity(*previous_) != identity;
    if (plan_.from) {
      // The finished run's log up to its checkpoint, then its state; a checkpoint here at once, so that a run stopped
      // from now on resumes from this folder alone.
      for (const char* log : {"generations.csv", "training_points.csv"}) {
        const auto source_log = *plan_.from / log;
        if (std::filesystem::exists(source_log)) write_file_atomic(dir_ / log, read_file(source_log));
      }
      bool finished = false;
      generation = restore(*plan_.from, run_identity(*previous_), true, finished);
      spdlog::info("{}: starting from {} at generation {}", dir_.string(), plan_.from->string(), generation);
      write_file_atomic(dir_ / "config.yaml", to_yaml(resolved_));
      checkpoint(identity, generation, wall_before_, false);
    } else if (resuming && std::filesystem::exists(dir_ / "checkpoint.json")) {
      bool finished = false;
      generation = restore(dir_, previous_ != nullptr ? run_identity(*previous_) : identity, changed, finished);
      if (finished && !changed) {
        spdlog::info("{}: the run is already finished", dir_.string());
        summary = read_json(dir_ / "summary.json", "summary");
        observer_.run_finished(summary, "", dir_);
        return true;
      }
      spdlog::info("{}: resuming at generation {}{}", dir_.string(), generation,
                   changed ? " with the changed parameters" : "");
    } else {
      if (changed)
        throw UsageError(fmt::format("{}: --set with --resume needs a checkpoint to continue from", dir_.string()));
      algorithm_->initialize(ctx_);
      if (resuming) {  // killed before its first checkpoint
        std::filesystem::remove(dir_ / "generations.csv");
        std::filesystem::remove(dir_ / "training_points.csv");
      }
    }
    if (!plan_.from && (!resuming || changed)) write_file_atomic(dir_ / "config.yaml", to_yaml(resolved_));

    const int planned = algorithm_->planned_generations();
    const int first_generation = generation;
    observer_.run_started(plan_, generation, planned);
    const auto evaluations_at_start = evaluator_.counts().evaluations;
    const auto started = std::chrono::steady_clock::now();
    const int checkpoint_every = settings_.checkpoint_every;
    bool stopped = false;
    while (generation < planned && !algorithm_->finished_early()) {
      const GenerationReport report = algorithm_->run_generation(ctx_, generation);
      ++generation;
      check_solution();
      std::optional<int> champion_test;
      if (settings_.test_every > 0 && generation % settings_.test_every == 0) champion_test = champion_test_solved();
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      log_generation(generation, report, champion_test, wall_before_ + elapsed);
      if (settings_.points_every > 0 && generation % settings_.points_every == 0) log_points(generation);
      const auto evaluated = static_cast<double>(evaluator_.counts().evaluations - evaluations_at_start);
      observer_.generation_done(generation, report, elapsed > 0 ? evaluated / elapsed : 0.0);
      const bool stop = stop_.load() || (stop_after && generation >= *stop_after);
      if (stop || generation % checkpoint_every == 0) checkpoint(identity, generation, wall_before_ + elapsed, false);
      if (stop && generation < planned && !algorithm_->finished_early()) {
        stopped = true;
        break;
      }
    }
    const double wall =
        wall_before_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (cluster_ != nullptr && generation > first_generation) report_traffic(generation - first_generation);
    if (stopped) {
      observer_.run_interrupted(dir_);
      return false;
    }
    summary = finish(generation, wall);
    checkpoint(identity, generation, wall, true);
    observer_.run_finished(summary, headline_, dir_);
    return true;
  }

 private:
  // Loads the checkpoint in `folder` (this run's, or the finished run it starts from), which must have been written
  // with `identity`. With `changed` the run continues with the new parameters, which the algorithm must accept.
  int restore(const std::filesystem::path& folder, const std::string& identity, bool changed, bool& finished) {
    const auto file = folder / "checkpoint.json";
    const nlohmann::json cp = read_json(file, "checkpoint");
    try {
      // A checkpoint written before a new key was added (at its default here) resumes as the same run.
      const ResolvedExperiment& made_by = previous_ != nullptr ? *previous_ : resolved_;
      const bool compatible = cp.is_object() && cp.contains("identity") && cp.at("identity").is_string() &&
                              identity_matches(cp.at("identity").get<std::string>(), made_by);
      const int generation = load_checkpoint(cp, compatible ? cp.at("identity").get<std::string>() : identity,
                                             *algorithm_, evaluator_, ctx_);
      finished = cp.value("finished", false);
      if (plan_.from) {
        if (!finished)
          throw UsageError(fmt::format("{}: the run has not finished (continue it with --resume {} first)",
                                       folder.string(), folder.string()));
        check_continuation(*previous_, resolved_, registry_, folder.string());
        if (!algorithm_->continue_from(previous_->algorithm))
          throw UsageError(
              fmt::format("{}: algorithm '{}' cannot continue this run", folder.string(), resolved_.algorithm_name));
      } else if (changed) {
        auto before = identity_json(*previous_), now = identity_json(resolved_);
        before.erase("algorithm_params");
        now.erase("algorithm_params");
        if (before != now || !algorithm_->continue_from(previous_->algorithm))
          throw UsageError(
              fmt::format("{}: a resumed run cannot change these keys (algorithm '{}' accepts only "
                          "changes that continue the same run, such as more levels)",
                          dir_.string(), resolved_.algorithm_name));
      }
      wall_before_ = cp.at("wall_seconds").get<double>();
      truncate_log(generation);
      return generation;
    } catch (const UsageError& e) {
      const std::string what = e.what();
      throw UsageError(what.starts_with(folder.string()) ? what : fmt::format("{}: {}", file.string(), what));
    } catch (const std::exception& e) {
      throw UsageError(fmt::format("{}: corrupt checkpoint: {}", file.string(), e.what()));
    }
  }

  // What rank 0 sent and received over MPI for these generations (stderr; docs/performance.md reads it).
  void report_traffic(int generations) const {
    const ClusterTraffic& t = cluster_->traffic();
    const auto per = [&](std::uint64_t bytes) { return static_cast<double>(bytes) / generations; };
    const auto ms = [&](double seconds) { return 1000.0 * seconds / generations; };
    spdlog::info(
        "{}: {} ranks × {} threads; per generation {:.0f} bytes of candidates, {:.0f} of points and {:.0f} of "
        "outcomes in {:.1f} work messages ({:.1f} pieces, {:.1f} episodes); rank 0 spent {:.2f} ms sending, {:.2f} ms "
        "on its own share and {:.2f} ms waiting for the others",
        dir_.string(), cluster_->ranks(), evaluator_.threads(), per(t.candidate_bytes), per(t.point_bytes),
        per(t.outcome_bytes), per(t.requests), per(t.pieces), per(t.episodes), ms(t.send_seconds), ms(t.local_seconds),
        ms(t.wait_seconds));
  }

  // docs/design.md §2 evaluations_to_solve: the evaluator sees solving outcomes on the success point among the training
  // points; a champion that solves it without that point being in the sample, or that passes a task's goal test of its
  // own (Task::solves), is caught here, once per generation (diagnostic episodes, not counted in `episodes`).
  void check_solution() {
    if (!evaluator_.counts().evaluations_to_solve && task_->has_goal() && champion_solves())
      evaluator_.record_solution();
  }

  // Task::solves for the champion. When the goal is the success point's episode, the evaluator's outcome for the
  // champion's id on that point is taken if it holds one (a training point usually is the success point): the same
  // outcome a replay would give, without the replay (for the Markov double pole the solving champion's replay was
  // 100 000 decisions, a fifth of a run).
  bool champion_solves() const {
    const Policy& champion = algorithm_->champion();
    if (!task_->goal_is_success_point()) return task_->solves(champion);
    const Point start = *task_->success_point();
    const Policy* p = &champion;
    const auto id = algorithm_->champion_id();
    return evaluator_
        .judge(std::span<const Policy* const>(&p, 1), std::span<const Point>(&start, 1),
               id ? std::span<const std::uint64_t>(&*id, 1) : std::span<const std::uint64_t>())
        .front()
        .solved;
  }

  // pictures.json: the pictures the task declares, each with its script's path (beside the plug-in's file; for a
  // built-in task in share/neuroevo/pictures of an installed neuroevo, else in the source tree's scripts/pictures).
  void write_pictures() {
    const auto pictures = task_->pictures();
    if (pictures.empty()) return;
    const std::string& origin = registry_.task(resolved_.task_name).origin;
    std::filesystem::path folder;
    if (origin != "built-in") {
      folder = std::filesystem::path(origin).parent_path();
    } else {
      std::error_code ec;
      const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
      const auto installed = exe.parent_path().parent_path() / "share" / "neuroevo" / "pictures";
      folder = !ec && std::filesystem::is_directory(installed)
                   ? installed
                   : std::filesystem::path(NEUROEVO_SOURCE_DIR) / "scripts" / "pictures";
    }
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : pictures)
      list.push_back({{"file", p.file}, {"script", std::filesystem::absolute(folder / p.script).string()}});
    write_json_atomic(dir_ / "pictures.json", list);
  }

  // The champion's outcome on every test point (diagnostic episodes: not in the counts, never used for selection).
  std::vector<Outcome> champion_test() const {
    const Policy* champion = &algorithm_->champion();
    const auto id = algorithm_->champion_id();
    return evaluator_.judge(std::span<const Policy* const>(&champion, 1), tests_.points,
                            id ? std::span<const std::uint64_t>(&*id, 1) : std::span<const std::uint64_t>());
  }

  // The counted test points the champion solves.
  int champion_test_solved() const { return counted_solved(champion_test()); }

  int counted_solved(const std::vector<Outcome>& outcomes) const {
    int solved = 0;
    for (std::size_t k = 0; k < outcomes.size(); ++k) solved += (outcomes[k].solved && tests_.counts[k] != 0) ? 1 : 0;
    return solved;
  }

  // champion_test.csv: per test point its values (named by Starts::point_names), whether it counts, and the
  // champion's outcome; summary.json's test_count and test_solved (every test point); a headline line.
  void write_champion_test(const std::vector<Outcome>& outcomes, nlohmann::json& s) {
    std::size_t width = 0;
    for (const Point& p : tests_.points) width = std::max(width, p.values.size());
    auto names = task_->starts()->point_names();
    for (std::size_t j = names.size(); j < width; ++j) names.push_back(fmt::format("v{}", j));
    names.resize(width);
    Table table{names, {}};
    for (const char* c : {"counts", "solved", "steps", "fitness"}) table.columns.emplace_back(c);
    // A policy tree also says which lower host took most of each episode's decisions (trajectory.hpp, decided_by).
    const Table decided = decided_by(*task_, algorithm_->champion(), tests_.points);
    table.columns.insert(table.columns.end(), decided.columns.begin(), decided.columns.end());
    int solved = 0;
    for (std::size_t k = 0; k < tests_.points.size(); ++k) {
      std::vector<double> row(width, std::numeric_limits<double>::quiet_NaN());
      std::copy(tests_.points[k].values.begin(), tests_.points[k].values.end(), row.begin());
      const Outcome& o = outcomes[k];
      row.insert(row.end(), {static_cast<double>(tests_.counts[k]), o.solved ? 1.0 : 0.0, static_cast<double>(o.steps),
                             o.fitness});
      row.insert(row.end(), decided.rows[k].begin(), decided.rows[k].end());
      table.rows.push_back(std::move(row));
      solved += o.solved ? 1 : 0;
    }
    std::ostringstream csv;
    write_csv(csv, table);
    write_file_atomic(dir_ / "champion_test.csv", csv.str());
    s["test_count"] = tests_.points.size();
    s["test_solved"] = solved;
    test_headline_ = fmt::format("test set: {}/{} starts solved, {}/{} of those that count", solved,
                                 tests_.points.size(), counted_solved(outcomes), tests_.counted);
  }

  // Generalization read three ways: the champion's count of counted test points solved, the mean count
  // over the final population, and the union over it (points solved by at least one member); plus, per test point,
  // how many members solve it (population_test.csv).
  void judge_population(nlohmann::json& s) {
    if (tests_.points.empty()) return;
    const auto members = algorithm_->population();
    const auto champion = champion_test();
    write_champion_test(champion, s);
    s["test_counted"] = tests_.counted;
    s["test_champion_solved"] = counted_solved(champion);
    if (members.empty()) return;
    std::vector<const Policy*> policies;
    policies.reserve(members.size());
    for (const auto& m : members) policies.push_back(m.get());
    auto ids = algorithm_->population_ids();
    if (ids.size() != policies.size()) ids.clear();
    const auto outcomes = evaluator_.judge(policies, tests_.points, ids);
    const std::size_t n = tests_.points.size();
    std::vector<int> solved_by(n, 0);
    long total = 0;
    for (std::size_t i = 0; i < policies.size(); ++i)
      for (std::size_t k = 0; k < n; ++k)
        if (outcomes[i * n + k].solved) {
          ++solved_by[k];
          total += tests_.counts[k];
        }
    int union_solved = 0;
    Table table{{"point", "counts", "solved_by"}, {}};
    for (std::size_t k = 0; k < n; ++k) {
      union_solved += (solved_by[k] > 0 && tests_.counts[k] != 0) ? 1 : 0;
      table.rows.push_back(
          {static_cast<double>(k), static_cast<double>(tests_.counts[k]), static_cast<double>(solved_by[k])});
    }
    s["test_population_size"] = policies.size();
    s["test_population_mean_solved"] = static_cast<double>(total) / static_cast<double>(policies.size());
    s["test_population_union_solved"] = union_solved;
    std::ostringstream csv;
    write_csv(csv, table);
    write_file_atomic(dir_ / "population_test.csv", csv.str());
  }

  // Keeps the header and the rows of generations up to the checkpoint (later rows are redone).
  void truncate_log(int generation) {
    const auto file = dir_ / "generations.csv";
    if (!std::filesystem::exists(file)) return;
    std::istringstream in(read_file(file));
    std::string line;
    std::string kept;
    int row = 0;
    while (std::getline(in, line)) {
      if (row++ > generation) break;
      kept += line + "\n";
    }
    write_file_atomic(file, kept);
    header_written_ = row > 0;
    // training_points.csv: the rows of generations up to the checkpoint.
    const auto points_file = dir_ / "training_points.csv";
    if (!std::filesystem::exists(points_file)) return;
    std::istringstream points_in(read_file(points_file));
    std::string points_kept;
    bool header = true;
    while (std::getline(points_in, line)) {
      if (!header && std::stol(line.substr(0, line.find(','))) > generation) break;
      header = false;
      points_kept += line + "\n";
    }
    write_file_atomic(points_file, points_kept);
  }

  // Appends the training points after `generation` to training_points.csv (experiment.points_every).
  void log_points(int generation) {
    const auto points = algorithm_->training_points();
    if (points.empty()) return;
    const auto file = dir_ / "training_points.csv";
    std::string text;
    if (!std::filesystem::exists(file) || std::filesystem::file_size(file) == 0) {
      text = "generation,point";
      for (std::size_t i = 0; i < points.front().values.size(); ++i) text += fmt::format(",v{}", i);
      text += '\n';
    }
    for (std::size_t k = 0; k < points.size(); ++k) {
      text += fmt::format("{},{}", generation, k);
      for (const double v : points[k].values) text += fmt::format(",{}", v);
      text += '\n';
    }
    append_to_file(file, text);
  }

  // The training points' spread columns: how many distinct points, the share of the test set they cover
  // (Starts::coverage_radius) and the task's own measures (Starts::spread). None without start points.
  std::vector<std::pair<std::string, double>> point_spread() const {
    const Starts* starts = task_->starts();
    if (starts == nullptr) return {};
    const auto points = algorithm_->training_points();
    if (points.empty()) return {};
    std::vector<std::pair<std::string, double>> columns{
        {"points_distinct", static_cast<double>(distinct_points(points))}};
    if (const auto coverage = test_coverage(*starts, points)) columns.emplace_back("points_test_coverage", *coverage);
    for (auto& column : starts->spread(points)) columns.push_back(std::move(column));
    return columns;
  }

  void log_generation(int generation, const GenerationReport& r, std::optional<int> champion_test, double wall) {
    const auto file = dir_ / "generations.csv";
    std::string text;
    const auto spread = point_spread();
    if (!header_written_ && (!std::filesystem::exists(file) || std::filesystem::file_size(file) == 0)) {
      text = "generation,evaluations,episodes,simulation_steps,best_fitness,mean_fitness,champion_fitness";
      for (const auto& [name, value] : r.extra) text += ',' + name;
      for (const auto& [name, value] : spread) text += ',' + name;
      if (settings_.test_every > 0) text += ",champion_test_solved";
      text += ",wall_seconds\n";
    }
    const auto& c = evaluator_.counts();
    text += fmt::format("{},{},{},{},{},{},{}", generation, c.evaluations, c.episodes, c.simulation_steps,
                        r.best_fitness, r.mean_fitness, algorithm_->champion_fitness());
    for (const auto& [name, value] : r.extra) text += fmt::format(",{}", value);
    for (const auto& [name, value] : spread) text += fmt::format(",{}", value);
    if (settings_.test_every > 0) text += ',' + (champion_test ? std::to_string(*champion_test) : std::string());
    text += fmt::format(",{:.3f}\n", wall);
    // One write per row: a failed write leaves at most a partial last row, which a resume drops with every row
    // after the checkpoint.
    append_to_file(file, text);
    header_written_ = true;
  }

  void checkpoint(const std::string& identity, int generation, double wall, bool finished) {
    nlohmann::json cp = {
        {"format", kCheckpointFormat}, {"version", kCheckpointVersion},         {"finished", finished},
        {"identity", identity},        {"config", to_yaml(resolved_)},          {"generation", generation},
        {"wall_seconds", wall},        {"algorithm", algorithm_->save_state()}, {"evaluator", evaluator_.save()}};
    write_file_atomic(dir_ / "checkpoint.json", cp.dump() + "\n");
  }

  nlohmann::json finish(int generation, double wall) {
    const Policy& champion = algorithm_->champion();
    write_json_atomic(dir_ / "champion.json", champion.to_json());
    for (const auto& [name, content] : algorithm_->artifacts()) write_file_atomic(dir_ / name, content);
    const auto& c = evaluator_.counts();
    nlohmann::json s = {{"algorithm", resolved_.algorithm_name},
                        {"task", resolved_.task_name},
                        {"seed", settings_.seed},
                        {"generations", generation},
                        {"levels", 1},  // flat algorithms; a hierarchical one reports its own in summary_fields
                        {"evaluations", c.evaluations},
                        {"episodes", c.episodes},
                        {"simulation_steps", c.simulation_steps},
                        {"wall_seconds", wall},
                        {"champion_fitness", algorithm_->champion_fitness()}};
    if (task_->has_goal()) {
      s["solved"] = champion_solves();
      s["evaluations_to_solve"] =
          c.evaluations_to_solve ? nlohmann::json(*c.evaluations_to_solve) : nlohmann::json(nullptr);
    }
    const TaskReport report = task_->report(champion);
    for (const auto& [name, table] : report.tables) {
      std::ostringstream csv;
      write_csv(csv, table);
      write_file_atomic(dir_ / (name + ".csv"), csv.str());
    }
    for (const auto& [k, v] : report.metrics.items()) s[k] = v;
    judge_population(s);
    const nlohmann::json extra = algorithm_->summary_fields();
    for (const auto& [k, v] : extra.items()) s[k] = v;
    write_pictures();
    write_json_atomic(dir_ / "summary.json", s);
    headline_ = report.headline;
    if (!test_headline_.empty()) headline_ += (headline_.empty() ? "" : "\n") + test_headline_;
    return s;
  }

  const RunPlan& plan_;
  const Registry& registry_;
  const ResolvedExperiment& resolved_;
  const ResolvedExperiment* previous_;
  std::filesystem::path dir_;
  ExperimentSettings settings_;
  RunObserver& observer_;
  const std::atomic<bool>& stop_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Algorithm> algorithm_;
  Evaluator evaluator_;
  RunContext ctx_;
  TestSet tests_;
  ClusterEpisodes* cluster_;
  double wall_before_ = 0.0;
  bool header_written_ = false;
  std::string headline_;
  std::string test_headline_;
};

// The config a finished run (--from DIR) was made with: its checkpoint's copy.
ExperimentConfig source_config(const std::filesystem::path& dir) {
  const auto cp_file = dir / "checkpoint.json";
  if (!std::filesystem::exists(cp_file))
    throw UsageError(fmt::format("--from {}: not a run folder with a checkpoint", dir.string()));
  const auto cp = read_json(cp_file, "checkpoint");
  if (!cp.is_object() || !cp.contains("config") || !cp.at("config").is_string())
    throw UsageError(fmt::format("{}: corrupt checkpoint: no config", cp_file.string()));
  if (!cp.value("finished", false))
    throw UsageError(fmt::format("--from {}: the run has not finished (continue it with --resume {} first)",
                                 dir.string(), dir.string()));
  return parse_experiment_config(cp.at("config").get<std::string>(), cp_file);
}

}  // namespace

ExperimentPlan plan_experiment(const RunOptions& options, const Registry& registry) {
  ExperimentConfig config;
  std::optional<ExperimentConfig> previous;  // resuming with --set: the config the run was written with
  const bool resuming = options.resume.has_value();
  if (resuming && options.from) throw UsageError("--resume and --from: give one");
  if (resuming) {
    if (!options.config.empty() || options.config_text || options.seed || options.out)
      throw UsageError(
          "--resume continues a run with the config it was started with: give no CONFIG, --seed or --out "
          "(--threads is allowed: it never changes a result; --set only for changes the algorithm accepts)");
    const auto cfg = *options.resume / "config.yaml";
    if (!std::filesystem::exists(cfg))
      throw UsageError(fmt::format("{}: not a run folder (there is no config.yaml)", options.resume->string()));
    // The checkpoint carries the config it was written with (the source of truth; config.yaml is its readable
    // copy, and may be newer by a moment when a continued run was stopped before its first new checkpoint).
    config = load_experiment_config(cfg);
    if (const auto cp = *options.resume / "checkpoint.json"; std::filesystem::exists(cp)) {
      const auto j = read_json(cp, "checkpoint");
      if (j.is_object() && j.contains("config") && j.at("config").is_string())
        config = parse_experiment_config(j.at("config").get<std::string>(), cp);
    }
    config.experiment["output"] = GivenValue{options.resume->string(), "--resume"};
    if (!options.sets.empty()) {
      previous = config;
      for (const auto& s : options.sets) apply_override(config, s);
    }
  } else {
    if (options.config_text) {
      config = parse_experiment_config(*options.config_text, options.config.empty() ? "<config>" : options.config);
    } else {
      if (options.config.empty()) throw UsageError("run: give a CONFIG.yaml (or --resume DIR)");
      config = load_experiment_config(options.config);
    }
    for (const auto& s : options.sets) apply_override(config, s);
    if (options.seed) config.experiment["seed"] = GivenValue{std::to_string(*options.seed), "--seed"};
    if (options.out) config.experiment["output"] = GivenValue{options.out->string(), "--out"};
    if (options.from) previous = source_config(*options.from);
  }
  if (options.threads) config.experiment["threads"] = GivenValue{std::to_string(*options.threads), "--threads"};

  ExperimentPlan plan;
  plan.config = resolve_experiment(config, registry);
  std::optional<ResolvedExperiment> resolved_previous;
  if (previous) resolved_previous = resolve_experiment(*previous, registry);
  plan.out = output_folder(plan.config);
  plan.resume = resuming;
  plan.stop_after = options.stop_after;
  // Build the plug-ins and initialize the algorithm on the task once before anything is written (no episode runs):
  // a parameter combination or a task the algorithm rejects fails here, with the output folder untouched.
  {
    auto task = make_task(plan.config, registry);
    auto algorithm = make_algorithm(plan.config, registry);
    Evaluator trial(*task, 1);
    RunContext ctx{*task, trial, plan.config.settings().seed};
    algorithm->initialize(ctx);
    if (plan.config.settings().test_every > 0 && test_set(*task).points.empty())
      throw UsageError(fmt::format("experiment.test_every: task '{}' has no test set to judge the champion on",
                                   plan.config.task_name));
  }
  FolderLock::refuse_if_held(plan.out);
  if (!resuming && folder_has_files(plan.out))
    throw UsageError(
        fmt::format("output folder {} already holds files: choose another with --out, or continue that "
                    "run with --resume {}",
                    plan.out.string(), plan.out.string()));

  const ExperimentSettings settings = plan.config.settings();
  plan.several = settings.runs > 1;
  if (plan.several && previous)
    throw UsageError(fmt::format("--resume {} with --set: continue the runs one by one (--resume {}/run-000 ...)",
                                 plan.out.string(), plan.out.string()));
  if (options.from) {
    if (plan.several) throw UsageError("--from: experiment.runs must be 1 (a run starts from one finished run)");
    if (std::filesystem::weakly_canonical(*options.from) == std::filesystem::weakly_canonical(plan.out))
      throw UsageError(fmt::format("--from {}: give another --out for the new run", options.from->string()));
    check_continuation(*resolved_previous, plan.config, registry, options.from->string());
  }
  if (!plan.several) {
    plan.runs.push_back({plan.out, plan.config, resolved_previous, resuming, options.from});
    return plan;
  }
  for (int i = 0; i < settings.runs; ++i) {
    const auto dir = plan.out / fmt::format("run-{:03}", i);
    const auto seed = settings.seed + static_cast<std::uint64_t>(i);
    plan.runs.push_back(
        {dir, single_run(plan.config, seed), std::nullopt, resuming && folder_has_files(dir), std::nullopt});
  }
  return plan;
}

RunOutcome run_experiment(const ExperimentPlan& plan, const Registry& registry, RunObserver& observer,
                          const std::atomic<bool>& stop, ClusterEpisodes* cluster) {
  RunOutcome outcome;
  outcome.out_dir = plan.out;
  std::filesystem::create_directories(plan.out);
  const FolderLock lock(plan.out, "neuroevo run");
  if (plan.several && !plan.resume) write_file_atomic(plan.out / "config.yaml", to_yaml(plan.config));
  nlohmann::json all = nlohmann::json::array();
  for (const RunPlan& run : plan.runs) {
    std::filesystem::create_directories(run.dir);
    SingleRun single(run, registry, observer, stop, cluster);
    nlohmann::json summary;
    if (!single.run(plan.stop_after, summary)) {
      outcome.interrupted = true;
      return outcome;
    }
    all.push_back(summary);
    outcome.summary = summary;
  }
  if (plan.several) {
    outcome.summary = {{"runs", all}};
    write_json_atomic(plan.out / "runs.json", outcome.summary);
  }
  return outcome;
}

}  // namespace neuroevo
