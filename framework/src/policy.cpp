#include "neuroevo/policy.hpp"

#include "neuroevo/errors.hpp"

namespace neuroevo {

void Controller::act_continuous(const Observations& /*obs*/, std::span<const std::uint8_t> /*active*/,
                                Observations& /*outputs*/) {
  throw UsageError("this policy chooses among discrete actions; the task needs continuous action values");
}

namespace {

class StatelessController final : public Controller {
 public:
  explicit StatelessController(const StatelessPolicy& policy) : policy_(policy) {}
  void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) override {
    policy_.act(obs, active, actions);
  }

 private:
  const StatelessPolicy& policy_;
};

}  // namespace

std::unique_ptr<Controller> StatelessPolicy::controller(int /*lanes*/) const {
  return std::make_unique<StatelessController>(*this);
}

}  // namespace neuroevo
