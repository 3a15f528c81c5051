// Linear GP execution and SBB host decisions (docs/design.md §4), scalar reference vs lockstep lanes:
//   BM_ProgramScalar         execute() on one observation at a time          ns per program-lane
//   BM_ProgramBatch/N        execute_gathered() on N lanes                    ns per program-lane
//   BM_HostDecisionScalar    PolicyTree::decide() on one observation          ns per lane-decision
//   BM_HostDecisionBatch/N   PolicyTree::act() on N lanes                     ns per lane-decision
// Programs are random at the paper's sizes (8 registers, up to 48 instructions); a host has ω = 10 symbionts.
// Scalar and batch give the same bits (tests/test_linear_gp.cpp).
#include <benchmark/benchmark.h>

#include "linear_gp/program.hpp"
#include "neuroevo/random.hpp"
#include "neuroevo/simd.hpp"
#include "sbb/policy_tree.hpp"

using namespace neuroevo;

namespace {

const lgp::Shape kShape{8, 4, 48};

std::vector<lgp::Program> programs(std::size_t n) {
  Rng rng(11);
  std::vector<lgp::Program> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(lgp::Program::random(kShape, rng));
  return out;
}

Observations observations(Eigen::Index lanes) {
  Rng rng(12);
  Observations obs(lanes, 4);
  for (Eigen::Index i = 0; i < lanes; ++i) {
    obs(i, 0) = rng.uniform(0, 6.28);
    obs(i, 1) = rng.uniform(-3.14, 3.14);
    obs(i, 2) = rng.normal(0, 2);
    obs(i, 3) = rng.normal(0, 4);
  }
  return obs;
}

sbb::PolicyTree host() {
  sbb::Node node{1, {}};
  auto ps = programs(10);
  for (std::size_t m = 0; m < ps.size(); ++m)
    node.members.push_back({m + 1, static_cast<int>(m % 3), std::move(ps[m])});
  return {std::make_shared<const sbb::FrozenLevels>(), std::move(node), 4, 3};
}

void rate(benchmark::State& state, std::int64_t items, const char* name) {
  state.SetItemsProcessed(items);
  state.counters[name] =
      benchmark::Counter(static_cast<double>(items), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["simd_width"] = static_cast<double>(simd::kWidth);
}

double mean_effective(const std::vector<lgp::Program>& ps) {
  double n = 0;
  for (const auto& p : ps) n += static_cast<double>(p.effective().size());
  return n / static_cast<double>(ps.size());
}

}  // namespace

static void BM_ProgramScalar(benchmark::State& state) {
  const auto ps = programs(64);
  const auto obs = observations(64);
  std::vector<double> x(4);
  std::int64_t n = 0;
  for (auto _ : state) {
    for (const auto& p : ps)
      for (Eigen::Index i = 0; i < obs.rows(); ++i) {
        for (Eigen::Index j = 0; j < 4; ++j) x[static_cast<std::size_t>(j)] = obs(i, j);
        benchmark::DoNotOptimize(lgp::execute(p, x));
      }
    n += static_cast<std::int64_t>(ps.size()) * obs.rows();
  }
  rate(state, n, "ns_per_program_lane");
  state.counters["effective_instructions"] = mean_effective(ps);
}
BENCHMARK(BM_ProgramScalar);

static void BM_ProgramBatch(benchmark::State& state) {
  const auto ps = programs(64);
  const auto obs = observations(state.range(0));
  std::vector<int> lanes(static_cast<std::size_t>(obs.rows()));
  for (std::size_t i = 0; i < lanes.size(); ++i) lanes[i] = static_cast<int>(i);
  std::vector<double> out(lanes.size());
  lgp::Scratch scratch;
  lgp::gather(obs, lanes, scratch);
  std::int64_t n = 0;
  for (auto _ : state) {
    for (const auto& p : ps) lgp::execute_gathered(p, scratch, out);
    benchmark::DoNotOptimize(out.data());
    n += static_cast<std::int64_t>(ps.size()) * obs.rows();
  }
  rate(state, n, "ns_per_program_lane");
  state.counters["effective_instructions"] = mean_effective(ps);
}
BENCHMARK(BM_ProgramBatch)->Arg(1)->Arg(8)->Arg(16)->Arg(64);

static void BM_HostDecisionScalar(benchmark::State& state) {
  const auto tree = host();
  const auto obs = observations(64);
  std::vector<double> x(4);
  std::int64_t n = 0;
  for (auto _ : state) {
    for (Eigen::Index i = 0; i < obs.rows(); ++i) {
      for (Eigen::Index j = 0; j < 4; ++j) x[static_cast<std::size_t>(j)] = obs(i, j);
      benchmark::DoNotOptimize(tree.decide(x));
    }
    n += obs.rows();
  }
  rate(state, n, "ns_per_lane_decision");
}
BENCHMARK(BM_HostDecisionScalar);

static void BM_HostDecisionBatch(benchmark::State& state) {
  const auto tree = host();
  const auto obs = observations(state.range(0));
  const std::vector<std::uint8_t> active(static_cast<std::size_t>(obs.rows()), 1);
  std::vector<int> actions(active.size());
  std::int64_t n = 0;
  for (auto _ : state) {
    tree.act(obs, active, actions);
    benchmark::DoNotOptimize(actions.data());
    n += obs.rows();
  }
  rate(state, n, "ns_per_lane_decision");
}
BENCHMARK(BM_HostDecisionBatch)->Arg(1)->Arg(8)->Arg(16)->Arg(64);

BENCHMARK_MAIN();
