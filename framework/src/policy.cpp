#include "neuroevo/policy.hpp"

namespace neuroevo {

void decide(Controller& controller, const EpisodeBatch& batch, ActionBatch& actions) {
  if (const auto fresh = batch.new_trial(); !fresh.empty()) controller.flush(fresh);
  controller.act(batch.observations(), batch.active(), actions);
}

bool Policy::supports(const ActionSpace& space) const {
  return space.is_discrete() && space.size() == action_count();
}

namespace {

class StatelessController final : public Controller {
 public:
  explicit StatelessController(const StatelessPolicy& policy) : policy_(policy) {}
  void act(const Observations& obs, std::span<const std::uint8_t> active, ActionBatch& actions) override {
    policy_.act(obs, active, actions.index);
  }

 private:
  const StatelessPolicy& policy_;
};

}  // namespace

std::unique_ptr<Controller> StatelessPolicy::controller(int /*lanes*/) const {
  return std::make_unique<StatelessController>(*this);
}

}  // namespace neuroevo
