#pragma once
// A policy maps observations to discrete actions. Evaluation asks it for a Controller sized for a batch of episodes;
// the controller holds whatever per-episode state the policy needs (a recurrent network's activations) and chooses
// the action of every active lane at each decision. Policies save to JSON with a "kind" the registry can load again.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "neuroevo/task.hpp"

namespace neuroevo {

class Controller {
 public:
  virtual ~Controller() = default;
  // Chooses actions[i] for every lane i with active[i] != 0; other entries are left unspecified.
  virtual void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) = 0;
  // For continuous-action tasks: fills the rows of active lanes of `outputs` (lanes × num_actions) with values in
  // [0, 1]. Policies that only choose among discrete actions throw UsageError.
  virtual void act_continuous(const Observations& obs, std::span<const std::uint8_t> active, Observations& outputs);
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual std::string kind() const = 0;
  // The observation size and number of actions the policy was built for (checked against a task before use).
  virtual int observation_size() const = 0;
  virtual int num_actions() const = 0;
  // A fresh controller for a batch of `lanes` episodes that start now.
  virtual std::unique_ptr<Controller> controller(int lanes) const = 0;
  // JSON holding "kind" and everything needed to rebuild the policy with Registry::load_policy.
  virtual nlohmann::json to_json() const = 0;
};

// A policy without per-episode state: it only implements `act`.
class StatelessPolicy : public Policy {
 public:
  virtual void act(const Observations& obs, std::span<const std::uint8_t> active, std::span<int> actions) const = 0;
  std::unique_ptr<Controller> controller(int lanes) const override;
};

}  // namespace neuroevo
