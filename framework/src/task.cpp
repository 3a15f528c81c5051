#include "neuroevo/task.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/policy.hpp"

namespace neuroevo {

ActionSpace ActionSpace::discrete(std::vector<double> labels) {
  if (labels.empty()) throw std::invalid_argument("a discrete action space needs at least one action");
  ActionSpace s;
  s.kind = Kind::Discrete;
  s.labels = std::move(labels);
  return s;
}

ActionSpace ActionSpace::box(std::vector<double> low, std::vector<double> high) {
  if (low.empty() || low.size() != high.size())
    throw std::invalid_argument("a box action space needs as many low as high bounds, at least one");
  for (std::size_t i = 0; i < low.size(); ++i)
    if (!(low[i] <= high[i])) throw std::invalid_argument("a box action space needs low <= high in every dimension");
  ActionSpace s;
  s.kind = Kind::Box;
  s.low = std::move(low);
  s.high = std::move(high);
  return s;
}

int ActionSpace::size() const {
  return static_cast<int>(is_discrete() ? labels.size() : low.size());
}

std::string ActionSpace::describe() const {
  if (is_discrete()) return fmt::format("discrete({}): {}", size(), fmt::join(labels, ", "));
  std::vector<std::string> dims;
  for (std::size_t i = 0; i < low.size(); ++i) dims.push_back(fmt::format("[{}, {}]", low[i], high[i]));
  return fmt::format("box({}): {}", size(), fmt::join(dims, " × "));
}

ActionBatch::ActionBatch(ActionSpace s, int lanes)
    : space(std::move(s)),
      index(space.is_discrete() ? static_cast<std::size_t>(lanes) : 0, 0),
      values(space.is_discrete() ? Observations(0, 0) : Observations::Zero(lanes, space.size())) {}

bool EpisodeBatch::any_active() const {
  const auto a = active();
  return std::any_of(a.begin(), a.end(), [](std::uint8_t x) { return x != 0; });
}

std::vector<std::string> Task::observation_names() const {
  std::vector<std::string> names;
  names.reserve(static_cast<std::size_t>(observation_size()));
  for (int i = 0; i < observation_size(); ++i) names.push_back(fmt::format("obs{}", i));
  return names;
}

ObservationBounds Task::observation_bounds() const {
  const auto n = static_cast<std::size_t>(observation_size());
  return {std::vector<double>(n, -std::numeric_limits<double>::infinity()),
          std::vector<double>(n, std::numeric_limits<double>::infinity())};
}

double Starts::distance(const Point& a, const Point& b) const {
  const std::size_t n = std::max(a.values.size(), b.values.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = (i < a.values.size() ? a.values[i] : 0.0) - (i < b.values.size() ? b.values[i] : 0.0);
    sum += d * d;
  }
  return std::sqrt(sum);
}

std::optional<double> test_coverage(const Starts& starts, std::span<const Point> points) {
  const auto radius = starts.coverage_radius();
  if (!radius) return std::nullopt;
  int counted = 0;
  int covered = 0;
  for (const Point& t : starts.test_points()) {
    if (!starts.test_point_counts(t)) continue;
    ++counted;
    if (std::any_of(points.begin(), points.end(), [&](const Point& p) { return starts.distance(t, p) <= *radius; }))
      ++covered;
  }
  if (counted == 0) return std::nullopt;
  return static_cast<double>(covered) / static_cast<double>(counted);
}

std::size_t distinct_points(std::span<const Point> points) {
  std::vector<std::vector<double>> values;
  values.reserve(points.size());
  for (const Point& p : points) values.push_back(p.values);
  std::sort(values.begin(), values.end());
  return static_cast<std::size_t>(std::unique(values.begin(), values.end()) - values.begin());
}

Point Starts::parse_point(const std::string& text) const {
  Point p;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    const std::string item = text.substr(pos, end - pos);
    double x = 0;
    const auto* first = item.data();
    const auto* last = item.data() + item.size();
    auto [ptr, ec] = std::from_chars(first, last, x);
    if (item.empty() || ec != std::errc() || ptr != last)
      throw UsageError(fmt::format("start point '{}': '{}' is not a number", text, item));
    p.values.push_back(x);
    pos = end + 1;
  }
  return p;
}

std::vector<Outcome> run_episodes(const Task& task, const Policy& policy, std::span<const Point> points,
                                  int batch_width) {
  std::vector<Outcome> outcomes;
  outcomes.reserve(points.size());
  const auto width = static_cast<std::size_t>(std::max(batch_width, 1));
  const ActionSpace space = task.action_space();
  for (std::size_t first = 0; first < points.size(); first += width) {
    const auto chunk = points.subspan(first, std::min(width, points.size() - first));
    auto batch = task.start(chunk);
    const auto got = play_batch(policy, *batch, space);
    outcomes.insert(outcomes.end(), got.begin(), got.end());
  }
  return outcomes;
}

std::vector<Outcome> play_batch(const Policy& policy, EpisodeBatch& batch, const ActionSpace& space) {
  auto controller = policy.controller(batch.lanes());
  ActionBatch actions(space, batch.lanes());
  while (batch.any_active()) {
    decide(*controller, batch, actions);
    batch.step(actions);
  }
  std::vector<Outcome> outcomes;
  outcomes.reserve(static_cast<std::size_t>(batch.lanes()));
  for (int lane = 0; lane < batch.lanes(); ++lane) outcomes.push_back(batch.outcome(lane));
  return outcomes;
}

namespace {
// Rows [from_first, from_first + n) of `from` into rows [to_first, to_first + n) of `to`, both column-major with the
// same columns: one contiguous run per column, one value per column for a policy of one lane (an Eigen block
// assignment was most of such a policy's bookkeeping per decision).
void copy_rows(const Observations& from, Eigen::Index from_first, Observations& to, Eigen::Index to_first,
               Eigen::Index n) {
  if (from.cols() != to.cols() || from_first + n > from.rows() || to_first + n > to.rows())
    throw std::logic_error("run_together: a policy's rows do not fit the batch's");
  for (Eigen::Index j = 0; j < from.cols(); ++j) {
    const double* src = from.data() + j * from.rows() + from_first;
    double* dst = to.data() + j * to.rows() + to_first;
    if (n == 1) {
      *dst = *src;
    } else {
      std::copy_n(src, n, dst);
    }
  }
}
}  // namespace

std::vector<Outcome> run_together(const Task& task, std::span<const PolicyEpisodes> groups) {
  std::vector<Point> points;
  for (const auto& g : groups) points.insert(points.end(), g.points.begin(), g.points.end());
  if (points.empty()) return {};
  auto batch = task.start(points);
  const ActionSpace space = task.action_space();
  struct Member {
    std::unique_ptr<Controller> controller;
    ActionBatch actions;
    Observations obs;
    Eigen::Index first = 0, lanes = 0;
  };
  std::vector<Member> members;
  members.reserve(groups.size());
  Eigen::Index first = 0;
  for (const auto& g : groups) {
    const auto n = static_cast<Eigen::Index>(g.points.size());
    if (n > 0)
      members.push_back({g.policy->controller(static_cast<int>(n)), ActionBatch(space, static_cast<int>(n)),
                         Observations(), first, n});
    first += n;
  }
  ActionBatch all(space, batch->lanes());
  const bool discrete = space.is_discrete();
  // The members with a running lane. A lane that has ended never runs again (EpisodeBatch::active), so a policy whose
  // episodes have all ended leaves the list and is asked nothing more, as in a batch of its own; the others keep their
  // order. Every lane belongs to a member, so the batch has a running lane exactly while the list is not empty.
  std::vector<Member*> running;
  running.reserve(members.size());
  for (auto& m : members) running.push_back(&m);
  auto ended = [&](const Member* m, std::span<const std::uint8_t> active) {
    const auto mine = active.subspan(static_cast<std::size_t>(m->first), static_cast<std::size_t>(m->lanes));
    return std::none_of(mine.begin(), mine.end(), [](std::uint8_t a) { return a != 0; });
  };
  while (true) {
    const auto active = batch->active();
    std::erase_if(running, [&](const Member* m) { return ended(m, active); });
    if (running.empty()) break;
    const Observations& obs = batch->observations();
    const auto trial = batch->new_trial();
    for (Member* m : running) {
      const auto f = static_cast<std::size_t>(m->first), n = static_cast<std::size_t>(m->lanes);
      if (!trial.empty()) m->controller->flush(trial.subspan(f, n));
      if (m->obs.rows() != m->lanes || m->obs.cols() != obs.cols()) m->obs.resize(m->lanes, obs.cols());
      copy_rows(obs, m->first, m->obs, 0, m->lanes);
      m->controller->act(m->obs, active.subspan(f, n), m->actions);
      if (discrete)
        std::copy(m->actions.index.begin(), m->actions.index.end(), all.index.begin() + m->first);
      else
        copy_rows(m->actions.values, 0, all.values, m->first, m->lanes);
    }
    batch->step(all);
  }
  std::vector<Outcome> outcomes;
  outcomes.reserve(points.size());
  for (int lane = 0; lane < batch->lanes(); ++lane) outcomes.push_back(batch->outcome(lane));
  return outcomes;
}

bool solves_success_point(const Task& task, const Policy& policy) {
  const auto point = task.success_point();
  return point && run_episodes(task, policy, std::span<const Point>(&*point, 1)).front().solved;
}

bool Task::solves(const Policy& policy) const {
  return solves_success_point(*this, policy);
}

std::vector<Point> default_points(const Task& task) {
  if (const Starts* starts = task.starts()) return starts->test_points();
  return {Point{}};
}

}  // namespace neuroevo
