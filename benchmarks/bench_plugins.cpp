// The plug-in tasks' decisions, in ns per episode-decision:
//   BM_TruckScalarStep/N    the truck kernel's scalar reference (truck_kernel.hpp, V = double), lane after lane
//   BM_TruckKernelStep/N    the same kernel on simd::Batch, simd::kWidth lanes at a time (the same bits)
//   BM_TruckBatchStep/N     the loaded plug-in's EpisodeBatch::step on N lanes (kernel + bookkeeping)
//   BM_TruckBatchUnevenEnds/N  the same on N lanes whose episodes end far apart (after about 60 to 300 decisions: a
//                           jackknife or the yard's edge), per running lane-decision
//   BM_PinballBatchStep/N   the pinball plug-in's EpisodeBatch::step on N lanes (lockstep kernel, pinball_kernel.hpp)
//                           on the simple table; BM_PinballHardBatchStep/N the same on the hard table
// The plug-ins are loaded from build/plugins as `neuroevo` loads them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "bench_registry.hpp"
#include "neuroevo/registry.hpp"
#include "truck_kernel.hpp"

using namespace neuroevo;
namespace tk = truck::kernel;

namespace {

const tk::Geometry kKoza{0.2, 6.0, 14.0, 70.0 * std::numbers::pi / 180.0};

const Registry& plugins() {
  static const Registry* r = [] {
    auto* reg = new Registry;
    reg->load_plugin(std::string(NEUROEVO_PLUGIN_DIR) + "/truck_reversal.so");
    reg->load_plugin(std::string(NEUROEVO_PLUGIN_DIR) + "/pinball.so");
    return reg;
  }();
  return *r;
}

std::unique_ptr<Task> task(const std::string& name) {
  const auto& e = plugins().task(name);
  return e.create(e.schema.resolve({}, name));
}

void per_decision(benchmark::State& state, std::int64_t decisions) {
  state.SetItemsProcessed(decisions);
  state.counters["ns_per_episode_decision"] =
      benchmark::Counter(static_cast<double>(decisions), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simd_width"] = static_cast<double>(simd::kWidth);
}

// Steering that keeps changing, far from docking.
double steer(std::size_t lane, std::int64_t t) {
  return 0.8 * std::sin(0.01 * static_cast<double>(t) + static_cast<double>(lane));
}

}  // namespace

static void BM_TruckScalarStep(benchmark::State& state) {
  const auto lanes = static_cast<std::size_t>(state.range(0));
  std::vector<tk::StateV<double>> x(lanes, {100.0, 0.0, 0.3, 0.3});
  std::int64_t t = 0, decisions = 0;
  for (auto _ : state) {
    ++t;
    for (std::size_t i = 0; i < lanes; ++i) x[i] = tk::back_up(kKoza, x[i], steer(i, t));
    benchmark::DoNotOptimize(x.data());
    decisions += static_cast<std::int64_t>(lanes);
  }
  per_decision(state, decisions);
}
BENCHMARK(BM_TruckScalarStep)->Arg(64);

static void BM_TruckKernelStep(benchmark::State& state) {
  const auto lanes = static_cast<std::size_t>(state.range(0));
  const std::size_t blocks = (lanes + simd::kWidth - 1) / simd::kWidth;
  std::vector<tk::StateV<simd::Batch>> x(blocks,
                                         {simd::Batch(100.0), simd::Batch(0.0), simd::Batch(0.3), simd::Batch(0.3)});
  std::int64_t t = 0, decisions = 0;
  for (auto _ : state) {
    ++t;
    for (std::size_t b = 0; b < blocks; ++b) x[b] = tk::back_up(kKoza, x[b], simd::Batch(steer(b, t)));
    benchmark::DoNotOptimize(x.data());
    decisions += static_cast<std::int64_t>(blocks * simd::kWidth);
  }
  per_decision(state, decisions);
}
BENCHMARK(BM_TruckKernelStep)->Arg(64);

// Steps a batch of `starts` of `task`, `choose(actions, t)` filling each decision's actions; a batch whose episodes
// have all ended starts again (outside the timing).
template <class Choose>
void run_batch(benchmark::State& state, const Task& task, const std::vector<Point>& starts, Choose choose) {
  const auto lanes = static_cast<int>(starts.size());
  ActionBatch actions(task.action_space(), lanes);
  std::int64_t decisions = 0, t = 0;
  auto batch = task.start(starts);
  for (auto _ : state) {
    choose(actions, ++t);
    batch->step(actions);
    decisions += lanes;
    if (!batch->any_active()) {
      state.PauseTiming();
      batch = task.start(starts);
      state.ResumeTiming();
    }
  }
  per_decision(state, decisions);
}

// Pinball from the table's start, every lane pushing one way for 7 decisions, then the next (lane i starts at
// action i mod 5).
static void pinball_batch(benchmark::State& state, const Task& table, std::vector<double> start) {
  const auto lanes = static_cast<int>(state.range(0));
  const std::vector<Point> starts(static_cast<std::size_t>(lanes), Point{std::move(start)});
  run_batch(state, table, starts, [&](ActionBatch& actions, std::int64_t t) {
    for (int i = 0; i < lanes; ++i) actions.index[static_cast<std::size_t>(i)] = static_cast<int>((t / 7 + i) % 5);
  });
}

static void BM_TruckBatchStep(benchmark::State& state) {
  const auto truck = task("truck_reversal");
  const auto lanes = static_cast<int>(state.range(0));
  std::vector<Point> starts;
  starts.reserve(static_cast<std::size_t>(lanes));
  for (int i = 0; i < lanes; ++i) starts.push_back(Point{{100.0 + i * 0.1, 0.0, 0.3, 0.3}});
  run_batch(state, *truck, starts, [&](ActionBatch& actions, std::int64_t t) {
    for (int i = 0; i < lanes; ++i) actions.values(i, 0) = steer(static_cast<std::size_t>(i), t);
  });
}
BENCHMARK(BM_TruckBatchStep)->Arg(1)->Arg(64);

// Whole batches of episodes from the test grid's 100 starts (repeated), each lane holding its own constant steering
// in ±0.6 rad: its episode ends when it jackknifes, leaves the yard or reaches the step limit, so the batch runs on
// with fewer and fewer lanes, as an evaluation's batch does. Only running lanes' decisions count.
static void BM_TruckBatchUnevenEnds(benchmark::State& state) {
  const auto truck = task("truck_reversal");
  const auto lanes = static_cast<int>(state.range(0));
  std::vector<Point> starts;
  starts.reserve(static_cast<std::size_t>(lanes));
  const double q = std::numbers::pi / 4;
  for (int i = 0; i < lanes; ++i) {
    const int k = i % 100;  // the test grid's order: x column k / 25, y row (k / 5) mod 5, heading k mod 5
    const int column = k / 25, row = k / 5 % 5, heading = k % 5;
    const double t = (heading - 2) * q;
    starts.push_back(Point{{25.0 * (1 + column), 30.0 * (row - 2), t, t}});
  }
  ActionBatch actions(truck->action_space(), lanes);
  for (int i = 0; i < lanes; ++i) {
    const double golden = 0.6180339887498949 * i;
    actions.values(i, 0) = 1.2 * (golden - std::floor(golden) - 0.5);
  }
  std::int64_t decisions = 0;
  auto batch = truck->start(starts);
  for (auto _ : state) {
    for (const auto a : batch->active()) decisions += a;
    batch->step(actions);
    if (!batch->any_active()) {
      state.PauseTiming();
      batch = truck->start(starts);
      state.ResumeTiming();
    }
  }
  per_decision(state, decisions);
}
BENCHMARK(BM_TruckBatchUnevenEnds)->Arg(960);

static void BM_PinballBatchStep(benchmark::State& state) {
  const auto table = task("pinball");
  pinball_batch(state, *table, {0.2, 0.9});
}
BENCHMARK(BM_PinballBatchStep)->Arg(1)->Arg(64);

static void BM_PinballHardBatchStep(benchmark::State& state) {
  const auto& e = plugins().task("pinball");
  const auto table = e.create(e.schema.resolve({{"table", {"hard", "bench"}}}, "pinball"));
  pinball_batch(state, *table, {0.055, 0.95});
}
BENCHMARK(BM_PinballHardBatchStep)->Arg(64);
BENCHMARK_MAIN();
