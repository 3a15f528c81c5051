// One Acrobot decision (4 RK4 steps of the docs/design.md §3 equations, wrapping, Eqs. 2–4), in ns per
// episode-decision:
//   BM_AcrobotScalarStep/N   the scalar reference, one lane after another (decide + reward_terms per lane)
//   BM_AcrobotBatchStep/N    EpisodeBatch::step, N lanes in lockstep, simd::kWidth at a time
// Both compute the same bits (tests/test_acrobot.cpp); the ratio of the two is the vectorisation's gain.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "acrobot/acrobot_task.hpp"
#include "bench_registry.hpp"
#include "neuroevo/registry.hpp"
#include "neuroevo/simd.hpp"

using namespace neuroevo;
using namespace neuroevo::acrobot;

namespace {

// Starts within ±0.5 rad of hanging down, far from the capture region.
std::vector<Point> starts(std::size_t lanes) {
  std::vector<Point> points;
  for (std::size_t i = 0; i < lanes; ++i)
    points.push_back({{kHanging - 0.5 + static_cast<double>(i) / static_cast<double>(lanes)}});
  return points;
}

int action(std::size_t lane, int t) {
  return static_cast<int>((lane + static_cast<std::size_t>(t / 5)) % 3);
}

void per_episode_decision(benchmark::State& state, std::int64_t decisions) {
  state.SetItemsProcessed(decisions);
  state.counters["ns_per_episode_decision"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simd_width"] = static_cast<double>(simd::kWidth);
}

}  // namespace

static void BM_AcrobotScalarStep(benchmark::State& state) {
  const Settings s = defaults();
  const auto lanes = static_cast<std::size_t>(state.range(0));
  std::vector<State> x;
  for (const auto& p : starts(lanes)) x.push_back({p.values[0], 0.0, 0.0, 0.0});
  const auto x0 = x;
  std::vector<double> best(lanes, 0.0);
  std::int64_t decisions = 0;
  int t = 0;
  for (auto _ : state) {
    ++t;
    for (std::size_t i = 0; i < lanes; ++i) {
      x[i] = decide(s.physics, x[i], static_cast<double>(action(i, t) - 1));
      const auto r = reward_terms(s.region, s.duration, x[i], t, s.max_steps);
      best[i] = std::max(best[i], r.reward);
    }
    benchmark::DoNotOptimize(best.data());
    decisions += static_cast<std::int64_t>(lanes);
    if (t == s.max_steps - 1) {
      x = x0;
      t = 0;
    }
  }
  per_episode_decision(state, decisions);
}
BENCHMARK(BM_AcrobotScalarStep)->Arg(1)->Arg(120);

static void BM_AcrobotBatchStep(benchmark::State& state) {
  const auto task = bench::make_task("acrobot_swingup");
  const auto lanes = static_cast<std::size_t>(state.range(0));
  const auto points = starts(lanes);
  ActionBatch step(task->action_space(), static_cast<int>(lanes));
  std::vector<int>& actions = step.index;
  std::int64_t decisions = 0;
  auto batch = task->start(points);
  int t = 0;
  for (auto _ : state) {
    ++t;
    for (std::size_t i = 0; i < lanes; ++i) actions[i] = action(i, t);
    const auto running = batch->active();
    decisions += std::count(running.begin(), running.end(), std::uint8_t{1});  // only lanes still simulated count
    batch->step(step);
    if (t == task->max_steps() - 1) {  // restart before the episodes reach D_max
      state.PauseTiming();
      batch = task->start(points);
      t = 0;
      state.ResumeTiming();
    }
  }
  per_episode_decision(state, decisions);
}
BENCHMARK(BM_AcrobotBatchStep)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Arg(64)->Arg(120);

int main(int argc, char** argv) {
  benchmark::AddCustomContext("simd_arch", simd::arch_name());  // recorded in the JSON's "context"
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
