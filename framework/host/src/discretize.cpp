#include "neuroevo/host/discretize.hpp"

#include <fmt/format.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {
namespace {

// An inner batch driven by discrete actions: each decision turns every active lane's index into its box values.
class DiscretizedBatch final : public EpisodeBatch {
 public:
  DiscretizedBatch(const DiscretizedTask& task, std::unique_ptr<EpisodeBatch> inner, const ActionSpace& box)
      : task_(task),
        inner_(std::move(inner)),
        values_(box, inner_->lanes()),
        row_(static_cast<std::size_t>(box.size())) {}

  int lanes() const override { return inner_->lanes(); }
  const Observations& observations() const override { return inner_->observations(); }
  std::span<const std::uint8_t> active() const override { return inner_->active(); }
  std::span<const std::uint8_t> new_trial() const override { return inner_->new_trial(); }
  void step(const ActionBatch& actions) override {
    const auto active = inner_->active();
    for (std::size_t i = 0; i < active.size(); ++i) {
      if (active[i] == 0) continue;
      task_.values(actions.index[i], row_);
      for (std::size_t j = 0; j < row_.size(); ++j)
        values_.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row_[j];
    }
    inner_->step(values_);
  }
  double last_reward(int lane) const override { return inner_->last_reward(lane); }
  Outcome outcome(int lane) const override { return inner_->outcome(lane); }
  std::vector<std::string> info_names() const override { return inner_->info_names(); }
  void info(int lane, std::span<double> out) const override { inner_->info(lane, out); }

 private:
  const DiscretizedTask& task_;
  std::unique_ptr<EpisodeBatch> inner_;
  ActionBatch values_;       // the box values handed to the inner batch
  std::vector<double> row_;  // one lane's values
};

// A discrete policy of the adapter's space acting in the inner task's box space (for the inner task's report).
class LevelPolicy final : public Policy {
 public:
  LevelPolicy(const DiscretizedTask& task, const Policy& policy) : task_(task), policy_(policy) {}
  std::string kind() const override { return policy_.kind(); }
  int observation_size() const override { return policy_.observation_size(); }
  int action_count() const override { return task_.inner().action_space().size(); }
  bool supports(const ActionSpace& space) const override { return space == task_.inner().action_space(); }
  nlohmann::json to_json() const override { return policy_.to_json(); }
  std::unique_ptr<Controller> controller(int lanes) const override {
    return std::make_unique<LevelController>(task_, policy_.controller(lanes), lanes);
  }

 private:
  class LevelController final : public Controller {
   public:
    LevelController(const DiscretizedTask& task, std::unique_ptr<Controller> inner, int lanes)
        : task_(task),
          inner_(std::move(inner)),
          chosen_(task.action_space(), lanes),
          row_(static_cast<std::size_t>(task.inner().action_space().size())) {}
    void flush(std::span<const std::uint8_t> lanes) override { inner_->flush(lanes); }
    void act(const Observations& obs, std::span<const std::uint8_t> active, ActionBatch& actions) override {
      inner_->act(obs, active, chosen_);
      for (std::size_t i = 0; i < active.size(); ++i) {
        if (active[i] == 0) continue;
        task_.values(chosen_.index[i], row_);
        for (std::size_t j = 0; j < row_.size(); ++j)
          actions.values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row_[j];
      }
    }

   private:
    const DiscretizedTask& task_;
    std::unique_ptr<Controller> inner_;
    ActionBatch chosen_;  // the discrete policy's choices
    std::vector<double> row_;
  };
  const DiscretizedTask& task_;
  const Policy& policy_;
};

}  // namespace

DiscretizedTask::DiscretizedTask(std::unique_ptr<Task> inner, int levels)
    : inner_(std::move(inner)), box_(inner_->action_space()), levels_(levels) {
  if (box_.is_discrete())
    throw UsageError(
        fmt::format("task.action_levels: the task already has discrete actions ({}); drop the key", box_.describe()));
  if (levels < 2) throw UsageError(fmt::format("task.action_levels: {} levels; at least 2 are needed", levels));
  double count = 1.0;
  for (int i = 0; i < box_.size(); ++i) count *= levels;
  if (count > 4096)
    throw UsageError(
        fmt::format("task.action_levels: {}^{} = {} discrete actions; at most 4096", levels, box_.size(), count));
  for (int i = 0; i < box_.size(); ++i) {
    const auto d = static_cast<std::size_t>(i);
    std::vector<double> v(static_cast<std::size_t>(levels));
    for (int j = 0; j < levels; ++j)
      v[static_cast<std::size_t>(j)] =
          j == levels - 1 ? box_.high[d] : box_.low[d] + (box_.high[d] - box_.low[d]) * j / (levels - 1);
    level_values_.push_back(std::move(v));
  }
  std::vector<double> labels;
  if (box_.size() == 1) {
    labels = level_values_.front();
  } else {
    for (int a = 0; a < static_cast<int>(count); ++a) labels.push_back(a);
  }
  space_ = ActionSpace::discrete(std::move(labels));
}

void DiscretizedTask::values(int a, std::span<double> out) const {
  for (std::size_t i = 0; i < level_values_.size(); ++i) {
    out[i] = level_values_[i][static_cast<std::size_t>(a % levels_)];
    a /= levels_;
  }
}

std::unique_ptr<EpisodeBatch> DiscretizedTask::start(std::span<const Point> points) const {
  return std::make_unique<DiscretizedBatch>(*this, inner_->start(points), box_);
}

bool DiscretizedTask::solves(const Policy& policy) const {
  return inner_->solves(LevelPolicy(*this, policy));
}

TaskReport DiscretizedTask::report(const Policy& champion) const {
  return inner_->report(LevelPolicy(*this, champion));
}

}  // namespace neuroevo
