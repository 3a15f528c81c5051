#pragma once
// How an algorithm names its champion each generation among the candidates it evaluated (ChampionRule). The rule
// only names the champion: selection, breeding and every population are the same under every rule, so an arm with
// another rule runs the same populations as the default arm of the same seed. What the champion decides is what is
// reported of a run (champion.json, its swing-up, its test count), whether a level that ends solved stops the run
// (stop_when_solved) and which host `freeze_champion` keeps.
//   mean           the best mean outcome over the generation's points (the paper's champion; the default);
//   success_point  the best episode from the task's success point (the Acrobot swing-up's hanging start): a solved
//                  episode first, then the fewer decisions (the goal reached sooner), then its outcome fitness, then
//                  the mean. A generation whose points do not hold the success point names the mean's champion;
//   solved         the most points solved, then the mean (the generalist rather than the best scorer);
//   validation     the mean's champion, except at the last generation of a level (SBB) or of the run (NEAT): there
//                  every candidate also plays `validation_points` starts of the task's initial routine, drawn once
//                  per run from a stream of their own (never the test set), and the champion is the candidate that
//                  solves the most of those the task counts (Starts::test_point_counts), then the higher mean outcome
//                  on them, then the training mean. Those episodes are counted evaluations, like training ones.
// Ties go to the earlier candidate, as the default rule's always did.
#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "neuroevo/point_population.hpp"
#include "neuroevo/settings.hpp"
#include "neuroevo/task.hpp"

namespace neuroevo {

struct OutcomeTable;

enum class ChampionRule { Mean, SuccessPoint, Solved, Validation };

struct ChampionChoice {
  ChampionRule rule = ChampionRule::Mean;
  int validation_points = 100;  // the validation rule's starts
};

// The champion's index among the table's candidates (table: candidates × `points`, in this order). `mean` holds each
// candidate's mean outcome (or the algorithm's fitness that stands for it, e.g. NEAT's), one per candidate; the table
// may be empty for the mean rule. Throws std::invalid_argument when there is no candidate.
std::size_t choose_champion(ChampionRule rule, const OutcomeTable& table, std::span<const IdentifiedPoint> points,
                            const Task& task, std::span<const double> mean);

// The validation rule's starts: `count` draws of the task's initial routine from the stream of `seed` kept for
// them, under point ids no point population uses (so the evaluator's cache never mixes them with training points).
std::vector<IdentifiedPoint> validation_points(const Starts& starts, int count, std::uint64_t seed);
// The validation rule's champion: `validation` holds the candidates × validation_points outcomes, `mean` the
// candidates' training means (see the top of this file).
std::size_t choose_on_validation(const OutcomeTable& validation, std::span<const IdentifiedPoint> points,
                                 const Starts& starts, std::span<const double> mean);

// Throws UsageError naming `owner` when the task cannot support the rule (success_point without a success point,
// validation without a start distribution).
void check_champion_rule(ChampionRule rule, const Task& task, const std::string& owner);

// Declares the `champion` and `validation_points` keys in an algorithm's settings, bound to the ChampionChoice
// member `field`.
template <class S, class Field>
void add_champion_rule(SettingsSchema<S>& schema, Field field) {
  using C = ChampionRule;
  schema
      .choice("champion", member(field, &ChampionChoice::rule), "mean",
              std::vector<std::pair<std::string, C>>{{"mean", C::Mean},
                                                     {"success_point", C::SuccessPoint},
                                                     {"solved", C::Solved},
                                                     {"validation", C::Validation}},
              "How the champion is named among a generation's candidates: mean (the best mean outcome, the "
              "paper), success_point (the best episode from the task's success point: solved, then sooner), solved "
              "(the most points solved), or validation (at a level's last generation, the most validation starts "
              "solved). Only names the champion; the populations are the same.")
      .integer("validation_points", member(field, &ChampionChoice::validation_points), 100, 1, 100000,
               "champion: validation: starts of the task's initial routine every candidate plays at a level's last "
               "generation (counted evaluations; never the test set).");
}

}  // namespace neuroevo
