#include "neat_policy.hpp"

#include "neuroevo/errors.hpp"

namespace neuroevo::neat {
namespace {

class NeatController final : public Controller {
 public:
  NeatController(const Network& net, int lanes)
      : net_(net),
        states_(static_cast<std::size_t>(lanes), net.new_state()),
        input_(net.inputs()),
        output_(net.outputs()) {}

  void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) override {
    for (Eigen::Index i = 0; i < obs.rows(); ++i) {
      const auto lane = static_cast<std::size_t>(i);
      if (active[lane] == 0) continue;
      for (int j = 0; j < net_.inputs(); ++j) input_[static_cast<std::size_t>(j)] = obs(i, j);
      net_.activate(states_[lane], input_, output_);
      std::size_t best = 0;
      for (std::size_t k = 1; k < output_.size(); ++k)
        if (output_[k] > output_[best]) best = k;
      actions[lane] = static_cast<int>(best);
    }
  }

  void act_continuous(const Observations& obs, std::span<const std::uint8_t> active, Observations& outputs) override {
    for (Eigen::Index i = 0; i < obs.rows(); ++i) {
      const auto lane = static_cast<std::size_t>(i);
      if (active[lane] == 0) continue;
      for (int j = 0; j < net_.inputs(); ++j) input_[static_cast<std::size_t>(j)] = obs(i, j);
      net_.activate(states_[lane], input_, output_);
      for (int k = 0; k < net_.outputs(); ++k) outputs(i, k) = output_[static_cast<std::size_t>(k)];
    }
  }

 private:
  const Network& net_;
  std::vector<Network::State> states_;
  std::vector<double> input_;
  std::vector<double> output_;
};

}  // namespace

std::unique_ptr<Controller> NeatPolicy::controller(int lanes) const {
  return std::make_unique<NeatController>(network_, lanes);
}

nlohmann::json NeatPolicy::to_json() const {
  nlohmann::json j = genome_.to_json();
  j["kind"] = kind();
  return j;
}

std::unique_ptr<Policy> NeatPolicy::from_json(const nlohmann::json& j) {
  Genome g = Genome::from_json(j);
  if (g.inputs() < 1 || g.outputs() < 1) throw UsageError("NEAT genome: needs at least one input and one output");
  return std::make_unique<NeatPolicy>(std::move(g));
}

}  // namespace neuroevo::neat
