#include "random_search.hpp"

#include <numeric>

#include "neuroevo/errors.hpp"
#include "neuroevo/registry.hpp"

namespace neuroevo::random_search {

ParamSchema schema() {
  ParamSchema s;
  s.add_int("generations", 50, 1, 10000000, "Generations to run.")
      .add_int("samples", 8, 1, 100000, "Random policies sampled per generation.")
      .add_int("points", 20, 1, 100000, "Start points every policy is evaluated on (drawn once).")
      .add_double("weight_scale", 1.0, 1e-6, 1e6, "Standard deviation of the sampled weights.");
  return s;
}

RandomSearch::RandomSearch(const Params& p)
    : generations_(p.get_int32("generations")),
      samples_(p.get_int32("samples")),
      num_points_(p.get_int32("points")),
      scale_(p.get_double("weight_scale")) {}

void RandomSearch::initialize(RunContext& ctx) {
  if (ctx.task.continuous_actions())
    throw UsageError("random_search: linear policies choose discrete actions; this task needs continuous values");
  Rng rng = Rng::stream(ctx.seed, {tag("random_search/points")});
  points_ = PointPopulation(ctx.task, num_points_, rng);
  champion_.reset();
  champion_fitness_ = 0.0;
}

namespace {

double mean_fitness(const OutcomeTable& t, std::size_t c) {
  double sum = 0.0;
  for (std::size_t k = 0; k < t.num_points; ++k) sum += t.at(c, k).fitness;
  return sum / static_cast<double>(t.num_points);
}

}  // namespace

GenerationReport RandomSearch::run_generation(RunContext& ctx, int generation) {
  std::vector<LinearPolicy> sampled;
  std::vector<Candidate> candidates;
  sampled.reserve(static_cast<std::size_t>(samples_));
  for (int i = 0; i < samples_; ++i) {
    Rng rng = Rng::stream(
        ctx.seed, {tag("random_search/sample"), static_cast<std::uint64_t>(generation), static_cast<std::uint64_t>(i)});
    sampled.push_back(LinearPolicy::sample(ctx.task.observation_size(), ctx.task.num_actions(), scale_, rng));
  }
  for (int i = 0; i < samples_; ++i) {
    // ids 1, 2, ... in sampling order; unique over the run
    const auto id = static_cast<std::uint64_t>(generation) * static_cast<std::uint64_t>(samples_) + i + 1;
    candidates.push_back({id, &sampled[static_cast<std::size_t>(i)]});
  }
  const OutcomeTable table = ctx.evaluator.evaluate(candidates, points_.points());
  double sum = 0.0;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const double f = mean_fitness(table, c);
    sum += f;
    if (!champion_ || f > champion_fitness_) {
      champion_ = std::make_unique<LinearPolicy>(sampled[c]);
      champion_id_ = candidates[c].id;
      champion_fitness_ = f;
    }
  }
  const std::array<std::uint64_t, 1> live{champion_id_};
  ctx.evaluator.retain(live, points_.points());
  return {champion_fitness_, sum / samples_, {}};
}

nlohmann::json RandomSearch::save_state() const {
  return {{"points", points_.to_json()},
          {"champion", champion_ ? champion_->to_json() : nlohmann::json(nullptr)},
          {"champion_id", champion_id_},
          {"champion_fitness", champion_fitness_}};
}

void RandomSearch::load_state(const nlohmann::json& state, RunContext& /*ctx*/) {
  points_ = PointPopulation::from_json(state.at("points"));
  champion_.reset();
  if (!state.at("champion").is_null()) {
    auto p = LinearPolicy::from_json(state.at("champion"));
    champion_.reset(static_cast<LinearPolicy*>(p.release()));
  }
  champion_id_ = state.at("champion_id").get<std::uint64_t>();
  champion_fitness_ = state.at("champion_fitness").get<double>();
}

namespace {

void register_random_search(Registry& r) {
  r.add_algorithm({"random_search", "Baseline: sample random linear policies, keep the best", schema(),
                   [](const Params& p) -> std::unique_ptr<Algorithm> { return std::make_unique<RandomSearch>(p); },
                   ""});
  r.add_policy_kind({"linear", &LinearPolicy::from_json, ""});
}

}  // namespace
}  // namespace neuroevo::random_search

NEUROEVO_REGISTER(neuroevo::random_search::register_random_search)
