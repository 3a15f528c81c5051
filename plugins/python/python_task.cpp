// Tasks written in Python, and any Gymnasium environment, as neuroevo tasks (plugins/python/README.md).
//
//   task: {name: python, class: "my_envs:CartPole", kwargs: {length: 0.5}}   a class with Gymnasium's API
//   task: {name: gymnasium, id: CartPole-v1, kwargs: {}}                     gymnasium.make(id, **kwargs)
//
// Every lane of a batch is one environment, taken from a pool the task keeps (made on demand, reused across
// batches). A point is a seed: each episode starts with env.reset(seed=point), so an episode depends only on its
// point, whichever environment object of the pool plays it and on whichever thread. Training points are seeds below
// 2^30 drawn from the run's random stream; the test set is the seeds 2^30, 2^30 + 1, ... (never drawn for training).
// The outcome is the episode's return less `return_low` (clipped at 0: SBB's shared fitness needs outcomes ≥ 0);
// an episode is solved when its return reaches `solved_at` (by default the environment's reward_threshold), and the
// task's goal is Gymnasium's: a mean return over the test seeds at or above it.
//
// The plug-in links libpython. Loaded by the `neuroevo` executable it starts an interpreter (without Python's
// signal handlers, so Ctrl-C still checkpoints a run); loaded into a Python process (the neuroevo package) it uses
// that process's interpreter. Every call into Python holds the GIL; the evaluator's threads take turns.
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/embed.h>
#include <pybind11/numpy.h>

#include "neuroevo/errors.hpp"
#include "neuroevo/plugin.hpp"

namespace py = pybind11;

namespace {

using namespace neuroevo;

constexpr std::uint64_t kTestSeedBase = std::uint64_t{1} << 30;  // training seeds lie below, test seeds from here
constexpr double kSeedLimit = 2147483648.0;                      // 2^31: seeds a point may hold

struct PySettings {
  std::string target;  // python: "module:Class"; gymnasium: the environment id
  std::string kwargs;  // YAML flow map
  std::string path;    // folders put first on sys.path, ':'-separated
  int max_steps = 0;
  double return_low = 0.0;
  std::string solved_at;
  int test_seeds = 0;
  bool vector = false;
};

// Starts the interpreter once if this process has none (the `neuroevo` executable), and leaves the GIL free.
void ensure_python() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (Py_IsInitialized() != 0) return;
    // The host loaded this plug-in privately (RTLD_LOCAL): make libpython's symbols global, as compiled extension
    // modules (numpy's) expect of the process that imports them.
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&Py_IsInitialized), &info) != 0 && info.dli_fname != nullptr)
      dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);
    py::initialize_interpreter(/*init_signal_handlers=*/false);
    PyEval_SaveThread();  // the interpreter lives until the process ends; threads take the GIL as they need it
  });
}

// "ValueError: bad action" of the Python exception being handled.
std::string describe(const py::error_already_set& e) {
  return e.what();
}

// A Gymnasium space as the two kinds neuroevo knows: Discrete(n, start) and Box(low, high, shape).
struct Space {
  bool discrete = true;
  std::int64_t n = 0, start = 0;
  std::vector<double> low, high;
  std::vector<py::ssize_t> shape;
  py::object dtype;  // Box: the dtype actions are handed over in

  int size() const { return discrete ? 1 : static_cast<int>(low.size()); }
};

Space read_space(const py::handle& space, const std::string& what, const std::string& env) {
  Space s;
  if (space.is_none()) throw UsageError(fmt::format("{}: it has no {}", env, what));
  if (py::hasattr(space, "n")) {
    s.discrete = true;
    s.n = space.attr("n").cast<std::int64_t>();
    if (py::hasattr(space, "start")) s.start = space.attr("start").cast<std::int64_t>();
    if (s.n < 1) throw UsageError(fmt::format("{}: its {} is Discrete({}): it needs n ≥ 1", env, what, s.n));
    return s;
  }
  if (py::hasattr(space, "low") && py::hasattr(space, "high")) {
    s.discrete = false;
    auto np = py::module_::import("numpy");
    const auto low =
        py::array_t<double, py::array::c_style | py::array::forcecast>(np.attr("ravel")(space.attr("low")));
    const auto high =
        py::array_t<double, py::array::c_style | py::array::forcecast>(np.attr("ravel")(space.attr("high")));
    s.low.assign(low.data(), low.data() + low.size());
    s.high.assign(high.data(), high.data() + high.size());
    for (const auto& d : space.attr("shape")) s.shape.push_back(d.cast<py::ssize_t>());
    s.dtype = py::hasattr(space, "dtype") ? py::object(space.attr("dtype")) : py::object(np.attr("float64"));
    if (s.low.empty() || s.low.size() != s.high.size())
      throw UsageError(fmt::format("{}: its {} is a Box without as many low as high bounds", env, what));
    return s;
  }
  throw UsageError(fmt::format("{}: its {} ({}) is neither Discrete (with n) nor Box (with low and high)", env, what,
                               py::str(space).cast<std::string>()));
}

// What the task knows of its environments once, from the first one made.
struct EnvShape {
  Space observation, action;
  int max_steps = 0;
  std::optional<double> threshold;
};

// Makes environments and hands them out; every member is used with the GIL held.
class EnvFactory {
 public:
  EnvFactory(std::string kind, const PySettings& s) : kind_(std::move(kind)), s_(s) {
    name_ = fmt::format("task {} ({})", kind_, s_.target);
    py::gil_scoped_acquire gil;
    try {
      open();
    } catch (...) {
      drop();  // Python objects go while the GIL is held
      throw;
    }
  }
  ~EnvFactory() {
    py::gil_scoped_acquire gil;
    drop();
  }
  EnvFactory(const EnvFactory&) = delete;
  EnvFactory& operator=(const EnvFactory&) = delete;

  const std::string& name() const { return name_; }
  const EnvShape& shape() const { return shape_; }
  bool vector() const { return s_.vector; }

  // One environment (the GIL held): from the pool, or new.
  py::object take() {
    if (!pool_.empty()) {
      py::object e = std::move(pool_.back());
      pool_.pop_back();
      return e;
    }
    return make();
  }
  // A vector environment of `lanes` environments (the GIL held).
  py::object take_vector(int lanes) {
    for (auto it = vector_pool_.begin(); it != vector_pool_.end(); ++it) {
      if (it->first == lanes) {
        py::object e = std::move(it->second);
        vector_pool_.erase(it);
        return e;
      }
    }
    return make_vector(lanes);
  }
  // Returns what take or take_vector gave (lanes: 0 for a single environment).
  void give_back(py::object env, int lanes) {
    if (!env) return;
    if (lanes == 0)
      pool_.push_back(std::move(env));
    else
      vector_pool_.emplace_back(lanes, std::move(env));
  }

 private:
  // Imports what the task names and reads the spaces and limits off one environment (the GIL held).
  void open() {
    try {
      auto sys = py::module_::import("sys");
      std::size_t pos = 0;
      int at = 0;
      while (pos < s_.path.size()) {
        const std::size_t end = std::min(s_.path.find(':', pos), s_.path.size());
        if (end > pos) sys.attr("path").attr("insert")(at++, s_.path.substr(pos, end - pos));
        pos = end + 1;
      }
      kwargs_ = py::module_::import("yaml").attr("safe_load")(s_.kwargs);
      if (kwargs_.is_none()) kwargs_ = py::dict();
      if (!py::isinstance<py::dict>(kwargs_))
        throw UsageError(fmt::format("{}: task.kwargs must be a map, got {}", name_, s_.kwargs));
      if (kind_ == "gymnasium") {
        try {
          module_ = py::module_::import("gymnasium");
        } catch (const py::error_already_set& e) {
          throw UsageError(fmt::format(
              "{}: cannot import the Python package 'gymnasium' ({}). It is not a Debian package: clone "
              "github.com/Farama-Foundation/Gymnasium and put that folder on PYTHONPATH (it needs python3-numpy, "
              "python3-cloudpickle, python3-typing-extensions and a module named farama_notifications, which may "
              "be empty); plugins/python/README.md",
              name_, describe(e)));
        }
      } else {
        const auto colon = s_.target.rfind(':');
        if (colon == std::string::npos || colon == 0 || colon + 1 == s_.target.size())
          throw UsageError(fmt::format("{}: task.class must be 'module:Class', got '{}'", name_, s_.target));
        const std::string module = s_.target.substr(0, colon), cls = s_.target.substr(colon + 1);
        try {
          module_ = py::module_::import(module.c_str());
        } catch (const py::error_already_set& e) {
          throw UsageError(fmt::format("{}: cannot import module '{}' ({}); is its folder on task.path or PYTHONPATH?",
                                       name_, module, describe(e)));
        }
        if (!py::hasattr(module_, cls.c_str()))
          throw UsageError(fmt::format("{}: module '{}' has no '{}'", name_, module, cls));
        class_ = module_.attr(cls.c_str());
      }
      // One environment tells the spaces and the limits.
      py::object first = s_.vector ? make_vector(1) : make();
      const py::object obs_space =
          py::getattr(first, s_.vector ? "single_observation_space" : "observation_space", py::none());
      const py::object act_space = py::getattr(first, s_.vector ? "single_action_space" : "action_space", py::none());
      shape_.observation = read_space(obs_space, "observation_space", name_);
      shape_.action = read_space(act_space, "action_space", name_);
      const py::object spec = py::getattr(first, "spec", py::none());
      if (s_.max_steps > 0) {
        shape_.max_steps = s_.max_steps;
      } else if (!spec.is_none() && !py::getattr(spec, "max_episode_steps", py::none()).is_none()) {
        shape_.max_steps = spec.attr("max_episode_steps").cast<int>();
      } else {
        throw UsageError(fmt::format("{}: the environment has no spec.max_episode_steps: give task.max_steps", name_));
      }
      if (!s_.solved_at.empty() && s_.solved_at != "none") {
        std::size_t used = 0;
        double x = 0;
        try {
          x = std::stod(s_.solved_at, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != s_.solved_at.size() || !std::isfinite(x))
          throw UsageError(
              fmt::format("{}: task.solved_at must be a number, 'none' or empty, got '{}'", name_, s_.solved_at));
        shape_.threshold = x;
      } else if (s_.solved_at.empty() && !spec.is_none() &&
                 !py::getattr(spec, "reward_threshold", py::none()).is_none()) {
        shape_.threshold = spec.attr("reward_threshold").cast<double>();
      }
      give_back(std::move(first), s_.vector ? 1 : 0);
    } catch (const py::error_already_set& e) {
      throw UsageError(fmt::format("{}: {}", name_, describe(e)));
    }
  }
  void drop() {
    pool_.clear();
    vector_pool_.clear();
    shape_.observation.dtype = py::object();
    shape_.action.dtype = py::object();
    kwargs_ = py::object();
    class_ = py::object();
    module_ = py::object();
  }

  py::object make() {
    const auto kw = py::reinterpret_borrow<py::dict>(kwargs_);
    if (kind_ == "gymnasium") {
      try {
        return module_.attr("make")(s_.target, **kw);
      } catch (const py::error_already_set& e) {
        throw UsageError(fmt::format("{}: gymnasium.make('{}') failed: {}", name_, s_.target, describe(e)));
      }
    }
    return class_(**kw);
  }
  py::object make_vector(int lanes) {
    const auto kw = py::reinterpret_borrow<py::dict>(kwargs_);
    return class_(py::arg("num_envs") = lanes, **kw);
  }

  std::string kind_;
  PySettings s_;
  std::string name_;
  EnvShape shape_;
  py::object module_, class_, kwargs_;
  std::vector<py::object> pool_;
  std::vector<std::pair<int, py::object>> vector_pool_;
};

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// Checks an observation (one lane's, or `rows` lanes' of a vector environment) and copies it into `obs`; with
// `only`, the rows r with only[r] == 0 (lanes whose episode has ended) are neither checked nor copied.
void store_observation(const EnvFactory& f, const py::handle& value, Observations& obs, int first_row, int rows,
                       const char* call, const std::uint8_t* only = nullptr) {
  DoubleArray a;
  try {
    a = DoubleArray(py::reinterpret_borrow<py::object>(value));
  } catch (const py::error_already_set& e) {
    throw std::runtime_error(fmt::format("{}: {} returned an observation that is not an array of numbers ({})",
                                         f.name(), call, describe(e)));
  }
  const int width = f.shape().observation.size();
  if (a.size() != static_cast<py::ssize_t>(width) * rows)
    throw std::runtime_error(fmt::format("{}: {} returned an observation of {} values; the observation space has {}",
                                         f.name(), call, a.size() / std::max(rows, 1), width));
  const double* data = a.data();
  for (int r = 0; r < rows; ++r) {
    if (only != nullptr && only[r] == 0) continue;
    for (int j = 0; j < width; ++j) {
      const double x =
          data[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) + static_cast<std::size_t>(j)];
      if (!std::isfinite(x))
        throw std::runtime_error(
            fmt::format("{}: {} returned an observation with {} in place {}", f.name(), call, x, j));
      obs(first_row + r, j) = x;
    }
  }
}

// The Python value of lane i's action.
py::object action_value(const EnvFactory& f, const ActionBatch& actions, int lane) {
  const Space& a = f.shape().action;
  if (a.discrete) return py::int_(actions.index[static_cast<std::size_t>(lane)] + a.start);
  DoubleArray v(a.shape);
  auto* out = v.mutable_data();
  for (int j = 0; j < a.size(); ++j) out[j] = actions.values(lane, j);
  return v.attr("astype")(a.dtype);
}

class PyBatch final : public EpisodeBatch {
 public:
  PyBatch(EnvFactory& f, std::span<const Point> points)
      : f_(f),
        lanes_(static_cast<int>(points.size())),
        obs_(static_cast<Eigen::Index>(points.size()), f.shape().observation.size()),
        active_(points.size(), 1),
        steps_(points.size(), 0),
        return_(points.size(), 0.0),
        last_(points.size(), 0.0) {
    py::gil_scoped_acquire gil;
    try {
      reset(points);
    } catch (...) {
      give_back_all();  // Python objects go while the GIL is held
      throw;
    }
  }
  ~PyBatch() override {
    py::gil_scoped_acquire gil;
    give_back_all();
  }
  PyBatch(const PyBatch&) = delete;
  PyBatch& operator=(const PyBatch&) = delete;

  int lanes() const override { return lanes_; }
  const Observations& observations() const override { return obs_; }
  std::span<const std::uint8_t> active() const override { return active_; }

  void step(const ActionBatch& actions) override {
    py::gil_scoped_acquire gil;
    try {
      if (f_.vector())
        step_vector(actions);
      else
        for (int i = 0; i < lanes_; ++i)
          if (active_[static_cast<std::size_t>(i)] != 0) step_lane(i, actions);
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(fmt::format("{}: step raised {}", f_.name(), describe(e)));
    }
  }

  double last_reward(int lane) const override { return last_[static_cast<std::size_t>(lane)]; }
  Outcome outcome(int lane) const override {
    const auto i = static_cast<std::size_t>(lane);
    const auto& threshold = f_.shape().threshold;
    return {std::max(0.0, return_[i] - low_), threshold.has_value() && return_[i] >= *threshold, steps_[i]};
  }
  std::vector<std::string> info_names() const override { return {"reward", "return"}; }
  void info(int lane, std::span<double> out) const override {
    out[0] = last_[static_cast<std::size_t>(lane)];
    out[1] = return_[static_cast<std::size_t>(lane)];
  }

  void set_return_low(double low) { low_ = low; }

 private:
  void give_back_all() {
    f_.give_back(std::move(vector_), lanes_);
    for (auto& e : envs_) f_.give_back(std::move(e), 0);
    envs_.clear();
  }

  void reset(std::span<const Point> points) {
    try {
      if (f_.vector()) {
        py::list seeds;
        for (const auto& p : points) seeds.append(static_cast<std::int64_t>(p.values.at(0)));
        vector_ = f_.take_vector(lanes_);
        const py::tuple got = vector_.attr("reset")(py::arg("seed") = seeds);
        store_observation(f_, got[0], obs_, 0, lanes_, "reset");
        return;
      }
      envs_.reserve(points.size());
      for (int i = 0; i < lanes_; ++i) {
        envs_.push_back(f_.take());
        const auto seed = static_cast<std::int64_t>(points[static_cast<std::size_t>(i)].values.at(0));
        const py::object got = envs_.back().attr("reset")(py::arg("seed") = seed);
        store_observation(f_, reset_observation(got), obs_, i, 1, "reset");
      }
    } catch (const py::error_already_set& e) {
      throw std::runtime_error(fmt::format("{}: reset raised {}", f_.name(), describe(e)));
    }
  }
  // reset returns (observation, info) in Gymnasium's API.
  py::object reset_observation(const py::object& got) const {
    if (!py::isinstance<py::tuple>(got) || py::len(got) != 2)
      throw std::runtime_error(
          fmt::format("{}: reset must return (observation, info) as Gymnasium's API does", f_.name()));
    return got.cast<py::tuple>()[0];
  }

  void finish(std::size_t i, double reward, bool terminated, bool truncated) {
    if (!std::isfinite(reward))
      throw std::runtime_error(fmt::format("{}: step returned the reward {}", f_.name(), reward));
    last_[i] = reward;
    return_[i] += reward;
    ++steps_[i];
    if (terminated || truncated || steps_[i] >= f_.shape().max_steps) active_[i] = 0;
  }

  void step_lane(int lane, const ActionBatch& actions) {
    const py::object got = envs_[static_cast<std::size_t>(lane)].attr("step")(action_value(f_, actions, lane));
    if (!py::isinstance<py::tuple>(got) || py::len(got) != 5)
      throw std::runtime_error(
          fmt::format("{}: step must return (observation, reward, terminated, truncated, info) as Gymnasium's API does",
                      f_.name()));
    const auto t = got.cast<py::tuple>();
    store_observation(f_, t[0], obs_, lane, 1, "step");
    finish(static_cast<std::size_t>(lane), t[1].cast<double>(), t[2].cast<bool>(), t[3].cast<bool>());
  }

  void step_vector(const ActionBatch& actions) {
    const Space& a = f_.shape().action;
    py::object batch;
    if (a.discrete) {
      py::array_t<std::int64_t> v(lanes_);
      auto* out = v.mutable_data();
      for (int i = 0; i < lanes_; ++i)
        out[i] = (active_[static_cast<std::size_t>(i)] != 0 ? actions.index[static_cast<std::size_t>(i)] : 0) + a.start;
      batch = v;
    } else {
      std::vector<py::ssize_t> shape{lanes_};
      shape.insert(shape.end(), a.shape.begin(), a.shape.end());
      DoubleArray v(shape);
      auto* out = v.mutable_data();
      for (int i = 0; i < lanes_; ++i)
        for (int j = 0; j < a.size(); ++j)
          out[static_cast<std::size_t>(i) * static_cast<std::size_t>(a.size()) + static_cast<std::size_t>(j)] =
              active_[static_cast<std::size_t>(i)] != 0 ? actions.values(i, j) : a.low[static_cast<std::size_t>(j)];
      batch = v.attr("astype")(a.dtype);
    }
    const py::object got = vector_.attr("step")(batch);
    if (!py::isinstance<py::tuple>(got) || py::len(got) != 5)
      throw std::runtime_error(fmt::format(
          "{}: a vector environment's step must return (observations, rewards, terminations, truncations, infos)",
          f_.name()));
    const auto t = got.cast<py::tuple>();
    store_observation(f_, t[0], obs_, 0, lanes_, "step", active_.data());
    const DoubleArray rewards(py::reinterpret_borrow<py::object>(t[1]));
    const py::array_t<bool, py::array::c_style | py::array::forcecast> term(py::reinterpret_borrow<py::object>(t[2]));
    const py::array_t<bool, py::array::c_style | py::array::forcecast> trunc(py::reinterpret_borrow<py::object>(t[3]));
    if (rewards.size() != lanes_ || term.size() != lanes_ || trunc.size() != lanes_)
      throw std::runtime_error(
          fmt::format("{}: step returned {} rewards for {} environments", f_.name(), rewards.size(), lanes_));
    for (int i = 0; i < lanes_; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (active_[u] == 0) continue;  // an ended lane's values (an automatic reset's) are not read
      finish(u, rewards.data()[i], term.data()[i], trunc.data()[i]);
    }
  }

  EnvFactory& f_;
  int lanes_;
  Observations obs_;
  std::vector<std::uint8_t> active_;
  std::vector<int> steps_;
  std::vector<double> return_, last_;
  std::vector<py::object> envs_;
  py::object vector_;
  double low_ = 0.0;
};

class PyTask final : public Task, public Starts {
 public:
  PyTask(std::string kind, const PySettings& s) : s_(s), factory_(std::make_unique<EnvFactory>(std::move(kind), s)) {}

  int observation_size() const override { return factory_->shape().observation.size(); }
  // The environment's observation space: a Box's low and high, a Discrete's first and last value.
  ObservationBounds observation_bounds() const override {
    const Space& o = factory_->shape().observation;
    if (o.discrete) return {{static_cast<double>(o.start)}, {static_cast<double>(o.start + o.n - 1)}};
    return {o.low, o.high};
  }
  ActionSpace action_space() const override {
    const Space& a = factory_->shape().action;
    if (!a.discrete) return ActionSpace::box(a.low, a.high);
    std::vector<double> labels;
    for (std::int64_t k = 0; k < a.n; ++k) labels.push_back(static_cast<double>(a.start + k));
    return ActionSpace::discrete(std::move(labels));
  }
  int max_steps() const override { return factory_->shape().max_steps; }
  std::pair<double, double> fitness_range() const override { return {0.0, std::numeric_limits<double>::infinity()}; }
  std::unique_ptr<EpisodeBatch> start(std::span<const Point> points) const override {
    auto batch = std::make_unique<PyBatch>(*factory_, points);
    batch->set_return_low(s_.return_low);
    return batch;
  }

  const Starts* starts() const override { return this; }
  Point initial_point(Rng& rng) const override { return {{static_cast<double>(rng.below(kTestSeedBase))}}; }
  // Seeds have no neighbours: an offspring of the surviving points is a fresh seed.
  Point offspring_point(std::span<const Point> /*survivors*/, Rng& rng) const override { return initial_point(rng); }
  std::vector<Point> test_points() const override {
    std::vector<Point> points;
    points.reserve(static_cast<std::size_t>(s_.test_seeds));
    for (int i = 0; i < s_.test_seeds; ++i)
      points.push_back({{static_cast<double>(kTestSeedBase + static_cast<std::uint64_t>(i))}});
    return points;
  }
  void check_point(const Point& p) const override {
    if (p.values.size() != 1 || !(p.values[0] >= 0.0) || p.values[0] >= kSeedLimit ||
        std::floor(p.values[0]) != p.values[0])
      throw UsageError(fmt::format("{}: a start point is one seed, an integer in [0, 2^31)", factory_->name()));
  }

  bool has_goal() const override { return factory_->shape().threshold.has_value(); }
  // Gymnasium's "solved": the mean return over the test seeds reaches the threshold.
  bool goal_is_success_point() const override { return false; }
  bool solves(const Policy& policy) const override {
    const auto& threshold = factory_->shape().threshold;
    return threshold.has_value() && s_.test_seeds > 0 && test_mean_return(policy) >= *threshold;
  }
  TaskReport report(const Policy& champion) const override {
    TaskReport r;
    if (s_.test_seeds == 0) return r;
    const double mean = test_mean_return(champion);
    r.metrics["test_mean_return"] = mean;
    r.headline = fmt::format("champion: mean return {:.2f} over {} held-out seeds", mean, s_.test_seeds);
    if (const auto& t = factory_->shape().threshold)
      r.headline += fmt::format(" (solved at {}: {})", *t, mean >= *t ? "solved" : "not solved");
    return r;
  }

 private:
  double test_mean_return(const Policy& policy) const {
    const auto points = test_points();
    const auto outcomes = run_episodes(*this, policy, points);
    double sum = 0.0;
    for (const auto& o : outcomes) sum += o.fitness + s_.return_low;
    return sum / static_cast<double>(outcomes.size());
  }

  PySettings s_;
  std::unique_ptr<EnvFactory> factory_;
};

SettingsSchema<PySettings> common(SettingsSchema<PySettings> s) {
  s.map("kwargs", &PySettings::kwargs, "Keyword arguments for the environment (a YAML map).")
      .text("path", &PySettings::path, "", "Folders put first on Python's sys.path (':'-separated).")
      .integer("max_steps", &PySettings::max_steps, 0, 0, 100000000,
               "Decisions per episode at most (0: the environment's spec.max_episode_steps).")
      .real("return_low", &PySettings::return_low, 0.0, -1e12, 1e12,
            "The outcome is the episode's return less this (clipped at 0): the lowest return an episode can have.")
      .text("solved_at", &PySettings::solved_at, "",
            "Return at which an episode counts as solved (empty: the environment's spec.reward_threshold; none: "
            "never).")
      .integer("test_seeds", &PySettings::test_seeds, 100, 0, 1000000,
               "Held-out seeds the champion is tested on (2^30, 2^30 + 1, ...).");
  return s;
}

// The factory of task `kind`: refuses an empty target with `missing`, starts Python if need be, builds the task.
auto factory(const char* kind, const char* missing) {
  return [kind, missing](const PySettings& s) -> std::unique_ptr<Task> {
    if (s.target.empty()) throw UsageError(fmt::format("task {}: {}", kind, missing));
    ensure_python();
    return std::make_unique<PyTask>(kind, s);
  };
}

void register_python_tasks(Registrar& r) {
  SettingsSchema<PySettings> py_task;
  py_task.text("class", &PySettings::target, "", "The environment class, as module:Class (Gymnasium's API).")
      .flag("vector", &PySettings::vector, false,
            "The class is a vector environment: Class(num_envs=n, **kwargs), reset(seed=[...]), step(actions) "
            "with one row per environment, single_observation_space and single_action_space.");
  py_task = common(std::move(py_task));
  r.add_task("python", "A task written in Python with Gymnasium's API (task.class: module:Class)", py_task,
             factory("python", "give task.class (module:Class)"));

  SettingsSchema<PySettings> gym;
  gym.text("id", &PySettings::target, "", "The Gymnasium environment id (CartPole-v1, Pendulum-v1, ...).");
  gym = common(std::move(gym));
  r.add_task("gymnasium", "Any Gymnasium environment, gymnasium.make(task.id, **task.kwargs)", gym,
             factory("gymnasium", "give task.id (e.g. CartPole-v1)"));
}

}  // namespace

NEUROEVO_PLUGIN(register_python_tasks)
