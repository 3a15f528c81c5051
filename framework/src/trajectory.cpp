#include "neuroevo/trajectory.hpp"

#include <array>
#include <vector>

#include <fmt/format.h>

namespace neuroevo {

Outcome write_trajectory(std::ostream& out, const Task& task, const Point& start,
                         const std::function<std::optional<int>(const Observations&)>& next_action) {
  const std::array<Point, 1> points{start};
  auto batch = task.start(points);
  const auto names = batch->info_names();
  out << "step";
  for (const auto& n : names) out << ',' << n;
  out << '\n';
  std::vector<double> info(names.size());
  std::array<int, 1> action{0};
  while (batch->any_active()) {
    const auto a = next_action(batch->observations());
    if (!a) break;
    action[0] = *a;
    batch->step(action);
    batch->info(0, info);
    out << batch->outcome(0).steps;
    for (double v : info) out << ',' << fmt::format("{}", v);
    out << '\n';
  }
  return batch->outcome(0);
}

Outcome write_policy_trajectory(std::ostream& out, const Task& task, const Policy& policy, const Point& start) {
  auto controller = policy.controller(1);
  const std::array<std::uint8_t, 1> active{1};
  return write_trajectory(out, task, start, [&](const Observations& obs) -> std::optional<int> {
    std::array<int, 1> a{0};
    controller->act(obs, active, a);
    return a[0];
  });
}

}  // namespace neuroevo
