#pragma once
// Lane compaction for lockstep episode batches (SDK). A batch that keeps its lanes as structure-of-arrays columns,
// padded to whole vector registers, runs simd::kWidth slots at a time. Episodes end at different decisions, and a
// register with one running slot costs as much as a full one; moving the running lanes to the first slots keeps the
// registers full (docs/performance.md, "Lane compaction"). The move copies values only, so results keep their bits.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "neuroevo/simd.hpp"

namespace neuroevo {

// The columns of a batch: `count` columns of `padded` slots each, one after the other in `values` (padded a multiple
// of simd::kWidth), with `scratch` of the same size for the move. slot[lane] is the lane's slot; active[lane] is
// nonzero while its episode runs, and column `live` holds a value > 0 in the slots of running lanes.
struct LaneColumns {
  std::vector<double>& values;
  std::vector<double>& scratch;
  std::size_t count;
  std::size_t padded;
  std::size_t live;
};

// Moves the running lanes to the first slots, their order kept (and the ended ones after them, also in order), when
// `running` lanes fit in fewer registers than they occupy; slot is updated. The padding slots past the lanes stay.
// Returns whether anything moved.
inline bool compact_lanes(const LaneColumns& c, std::span<const std::uint8_t> active, std::span<std::size_t> slot,
                          std::size_t running) {
  const double* live = c.values.data() + c.live * c.padded;
  std::size_t occupied = 0;
  for (std::size_t b = 0; b < c.padded; b += simd::kWidth)
    occupied += std::any_of(live + b, live + b + simd::kWidth, [](double x) { return x > 0.0; }) ? 1 : 0;
  if (occupied * simd::kWidth < running + simd::kWidth) return false;  // already as few registers as can hold them
  const std::size_t n = slot.size();
  std::vector<std::size_t> lane_at(n);  // slot → lane
  for (std::size_t i = 0; i < n; ++i) lane_at[slot[i]] = i;
  std::vector<std::size_t> order;  // old slots in their new order: running lanes first
  order.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
    if (active[lane_at[k]] != 0) order.push_back(k);
  for (std::size_t k = 0; k < n; ++k)
    if (active[lane_at[k]] == 0) order.push_back(k);
  for (std::size_t col = 0; col < c.count; ++col) {
    const double* from = c.values.data() + col * c.padded;
    double* to = c.scratch.data() + col * c.padded;
    for (std::size_t k = 0; k < n; ++k) to[k] = from[order[k]];
    std::copy(from + n, from + c.padded, to + n);
  }
  c.values.swap(c.scratch);
  for (std::size_t k = 0; k < n; ++k) slot[lane_at[order[k]]] = k;
  return true;
}

}  // namespace neuroevo
