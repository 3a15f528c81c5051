#include "network.hpp"

#include "neuroevo/vmath.hpp"

#include <algorithm>
#include <map>

namespace neuroevo::neat {

namespace {

// exp from neuroevo/vmath.hpp, so the scalar and the lane-parallel activation agree bit for bit.
template <class V>
V sigmoid(const V& x) {
  return V(1.0) / (V(1.0) + vm::exp(V(-4.924273) * x));
}

}  // namespace

double steepened_sigmoid(double x) {
  return sigmoid(x);
}
simd::Batch steepened_sigmoid(const simd::Batch& x) {
  return sigmoid(x);
}

Network::Network(const Genome& genome) {
  std::map<int, int> index;  // node id → index
  auto place = [&](NodeType type) {
    for (const auto& n : genome.nodes())
      if (n.type == type) {
        index[n.id] = static_cast<int>(types_.size());
        types_.push_back(type);
      }
  };
  place(NodeType::Input);
  place(NodeType::Bias);
  place(NodeType::Output);
  place(NodeType::Hidden);
  for (const auto& n : genome.nodes()) {
    if (n.type == NodeType::Input) ++inputs_;
    if (n.type == NodeType::Output) output_index_.push_back(index.at(n.id));
    if (n.type == NodeType::Bias) bias_index_ = index.at(n.id);
  }
  outputs_ = static_cast<int>(output_index_.size());
  for (const auto& c : genome.connections())
    if (c.enabled) links_.push_back({index.at(c.in), index.at(c.out), c.weight});
}

Network::State Network::new_state() const {
  State s;
  reset(s);
  return s;
}

void Network::reset(State& s) const {
  s.activation.assign(types_.size(), 0.0);
  s.active.assign(types_.size(), 0);
}

bool Network::activate(State& s, std::span<const double> input, std::span<double> output) const {
  const std::size_t n = types_.size();
  for (int i = 0; i < inputs_; ++i) {
    s.activation[static_cast<std::size_t>(i)] = input[static_cast<std::size_t>(i)];
    s.active[static_cast<std::size_t>(i)] = 1;
  }
  if (bias_index_ >= 0) {
    s.activation[static_cast<std::size_t>(bias_index_)] = 1.0;
    s.active[static_cast<std::size_t>(bias_index_)] = 1;
  }
  std::vector<double> sum(n);
  std::vector<std::uint8_t> reached(n);
  auto outputs_off = [&] {
    return std::any_of(output_index_.begin(), output_index_.end(),
                       [&](int o) { return s.active[static_cast<std::size_t>(o)] == 0; });
  };
  bool ok = true;
  int passes = 0;
  do {
    if (++passes > 20) {
      ok = false;
      break;
    }
    std::fill(sum.begin(), sum.end(), 0.0);
    std::fill(reached.begin(), reached.end(), std::uint8_t{0});
    for (const auto& l : links_) {
      const auto from = static_cast<std::size_t>(l.from), to = static_cast<std::size_t>(l.to);
      if (s.active[from] == 0) continue;
      sum[to] += l.weight * s.activation[from];
      reached[to] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {  // synchronous: all new activations from the previous ones
      if (types_[i] == NodeType::Input || types_[i] == NodeType::Bias || reached[i] == 0) continue;
      s.activation[i] = steepened_sigmoid(sum[i]);
      s.active[i] = 1;
    }
  } while (outputs_off());
  for (int k = 0; k < outputs_; ++k) {
    const auto o = static_cast<std::size_t>(output_index_[static_cast<std::size_t>(k)]);
    output[static_cast<std::size_t>(k)] = s.active[o] != 0 ? s.activation[o] : 0.0;
  }
  return ok;
}

Network::BatchState Network::new_batch(std::size_t lanes) const {
  BatchState s;
  s.lanes = lanes;
  s.padded = (lanes + simd::kWidth - 1) / simd::kWidth * simd::kWidth;
  s.activation.assign(types_.size() * s.padded, 0.0);
  s.active.assign(types_.size(), 0);
  s.sum.assign(types_.size() * s.padded, 0.0);
  s.reached.assign(types_.size(), 0);
  return s;
}

bool Network::activate_batch(BatchState& s, const double* input, double* output) const {
  using V = simd::Batch;
  const std::size_t n = types_.size(), w = s.padded;
  auto node = [&](std::vector<double>& v, std::size_t i) { return v.data() + i * w; };
  std::copy_n(input, static_cast<std::size_t>(inputs_) * w, s.activation.begin());
  std::fill_n(s.active.begin(), inputs_, std::uint8_t{1});
  if (bias_index_ >= 0) {
    const auto b = static_cast<std::size_t>(bias_index_);
    std::fill_n(node(s.activation, b), w, 1.0);
    s.active[b] = 1;
  }
  auto outputs_off = [&] {
    return std::any_of(output_index_.begin(), output_index_.end(),
                       [&](int o) { return s.active[static_cast<std::size_t>(o)] == 0; });
  };
  bool ok = true;
  int passes = 0;
  do {
    if (++passes > 20) {
      ok = false;
      break;
    }
    std::fill(s.sum.begin(), s.sum.end(), 0.0);
    std::fill(s.reached.begin(), s.reached.end(), std::uint8_t{0});
    for (const auto& l : links_) {
      const auto from = static_cast<std::size_t>(l.from), to = static_cast<std::size_t>(l.to);
      if (s.active[from] == 0) continue;
      const double* a = node(s.activation, from);
      double* sum = node(s.sum, to);
      const V weight(l.weight);
      for (std::size_t k = 0; k < w; k += simd::kWidth)
        simd::store(sum + k, simd::load<V>(sum + k) + weight * simd::load<V>(a + k));
      s.reached[to] = 1;
    }
    for (std::size_t i = 0; i < n; ++i) {  // synchronous: all new activations from the previous ones
      if (types_[i] == NodeType::Input || types_[i] == NodeType::Bias || s.reached[i] == 0) continue;
      double* a = node(s.activation, i);
      const double* sum = node(s.sum, i);
      for (std::size_t k = 0; k < w; k += simd::kWidth) simd::store(a + k, steepened_sigmoid(simd::load<V>(sum + k)));
      s.active[i] = 1;
    }
  } while (outputs_off());
  for (int k = 0; k < outputs_; ++k) {
    const auto o = static_cast<std::size_t>(output_index_[static_cast<std::size_t>(k)]);
    double* out = output + static_cast<std::size_t>(k) * w;
    if (s.active[o] != 0) {
      std::copy_n(node(s.activation, o), w, out);
    } else {
      std::fill_n(out, w, 0.0);
    }
  }
  return ok;
}

}  // namespace neuroevo::neat
