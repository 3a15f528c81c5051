#include "neuroevo/host/islands.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "neuroevo/champion.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/evaluator.hpp"
#include "neuroevo/json_int.hpp"
#include "neuroevo/random.hpp"

namespace neuroevo {

namespace {

// The evaluator ids the island champions play under when they are compared: above every id an algorithm gives its
// policies (they count from 1), so the cache never mixes them with an island's own.
constexpr std::uint64_t kChampionIdBase = std::uint64_t{1} << 63;
// The success point's id in that comparison: below the validation starts' ids (champion.cpp) and above any point
// population's.
constexpr std::uint64_t kSuccessPointId = std::uint64_t{1} << 61;

}  // namespace

std::uint64_t island_seed(std::uint64_t seed, int island) {
  if (island == 0) return seed;
  return Rng::stream(seed, {tag("island"), static_cast<std::uint64_t>(island)}).next();
}

Islands::Islands(const IslandSettings& s, Factory make) : s_(s), make_(std::move(make)) {
  if (s_.count < 1) throw std::invalid_argument("Islands: at least one island");
  per_island_ = make_()->planned_generations();
}

RunContext Islands::island_context(const RunContext& ctx, std::size_t k) const {
  return RunContext{ctx.task, ctx.evaluator, island_seed(ctx.seed, static_cast<int>(k))};
}

void Islands::initialize(RunContext& ctx) {
  if (s_.champion == IslandChampion::SuccessPoint && !ctx.task.success_point())
    throw UsageError(
        "experiment.island_champion: success_point compares the islands' champions on the task's success point, and "
        "this task has none");
  if (s_.champion == IslandChampion::Validation && ctx.task.starts() == nullptr)
    throw UsageError(
        "experiment.island_champion: validation draws its starts from the task's start distribution, and this task "
        "has none");
  islands_.clear();
  chosen_.reset();
  evaluated_ = false;
  finished_early_ = false;
  start_island(ctx);
}

void Islands::start_island(RunContext& ctx) {
  // The new island numbers its policies and points from 1 again: nothing cached for the last island may answer it.
  if (!islands_.empty()) ctx.evaluator.retain({}, {});
  auto island = make_();
  RunContext ictx = island_context(ctx, islands_.size());
  island->initialize(ictx);
  islands_.push_back(std::move(island));
}

GenerationReport Islands::run_generation(RunContext& ctx, int generation) {
  const auto k = static_cast<std::size_t>(generation / per_island_);
  if (k == islands_.size()) start_island(ctx);
  if (k + 1 != islands_.size())
    throw std::logic_error(fmt::format("Islands: generation {} is not the current island's", generation));
  RunContext ictx = island_context(ctx, k);
  GenerationReport report = islands_[k]->run_generation(ictx, generation % per_island_);
  report.extra.emplace_back("island", static_cast<double>(k));
  finished_early_ = islands_[k]->finished_early();
  if (finished_early_ || generation + 1 == planned_generations()) name_champion(ctx);
  return report;
}

void Islands::name_champion(RunContext& ctx) {
  const std::size_t n = islands_.size();
  std::vector<double> fitness(n);
  for (std::size_t i = 0; i < n; ++i) fitness[i] = islands_[i]->champion_fitness();
  if (finished_early_) {
    chosen_ = n - 1;  // the island that solved the task
    return;
  }
  if (s_.champion == IslandChampion::Fitness) {
    chosen_ = choose_champion(ChampionRule::Mean, OutcomeTable{}, {}, ctx.task, fitness);
    return;
  }
  std::vector<Candidate> candidates(n);
  for (std::size_t i = 0; i < n; ++i) candidates[i] = {kChampionIdBase + i, &islands_[i]->champion()};
  evaluated_ = true;
  if (s_.champion == IslandChampion::Validation) {
    const auto points = validation_points(*ctx.task.starts(), s_.validation_points, ctx.seed);
    chosen_ = choose_on_validation(ctx.evaluator.evaluate(candidates, points), points, *ctx.task.starts(), fitness);
    return;
  }
  // The champion rule's success_point comparison, on the success point alone.
  const std::vector<IdentifiedPoint> point{{kSuccessPointId, *ctx.task.success_point()}};
  chosen_ =
      choose_champion(ChampionRule::SuccessPoint, ctx.evaluator.evaluate(candidates, point), point, ctx.task, fitness);
}

std::vector<std::shared_ptr<const Policy>> Islands::population() const {
  std::vector<std::shared_ptr<const Policy>> all;
  for (const auto& island : islands_) {
    auto members = island->population();
    all.insert(all.end(), members.begin(), members.end());
  }
  return all;
}

std::vector<std::uint64_t> Islands::population_ids() const {
  // Only the last island's ids name what the evaluator holds; the earlier islands' were emptied with it.
  if (islands_.size() != 1) return {};
  return islands_.front()->population_ids();
}

std::optional<std::uint64_t> Islands::champion_id() const {
  if (chosen_ && evaluated_) return kChampionIdBase + *chosen_;
  if (chosen_.value_or(islands_.size() - 1) != islands_.size() - 1) return std::nullopt;
  return islands_.back()->champion_id();
}

nlohmann::json Islands::save_state() const {
  nlohmann::json states = nlohmann::json::array();
  for (const auto& island : islands_) states.push_back(island->save_state());
  nlohmann::json j{{"islands", std::move(states)}, {"evaluated", evaluated_}, {"finished_early", finished_early_}};
  j["chosen"] = chosen_ ? nlohmann::json(*chosen_) : nlohmann::json();
  return j;
}

void Islands::load_state(const nlohmann::json& state, RunContext& ctx) {
  const auto& states = state.at("islands");
  if (!states.is_array() || states.empty() || states.size() > static_cast<std::size_t>(s_.count))
    throw std::invalid_argument(fmt::format("islands: expected 1 to {} island states", s_.count));
  std::vector<std::unique_ptr<Algorithm>> loaded;
  for (std::size_t k = 0; k < states.size(); ++k) {
    auto island = make_();
    RunContext ictx = island_context(ctx, k);
    island->load_state(states[k], ictx);
    loaded.push_back(std::move(island));
  }
  std::optional<std::size_t> chosen;
  if (!state.at("chosen").is_null()) {
    chosen = json_int<std::size_t>(state.at("chosen"));
    if (*chosen >= loaded.size()) throw std::invalid_argument("islands: the champion's island was never started");
  }
  islands_ = std::move(loaded);
  chosen_ = chosen;
  evaluated_ = state.at("evaluated").get<bool>();
  finished_early_ = state.at("finished_early").get<bool>();
}

nlohmann::json Islands::summary_fields() const {
  nlohmann::json j = champion_island().summary_fields();
  j["islands"] = s_.count;
  j["champion_island"] = chosen_.value_or(islands_.size() - 1);
  return j;
}

}  // namespace neuroevo
