#include "neat/neat_policy.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "neuroevo/errors.hpp"

namespace neuroevo::neat {
namespace {

// All lanes of a batch start their episodes together and activate in lockstep (Network::activate_batch), sharing one
// set of active-node flags. A flush of some lanes only (their trials began at different decisions) ends the lockstep:
// from then on each lane runs the scalar activation on its own state, which gives the same values bit for bit.
class NeatController final : public Controller {
 public:
  NeatController(const Network& net, int lanes)
      : net_(net),
        state_(net.new_batch(static_cast<std::size_t>(lanes))),
        input_(static_cast<std::size_t>(net.inputs()) * state_.padded, 0.0),
        output_(static_cast<std::size_t>(net.outputs()) * state_.padded, 0.0),
        running_(static_cast<std::size_t>(lanes), 1),
        last_input_(input_.size(), 0.0) {}

  void flush(std::span<const std::uint8_t> lanes) override {
    bool any = false, all = true;
    for (std::size_t lane = 0; lane < state_.lanes; ++lane) {
      const bool flushed = lane < lanes.size() && lanes[lane] != 0;
      any = any || flushed;
      all = all && (flushed || running_[lane] == 0);  // a finished lane's state is never read again
    }
    if (!any) return;
    if (all && single_.empty()) {
      net_.reset(state_);
      settled_ = false;
      return;
    }
    if (single_.empty()) split();
    for (std::size_t lane = 0; lane < state_.lanes; ++lane)
      if (lane < lanes.size() && lanes[lane] != 0) net_.reset(single_[lane]);
  }

  void act(const Observations& obs, std::span<const std::uint8_t> active, ActionBatch& actions) override {
    std::copy(active.begin(), active.end(), running_.begin());
    activate(obs, active);
    const ActionSpace& space = actions.space;
    for (std::size_t lane = 0; lane < state_.lanes; ++lane) {
      if (active[lane] == 0) continue;
      if (space.is_discrete()) {
        std::size_t best = 0;
        for (std::size_t k = 1; k < static_cast<std::size_t>(net_.outputs()); ++k)
          if (out(k, lane) > out(best, lane)) best = k;
        actions.index[lane] = static_cast<int>(best);
        continue;
      }
      for (std::size_t k = 0; k < static_cast<std::size_t>(net_.outputs()); ++k)
        actions.values(static_cast<Eigen::Index>(lane), static_cast<Eigen::Index>(k)) =
            space.low[k] + (space.high[k] - space.low[k]) * out(k, lane);
    }
  }

 private:
  // In lockstep every lane advances, finished ones included: their values are never read again, and keeping all
  // lanes in step is what lets them share one set of active-node flags. Split lanes run while active.
  void activate(const Observations& obs, std::span<const std::uint8_t> active) {
    const auto n_in = static_cast<std::size_t>(net_.inputs());
    if (single_.empty()) {
      for (std::size_t j = 0; j < n_in; ++j)
        for (std::size_t lane = 0; lane < state_.lanes; ++lane)
          input_[j * state_.padded + lane] = obs(static_cast<Eigen::Index>(lane), static_cast<Eigen::Index>(j));
      // A decision is a function of the state (activations and active flags) and the inputs alone. When the last
      // one left the state as it found it and the inputs are the same again, this one would compute the same bits
      // again: the outputs stay as they are (XOR holds each pattern for `hold` decisions; a feed-forward network
      // settles after its depth).
      const bool same = same_bits(input_, last_input_);
      if (same && settled_) return;
      if (same) {
        before_ = state_.activation;
        before_active_ = state_.active;
      }
      net_.activate_batch(state_, input_.data(), output_.data());
      settled_ = same && same_bits(state_.activation, before_) && state_.active == before_active_;
      if (!same) last_input_.swap(input_);  // input_ is refilled before it is read again
      return;
    }
    std::vector<double> in(n_in), got(static_cast<std::size_t>(net_.outputs()));
    for (std::size_t lane = 0; lane < state_.lanes; ++lane) {
      if (active[lane] == 0) continue;
      for (std::size_t j = 0; j < n_in; ++j) in[j] = obs(static_cast<Eigen::Index>(lane), static_cast<Eigen::Index>(j));
      net_.activate(single_[lane], in, got);
      for (std::size_t k = 0; k < got.size(); ++k) output_[k * state_.padded + lane] = got[k];
    }
  }
  // Each lane's state from the shared batch state.
  void split() {
    const auto nodes = static_cast<std::size_t>(net_.size());
    single_.assign(state_.lanes, net_.new_state());
    for (std::size_t lane = 0; lane < state_.lanes; ++lane) {
      for (std::size_t i = 0; i < nodes; ++i) single_[lane].activation[i] = state_.activation[i * state_.padded + lane];
      single_[lane].active = state_.active;
    }
  }
  double out(std::size_t k, std::size_t lane) const { return output_[k * state_.padded + lane]; }
  // Bit for bit, stopping at the first difference (inline: most decisions differ in their first input).
  static bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    return true;
  }

  const Network& net_;
  Network::BatchState state_;
  std::vector<double> input_;
  std::vector<double> output_;
  std::vector<std::uint8_t> running_;   // the lanes active at the last decision
  std::vector<Network::State> single_;  // per-lane states once the lanes left lockstep; empty before
  // Lockstep: the inputs of the last decision, and whether it changed nothing (then the same inputs give the same
  // outputs without a pass).
  std::vector<double> last_input_;
  bool settled_ = false;
  std::vector<double> before_;
  std::vector<std::uint8_t> before_active_;
};

}  // namespace

std::unique_ptr<Controller> NeatPolicy::controller(int lanes) const {
  return std::make_unique<NeatController>(network_, lanes);
}

nlohmann::json NeatPolicy::to_json() const {
  nlohmann::json j = genome_.to_json();
  j["kind"] = kind();
  if (bias_ != 1.0) j["bias"] = bias_;  // absent: 1, as in policies saved before the key existed
  return j;
}

NeatPolicy NeatPolicy::load(const nlohmann::json& j) {
  Genome g = Genome::from_json(j);
  if (g.inputs() < 1 || g.outputs() < 1) throw UsageError("NEAT genome: needs at least one input and one output");
  const double bias = j.contains("bias") ? j.at("bias").get<double>() : 1.0;
  if (!std::isfinite(bias)) throw UsageError("NEAT genome: the bias is not a finite number");
  return NeatPolicy(std::move(g), bias);
}

}  // namespace neuroevo::neat
