// One conformance check for every registered plug-in (OpenSpiel / Gymnasium env-checker style): every task, built-in
// or loaded at run time, and every algorithm go through the same checks. A new plug-in is covered by registering it.
#include <gtest/gtest.h>

#include "neuroevo/plugin.hpp"
#include "neuroevo/registry.hpp"
#include "support/cli.hpp"

using namespace neuroevo;

namespace {

Registry& registry_with_plugins() {
  static bool loaded = false;
  if (!loaded) {
    load_plugin(test::plugin_path("line_walk"), Registry::global());
    loaded = true;
  }
  return Registry::global();
}

std::unique_ptr<Task> make(const TaskEntry& e) {
  return e.create(e.schema.defaults());
}

// Plays pseudo-random actions (a fixed function of lane and time) and records everything observable.
struct Playthrough {
  std::vector<double> observations;
  std::vector<double> rewards;
  std::vector<Outcome> outcomes;
  int decisions = 0;
};

// Lane i plays as lane i + first_lane would in a bigger batch.
Playthrough play(const Task& task, std::span<const Point> points, std::size_t first_lane = 0) {
  Playthrough p;
  auto batch = task.start(points);
  EXPECT_EQ(batch->lanes(), static_cast<int>(points.size()));
  std::vector<int> actions(points.size());
  Observations outputs = Observations::Zero(static_cast<Eigen::Index>(points.size()), task.num_actions());
  while (batch->any_active()) {
    const auto& obs = batch->observations();
    EXPECT_EQ(obs.rows(), batch->lanes());
    EXPECT_EQ(obs.cols(), task.observation_size());
    std::vector<std::uint8_t> was_active(batch->active().begin(), batch->active().end());
    const Observations before = obs;
    for (std::size_t i = 0; i < actions.size(); ++i) {
      const std::size_t lane = i + first_lane, t = static_cast<std::size_t>(p.decisions);
      const std::size_t pseudo = lane * 7 + t * 3 + lane * t;
      actions[i] = static_cast<int>(pseudo % static_cast<std::size_t>(task.num_actions()));
      for (int k = 0; k < task.num_actions(); ++k)
        outputs(static_cast<Eigen::Index>(i), k) =
            static_cast<double>((pseudo + static_cast<std::size_t>(k)) % 11) / 10.0;
    }
    if (task.continuous_actions())
      batch->step_continuous(outputs);
    else
      batch->step(actions);
    ++p.decisions;
    for (int lane = 0; lane < batch->lanes(); ++lane) {
      if (was_active[static_cast<std::size_t>(lane)] == 0) {
        // finished lanes never change
        EXPECT_TRUE((batch->observations().row(lane) == before.row(lane)).all());
        continue;
      }
      const double r = batch->last_reward(lane);
      EXPECT_GE(r, task.min_reward());
      EXPECT_LE(r, task.max_reward());
      p.rewards.push_back(r);
      for (int j = 0; j < obs.cols(); ++j) {
        EXPECT_TRUE(std::isfinite(batch->observations()(lane, j)));
        p.observations.push_back(batch->observations()(lane, j));
      }
    }
    if (p.decisions > task.max_steps()) {
      ADD_FAILURE() << "episodes did not end by max_steps = " << task.max_steps();
      break;
    }
  }
  for (int lane = 0; lane < batch->lanes(); ++lane) {
    const Outcome o = batch->outcome(lane);
    EXPECT_GE(o.steps, 1);
    EXPECT_LE(o.steps, task.max_steps());
    EXPECT_GE(o.fitness, task.min_reward());
    EXPECT_LE(o.fitness, task.max_reward());
    p.outcomes.push_back(o);
  }
  return p;
}

}  // namespace

TEST(Conformance, EveryTask) {
  auto& r = registry_with_plugins();
  ASSERT_GE(r.tasks().size(), 4u);  // three Acrobot variants and the plug-in fixture
  for (const auto& [name, entry] : r.tasks()) {
    SCOPED_TRACE("task " + name);
    EXPECT_FALSE(entry.summary.empty());
    for (const auto& spec : entry.schema.specs()) EXPECT_FALSE(spec.doc.empty()) << spec.key;
    const auto task = make(entry);
    ASSERT_GT(task->observation_size(), 0);
    if (task->continuous_actions()) {
      ASSERT_GT(task->num_actions(), 0);
    } else {
      ASSERT_GT(task->num_actions(), 1);
      EXPECT_EQ(task->action_values().size(), static_cast<std::size_t>(task->num_actions()));
    }
    EXPECT_EQ(task->observation_names().size(), static_cast<std::size_t>(task->observation_size()));
    ASSERT_GT(task->max_steps(), 0);

    Rng rng(17);
    std::vector<Point> points;
    points.reserve(16);
    for (int i = 0; i < 6; ++i) points.push_back(task->initial_point(rng));
    for (int i = 0; i < 3; ++i) points.push_back(task->offspring_point(points, rng));
    for (const auto& t : task->test_points()) points.push_back(t);
    if (auto s = task->success_point()) points.push_back(*s);

    const Playthrough a = play(*task, points);
    const Playthrough b = play(*task, points);  // reset determinism: the same starts and actions, the same episode
    EXPECT_EQ(a.observations, b.observations);
    EXPECT_EQ(a.rewards, b.rewards);
    EXPECT_EQ(a.outcomes, b.outcomes);
    // A lane behaves the same alone as in a batch.
    const Playthrough alone = play(*task, std::span<const Point>(points).subspan(2, 1), 2);
    EXPECT_EQ(alone.outcomes.front(), a.outcomes[2]);
  }
}

TEST(Conformance, EveryAlgorithmOnATinyTaskIsDeterministicAcrossThreads) {
  auto& r = registry_with_plugins();
  const auto& line = r.task("line_walk");
  const auto task = line.create(line.schema.defaults());
  for (const auto& [name, entry] : r.algorithms()) {
    SCOPED_TRACE("algorithm " + name);
    EXPECT_FALSE(entry.summary.empty());
    for (const auto& spec : entry.schema.specs()) EXPECT_FALSE(spec.doc.empty()) << spec.key;
    nlohmann::json states[2];
    nlohmann::json champions[2];
    std::uint64_t evaluations[2] = {0, 0};
    for (int t = 0; t < 2; ++t) {
      Evaluator ev(*task, t + 1);
      RunContext ctx{*task, ev, 12345};
      auto algorithm = entry.create(entry.schema.defaults());
      algorithm->initialize(ctx);
      ASSERT_GT(algorithm->planned_generations(), 0);
      for (int g = 0; g < 3; ++g) {
        const auto report = algorithm->run_generation(ctx, g);
        EXPECT_TRUE(std::isfinite(report.best_fitness));
      }
      EXPECT_GT(ev.counts().evaluations, 0u);
      EXPECT_EQ(algorithm->champion().observation_size(), task->observation_size());
      EXPECT_EQ(algorithm->champion().num_actions(), task->num_actions());
      states[t] = algorithm->save_state();
      champions[t] = algorithm->champion().to_json();
      evaluations[t] = ev.counts().evaluations;
      // The champion reloads through the registry and acts the same.
      const auto reloaded = r.load_policy(nlohmann::json::parse(champions[t].dump()));
      const auto pts = task->test_points();
      EXPECT_EQ(run_episodes(*task, *reloaded, pts), run_episodes(*task, algorithm->champion(), pts));
    }
    EXPECT_EQ(states[0], states[1]);
    EXPECT_EQ(champions[0], champions[1]);
    EXPECT_EQ(evaluations[0], evaluations[1]);
  }
}
