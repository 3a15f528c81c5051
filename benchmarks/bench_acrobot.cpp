// One Acrobot decision (4 RK4 steps + reward): the scalar physics alone, and a lockstep batch step per lane count.
#include <benchmark/benchmark.h>

#include "acrobot_task.hpp"
#include "neuroevo/registry.hpp"

using namespace neuroevo;
using namespace neuroevo::acrobot;

static void BM_AcrobotDecisionScalarPhysics(benchmark::State& state) {
  const Physics p;
  State s{kHanging + 0.3, 0.1, 0.0, 0.0};
  double tau = 1.0;
  for (auto _ : state) {
    s = decide(p, s, tau);
    tau = -tau;
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["ns_per_decision"] = benchmark::Counter(static_cast<double>(state.iterations()),
                                                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AcrobotDecisionScalarPhysics);

// ns per episode-decision of EpisodeBatch::step (physics, reward, bookkeeping) with `lanes` episodes in lockstep.
static void BM_AcrobotBatchStep(benchmark::State& state) {
  const auto& e = Registry::global().task("acrobot_swingup");
  const auto task = e.create(e.schema.defaults());
  const auto lanes = static_cast<std::size_t>(state.range(0));
  std::vector<Point> points;
  for (std::size_t i = 0; i < lanes; ++i) points.push_back({{0.05 * static_cast<double>(i) + 3.0}});
  std::vector<int> actions(lanes);
  std::int64_t decisions = 0;
  auto batch = task->start(points);
  int t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < lanes; ++i) actions[i] = static_cast<int>((i + static_cast<std::size_t>(t / 5)) % 3);
    batch->step(actions);
    decisions += static_cast<std::int64_t>(lanes);
    if (++t == task->max_steps() - 1) {  // restart before lanes finish, so every lane always works
      state.PauseTiming();
      batch = task->start(points);
      t = 0;
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(decisions);
  state.counters["ns_per_episode_decision"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AcrobotBatchStep)->Arg(1)->Arg(16)->Arg(120);

BENCHMARK_MAIN();
