#include "neuroevo/task.hpp"

#include <algorithm>
#include <charconv>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/policy.hpp"

namespace neuroevo {

void EpisodeBatch::step_continuous(const Observations& /*outputs*/) {
  throw std::logic_error("this task has discrete actions: use step()");
}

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

Point Task::parse_point(const std::string& text) const {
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

nlohmann::json Task::report(const Policy& /*champion*/, const std::filesystem::path* /*out_dir*/) const {
  return nlohmann::json::object();
}

std::string Task::headline(const nlohmann::json& /*report*/) const {
  return {};
}

std::vector<Outcome> run_episodes(const Task& task, const Policy& policy, std::span<const Point> points,
                                  int batch_width) {
  std::vector<Outcome> outcomes;
  outcomes.reserve(points.size());
  const auto width = static_cast<std::size_t>(std::max(batch_width, 1));
  std::vector<int> actions;
  for (std::size_t first = 0; first < points.size(); first += width) {
    const auto chunk = points.subspan(first, std::min(width, points.size() - first));
    auto batch = task.start(chunk);
    auto controller = policy.controller(batch->lanes());
    actions.assign(chunk.size(), 0);
    if (task.continuous_actions()) {
      Observations outputs = Observations::Zero(static_cast<Eigen::Index>(chunk.size()), task.num_actions());
      while (batch->any_active()) {
        controller->act_continuous(batch->observations(), batch->active(), outputs);
        batch->step_continuous(outputs);
      }
    } else {
      while (batch->any_active()) {
        controller->act(batch->observations(), batch->active(), actions);
        batch->step(actions);
      }
    }
    for (int lane = 0; lane < batch->lanes(); ++lane) outcomes.push_back(batch->outcome(lane));
  }
  return outcomes;
}

}  // namespace neuroevo
