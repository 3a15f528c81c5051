// The double pole's kernel (tasks/double_pole/double_pole_kernel.hpp): sin and cos of a register of angles, glibc lane
// by lane against the replica across the lanes (the same bits), and one whole decision (two RK4 steps, 16 sin/cos
// pairs) for one lane (the scalar path) and for a register of lanes.
#include <benchmark/benchmark.h>

#include <cmath>

#include "double_pole/double_pole_kernel.hpp"
#include "double_pole/glibc_sincos.hpp"

namespace {

using neuroevo::simd::Batch;
using neuroevo::simd::kWidth;
namespace kernel = neuroevo::double_pole::kernel;
namespace glibc = neuroevo::double_pole::glibc;

Batch angles() {
  alignas(64) double v[kWidth];
  for (std::size_t k = 0; k < kWidth; ++k) v[k] = 0.01 + 0.07 * static_cast<double>(k);  // both branches of sin
  return Batch::load_aligned(v);
}

// Each iteration's angles depend on the last result, so the figure is a latency (as inside an RK4 stage).
void BM_PoleSinCosLibmLanes(benchmark::State& state) {
  Batch x = angles(), s, c;
  for (auto _ : state) {
    kernel::sin_cos_lanes(x, s, c, kernel::kAllLanes);
    x = x + (s - s) + (c - c);
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kWidth));
}
BENCHMARK(BM_PoleSinCosLibmLanes);

void BM_PoleSinCosReplica(benchmark::State& state) {
  Batch x = angles(), s, c;
  for (auto _ : state) {
    glibc::replica(x, s, c);
    x = x + (s - s) + (c - c);
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kWidth));
}
BENCHMARK(BM_PoleSinCosReplica);

// One decision of a balancing pole: the scalar kernel (one lane, glibc's sin and cos) and the vector kernel (a full
// register). Items are lane-decisions.
void BM_PoleDecideOneLane(benchmark::State& state) {
  const kernel::Coefficients k{neuroevo::double_pole::Physics{}};
  kernel::StateV<double> x{0.1, 0.0, 0.0175, 0.0, 0.0, 0.0};
  const kernel::StateV<double> start = x;
  for (auto _ : state) {
    x = kernel::decide(k, x, 0.5 + 0.1 * x.th1);
    if (kernel::failed(x)) x = start;  // keep the angles where a balancing pole has them
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_PoleDecideOneLane);

void BM_PoleDecideRegister(benchmark::State& state) {
  const kernel::Coefficients k{neuroevo::double_pole::Physics{}};
  const Batch zero(0.0);
  const kernel::StateV<Batch> start{Batch(0.1), zero, angles() * Batch(0.1), zero, zero, zero};
  kernel::StateV<Batch> x = start;
  for (auto _ : state) {
    x = kernel::decide(k, x, Batch(0.5) + Batch(0.1) * x.th1);
    if (neuroevo::simd::any(kernel::failed(x))) x = start;  // keep the angles where a balancing pole has them
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * kWidth));
}
BENCHMARK(BM_PoleDecideRegister);

// The same decision in the narrower registers a chunk of 2 or 4 running lanes takes (simd::Batch2, simd::Batch4):
// cheaper than the widest register for so few lanes. Items are lane-decisions.
template <class B>
void BM_PoleDecideNarrow(benchmark::State& state) {
  const kernel::Coefficients k{neuroevo::double_pole::Physics{}};
  alignas(64) double v[B::size];
  for (std::size_t q = 0; q < B::size; ++q) v[q] = 0.001 + 0.007 * static_cast<double>(q);
  const B zero(0.0);
  const kernel::StateV<B> start{B(0.1), zero, B::load_aligned(v), zero, zero, zero};
  kernel::StateV<B> x = start;
  for (auto _ : state) {
    x = kernel::decide(k, x, B(0.5) + B(0.1) * x.th1);
    if (neuroevo::simd::any(kernel::failed(x))) x = start;
  }
  benchmark::DoNotOptimize(x);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * B::size));
}
BENCHMARK(BM_PoleDecideNarrow<neuroevo::simd::Batch2>)->Name("BM_PoleDecideNarrow/2");
BENCHMARK(BM_PoleDecideNarrow<neuroevo::simd::Batch4>)->Name("BM_PoleDecideNarrow/4");

}  // namespace

BENCHMARK_MAIN();
