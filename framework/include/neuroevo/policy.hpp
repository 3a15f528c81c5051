#pragma once
// A policy maps observations to actions. Evaluation asks it for a Controller sized for a batch of episodes; the
// controller holds whatever per-episode state the policy needs (a recurrent network's activations) and chooses the
// action of every active lane at each decision. Policies save to JSON with a "kind" the registry can load again.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "neuroevo/task.hpp"

namespace neuroevo {

class Controller {
 public:
  virtual ~Controller() = default;
  // Fills the actions of every lane i with active[i] != 0: `actions.index` for a discrete space, the rows of
  // `actions.values` for a box (other entries are left unspecified).
  virtual void act(const Observations& obs, std::span<const std::uint8_t> active, ActionBatch& actions) = 0;
  // Forgets the state carried for every lane i with lanes[i] != 0 (its task began a new trial there,
  // EpisodeBatch::new_trial). Controllers without state ignore it.
  virtual void flush(std::span<const std::uint8_t> /*lanes*/) {}
  // What decided lane `lane`'s last decision, as Policy::trace's values: a controller whose choice depends on more
  // than the observation (a policy tree holding its route) writes them and returns true; false (the default) means
  // the policy's trace of the observation says it.
  virtual bool trace(int /*lane*/, std::span<double> /*out*/) const { return false; }
};

// One decision of a driver loop: flushes the lanes the batch starts a new trial on, then asks for the actions.
void decide(Controller& controller, const EpisodeBatch& batch, ActionBatch& actions);

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string kind() const = 0;
  // The observation size and the number of actions (discrete) or action values (box) the policy was built for.
  virtual int observation_size() const = 0;
  virtual int action_count() const = 0;
  // Whether the policy can act in `space`: by default a discrete space of action_count() actions.
  virtual bool supports(const ActionSpace& space) const;
  // A fresh controller for a batch of `lanes` episodes that start now.
  virtual std::unique_ptr<Controller> controller(int lanes) const = 0;
  // JSON holding "kind" and everything needed to rebuild the policy with Registry::load_policy.
  virtual nlohmann::json to_json() const = 0;
  // What decides a decision, for trajectories (champion_trajectory.csv gets one column per name): the names, and the
  // values for the observation the decision is taken on (a policy tree: the index of the host that decides at each
  // level below its root). None by default.
  virtual std::vector<std::string> trace_names() const { return {}; }
  virtual void trace(std::span<const double> /*observation*/, std::span<double> /*out*/) const {}
};

// A policy without per-episode state that chooses discrete actions: it only implements `act`.
class StatelessPolicy : public Policy {
 public:
  virtual void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) const = 0;
  std::unique_ptr<Controller> controller(int lanes) const override;
};

}  // namespace neuroevo
