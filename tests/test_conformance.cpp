// One conformance check for every registered plug-in (OpenSpiel / Gymnasium env-checker style): every task, built-in
// or loaded at run time, and every algorithm go through the same checks. A new plug-in is covered by registering it.
#include <gtest/gtest.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/host/discretize.hpp"
#include "neuroevo/registry.hpp"
#include "support/registry.hpp"

using namespace neuroevo;

namespace {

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
  const ActionSpace space = task.action_space();
  const auto [lo, hi] = task.fitness_range();
  auto batch = task.start(points);
  EXPECT_EQ(batch->lanes(), static_cast<int>(points.size()));
  // Every observation, the first included, lies within the task's declared bounds (Gymnasium's Box contains).
  const ObservationBounds bounds = task.observation_bounds();
  const auto within = [&](const char* when) {
    const auto& o = batch->observations();
    for (int lane = 0; lane < batch->lanes(); ++lane)
      for (int j = 0; j < o.cols(); ++j) {
        const auto d = static_cast<std::size_t>(j);
        EXPECT_TRUE(o(lane, j) >= bounds.low[d] && o(lane, j) <= bounds.high[d])
            << when << ": lane " << lane << " observation " << j << " = " << o(lane, j) << " outside [" << bounds.low[d]
            << ", " << bounds.high[d] << "]";
      }
  };
  within("at the start");
  ActionBatch actions(space, batch->lanes());
  while (batch->any_active()) {
    const auto& obs = batch->observations();
    EXPECT_EQ(obs.rows(), batch->lanes());
    EXPECT_EQ(obs.cols(), task.observation_size());
    std::vector<std::uint8_t> was_active(batch->active().begin(), batch->active().end());
    const Observations before = obs;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::size_t lane = i + first_lane, t = static_cast<std::size_t>(p.decisions);
      const std::size_t pseudo = lane * 7 + t * 3 + lane * t;
      if (space.is_discrete()) {
        actions.index[i] = static_cast<int>(pseudo % static_cast<std::size_t>(space.size()));
        continue;
      }
      for (int k = 0; k < space.size(); ++k) {  // anywhere in the box, its bounds included
        const auto d = static_cast<std::size_t>(k);
        const double u = static_cast<double>((pseudo + d) % 11) / 10.0;
        actions.values(static_cast<Eigen::Index>(i), k) = space.low[d] + (space.high[d] - space.low[d]) * u;
      }
    }
    batch->step(actions);
    ++p.decisions;
    within("after a decision");
    for (int lane = 0; lane < batch->lanes(); ++lane) {
      if (was_active[static_cast<std::size_t>(lane)] == 0) {
        // finished lanes never change
        EXPECT_TRUE((batch->observations().row(lane) == before.row(lane)).all());
        continue;
      }
      const double r = batch->last_reward(lane);
      EXPECT_GE(r, lo);
      EXPECT_LE(r, hi);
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
    EXPECT_GE(o.fitness, lo);
    EXPECT_LE(o.fitness, hi);
    p.outcomes.push_back(o);
  }
  return p;
}

void check_task(const Task& task) {
  ASSERT_GT(task.observation_size(), 0);
  const ActionSpace space = task.action_space();
  if (space.is_discrete()) {
    ASSERT_GT(space.size(), 1);
    EXPECT_TRUE(space.low.empty() && space.high.empty());
  } else {
    ASSERT_GT(space.size(), 0);
    EXPECT_TRUE(space.labels.empty());
    for (int k = 0; k < space.size(); ++k)
      EXPECT_LE(space.low[static_cast<std::size_t>(k)], space.high[static_cast<std::size_t>(k)]);
  }
  EXPECT_EQ(task.observation_names().size(), static_cast<std::size_t>(task.observation_size()));
  const ObservationBounds bounds = task.observation_bounds();
  ASSERT_EQ(bounds.low.size(), static_cast<std::size_t>(task.observation_size()));
  ASSERT_EQ(bounds.high.size(), static_cast<std::size_t>(task.observation_size()));
  for (std::size_t j = 0; j < bounds.low.size(); ++j) EXPECT_LE(bounds.low[j], bounds.high[j]);
  ASSERT_GT(task.max_steps(), 0);

  std::vector<Point> points;
  if (const Starts* starts = task.starts()) {
    Rng rng(17);
    for (int i = 0; i < 6; ++i) points.push_back(starts->initial_point(rng));
    for (int i = 0; i < 3; ++i) points.push_back(starts->offspring_point(points, rng));
    for (const auto& t : starts->test_points()) points.push_back(t);
  } else {
    points.assign(3, Point{});  // a task without starts runs every episode from its own start
  }
  if (auto s = task.success_point()) points.push_back(*s);

  const Playthrough a = play(task, points);
  const Playthrough b = play(task, points);  // reset determinism: the same starts and actions, the same episode
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.outcomes, b.outcomes);
  // A lane behaves the same alone as in a batch.
  const Playthrough alone = play(task, std::span<const Point>(points).subspan(2, 1), 2);
  EXPECT_EQ(alone.outcomes.front(), a.outcomes[2]);
}

// Runs three generations of `entry` on `task` at 1 and 2 threads: identical states, champions and counts; the
// champion reloads through the registry and acts the same.
void check_algorithm(const AlgorithmEntry& entry, const Task& task) {
  nlohmann::json states[2];
  nlohmann::json champions[2];
  std::uint64_t evaluations[2] = {0, 0};
  for (int t = 0; t < 2; ++t) {
    Evaluator ev(task, t + 1);
    RunContext ctx{task, ev, 12345};
    auto algorithm = entry.create(entry.schema.defaults());
    algorithm->initialize(ctx);
    ASSERT_GT(algorithm->planned_generations(), 0);
    for (int g = 0; g < 3; ++g) {
      const auto report = algorithm->run_generation(ctx, g);
      EXPECT_TRUE(std::isfinite(report.best_fitness));
    }
    EXPECT_GT(ev.counts().evaluations, 0u);
    EXPECT_EQ(algorithm->champion().observation_size(), task.observation_size());
    EXPECT_TRUE(algorithm->champion().supports(task.action_space()));
    // The population judged on the test set fits the task too, and its policies act at any thread count alike.
    std::vector<const Policy*> members;
    for (const auto& m : algorithm->population()) {
      EXPECT_EQ(m->observation_size(), task.observation_size());
      EXPECT_TRUE(m->supports(task.action_space()));
      members.push_back(m.get());
    }
    const auto pts = default_points(task);
    Evaluator other(task, 2 - t);
    EXPECT_EQ(ev.judge(members, pts), other.judge(members, pts));
    if (!members.empty()) {
      EXPECT_EQ(ev.judge(members, pts).back(), run_episodes(task, *members.back(), pts).back());
    }
    states[t] = algorithm->save_state();
    champions[t] = algorithm->champion().to_json();
    evaluations[t] = ev.counts().evaluations;
    const auto reloaded = test::registry().load_policy(nlohmann::json::parse(champions[t].dump()));
    EXPECT_EQ(run_episodes(task, *reloaded, pts), run_episodes(task, algorithm->champion(), pts));
  }
  EXPECT_EQ(states[0], states[1]);
  EXPECT_EQ(champions[0], champions[1]);
  EXPECT_EQ(evaluations[0], evaluations[1]);
}

}  // namespace

TEST(Conformance, EveryTask) {
  const auto& r = test::registry();
  ASSERT_GE(r.tasks().size(), 6u);  // three Acrobot variants, XOR, double pole and the plug-in fixture
  for (const auto& [name, entry] : r.tasks()) {
    SCOPED_TRACE("task " + name);
    EXPECT_FALSE(entry.summary.empty());
    for (const auto& spec : entry.schema.specs()) EXPECT_FALSE(spec.doc.empty()) << spec.key;
    const auto task = make(entry);
    check_task(*task);
    // A box task passes the same checks behind the discretization adapter.
    if (!task->action_space().is_discrete()) {
      SCOPED_TRACE("behind the discretization adapter");
      check_task(DiscretizedTask(make(entry), 3));
    }
  }
}

TEST(Conformance, EveryAlgorithmOnADiscreteAndAContinuousTask) {
  const auto& r = test::registry();
  const auto line = test::make_task("line_walk");                                   // discrete
  const auto pole = test::make_task("double_pole", {{"max_steps", {"100", "t"}}});  // a box of one value
  ASSERT_TRUE(line->action_space().is_discrete());
  ASSERT_FALSE(pole->action_space().is_discrete());
  for (const auto& [name, entry] : r.algorithms()) {
    SCOPED_TRACE("algorithm " + name);
    EXPECT_FALSE(entry.summary.empty());
    for (const auto& spec : entry.schema.specs()) EXPECT_FALSE(spec.doc.empty()) << spec.key;
    {
      SCOPED_TRACE("line_walk");
      check_algorithm(entry, *line);
    }
    // An algorithm of discrete actions says so for a box task and runs behind the adapter instead.
    Evaluator ev(*pole, 1);
    RunContext ctx{*pole, ev, 1};
    bool discrete_only = false;
    try {
      entry.create(entry.schema.defaults())->initialize(ctx);
    } catch (const UsageError& e) {
      EXPECT_NE(std::string(e.what()).find("task.action_levels"), std::string::npos) << e.what();
      discrete_only = true;
    }
    SCOPED_TRACE(discrete_only ? "double_pole behind the adapter (5 levels)" : "double_pole");
    if (discrete_only) {
      check_algorithm(entry, DiscretizedTask(test::make_task("double_pole", {{"max_steps", {"100", "t"}}}), 5));
    } else {
      check_algorithm(entry, *pole);
    }
  }
}
