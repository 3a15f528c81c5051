// neuroevo._core: the C++ side of the Python package (python/neuroevo/__init__.py wraps it; docs/python.md).
//
// One registry per process: the built-in tasks and algorithms, the Python-task plug-in (tasks `python` and
// `gymnasium`) and the plug-ins on NEUROEVO_PLUGIN_PATH. A run or a study goes on a thread of its own while the
// calling thread waits without the GIL, so that Python tasks (which take the GIL) and progress callbacks can run; the
// waiting thread looks for Ctrl-C every 50 ms and, when it comes, asks the run to stop after its generation (a
// checkpoint, as the command line does), then raises KeyboardInterrupt.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "neuroevo/builtins.hpp"
#include "neuroevo/errors.hpp"
#include "neuroevo/host/config.hpp"
#include "neuroevo/host/io.hpp"
#include "neuroevo/host/runner.hpp"
#include "progress.hpp"
#include "study.hpp"

namespace py = pybind11;
using namespace neuroevo;

namespace {

// Never destroyed: plug-in libraries stay loaded until the process ends, after Python has let go of everything.
Registry& registry() {
  static Registry* r = [] {
    auto* reg = new Registry();
    register_builtins(*reg);
    if (const char* p = std::getenv("NEUROEVO_PYTHON_PLUGIN"); p != nullptr && *p != '\0') {
      reg->load_plugin(p);
    } else if (std::filesystem::exists(NEUROEVO_PYTHON_PLUGIN)) {
      reg->load_plugin(NEUROEVO_PYTHON_PLUGIN);
    }
    for (const auto& file : cli::plugins_on_search_path()) reg->load_plugin(file);
    return reg;
  }();
  return *r;
}

py::object to_python(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// Runs `work` on a thread of its own; the caller waits without the GIL and turns Ctrl-C into `stop`. Returns
// whether Ctrl-C came. `work` must not touch Python without taking the GIL.
template <class Work>
bool run_beside_python(std::atomic<bool>& stop, Work work) {
  std::mutex m;
  std::condition_variable cv;
  bool done = false;
  std::exception_ptr error;
  std::thread worker([&] {
    try {
      work();
    } catch (...) {
      error = std::current_exception();
    }
    const std::lock_guard lock(m);
    done = true;
    cv.notify_all();
  });
  bool interrupted = false;
  for (;;) {
    bool finished = false;
    {
      py::gil_scoped_release release;
      std::unique_lock lock(m);
      finished = cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; });
    }
    if (finished) break;
    if (PyErr_CheckSignals() != 0) {  // a KeyboardInterrupt (or another handler's exception): stop after a generation
      PyErr_Clear();
      interrupted = true;
      stop = true;
    }
  }
  {
    py::gil_scoped_release release;
    worker.join();
  }
  if (error) std::rethrow_exception(error);
  return interrupted;
}

// Progress to a Python callable (or to the command line's display on stderr), on the run's thread.
class PyObserver final : public RunObserver {
 public:
  PyObserver(py::object callback, bool quiet, std::atomic<bool>& stop)
      : callback_(std::move(callback)), quiet_(quiet), stop_(stop) {}
  ~PyObserver() override {
    py::gil_scoped_acquire gil;
    callback_ = py::object();
    error_ = py::object();
  }
  PyObserver(const PyObserver&) = delete;
  PyObserver& operator=(const PyObserver&) = delete;

  void run_started(const RunPlan& run, int first, int planned) override {
    planned_ = planned;
    dir_ = run.dir;
    if (callback_.is_none() && !quiet_)
      progress_ = std::make_unique<Progress>(true, run.config.settings().progress_every, first, planned);
  }
  void generation_done(int done, const GenerationReport& report, double evaluations_per_second) override {
    if (progress_) progress_->update(done, report.best_fitness, evaluations_per_second);
    py::gil_scoped_acquire gil;
    if (callback_.is_none() || !error_.is_none()) return;
    try {
      py::dict info;
      info["generation"] = done;
      info["generations"] = planned_;
      info["best_fitness"] = report.best_fitness;
      info["mean_fitness"] = report.mean_fitness;
      info["evaluations_per_second"] = evaluations_per_second;
      info["run"] = dir_.string();
      for (const auto& [name, value] : report.extra) info[py::str(name)] = value;
      callback_(info);
    } catch (py::error_already_set& e) {
      // The callback failed: the run stops after this generation (a checkpoint) and the caller gets the exception.
      error_ = e.value();
      stop_ = true;
    }
  }
  void run_interrupted(const std::filesystem::path& /*dir*/) override { end(); }
  void run_finished(const nlohmann::json& /*summary*/, const std::string& headline,
                    const std::filesystem::path& /*dir*/) override {
    end();
    headline_ = headline;
  }

  // Raises the callback's exception, if it raised one (the GIL held).
  void raise_callback_error() {
    if (error_.is_none()) return;
    PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error_.ptr())), error_.ptr());
    error_ = py::object();
    throw py::error_already_set();
  }
  const std::string& headline() const { return headline_; }

 private:
  void end() {
    if (progress_) progress_->finish();
    progress_.reset();
  }
  py::object callback_;
  bool quiet_;
  std::atomic<bool>& stop_;
  py::object error_ = py::none();
  int planned_ = 0;
  std::filesystem::path dir_;
  std::unique_ptr<Progress> progress_;
  std::string headline_;
};

py::dict run(std::optional<std::string> config, std::optional<std::string> config_text, std::vector<std::string> sets,
             std::optional<std::uint64_t> seed, std::optional<int> threads, std::optional<std::string> out,
             std::optional<std::string> resume, std::optional<std::string> from, std::optional<int> stop_after,
             py::object progress, bool quiet) {
  RunOptions options;
  if (config) options.config = *config;
  options.config_text = std::move(config_text);
  options.sets = std::move(sets);
  options.seed = seed;
  options.threads = threads;
  if (out) options.out = *out;
  if (resume) options.resume = *resume;
  if (from) options.from = *from;
  options.stop_after = stop_after;
  std::atomic<bool> stop{false};
  PyObserver observer(std::move(progress), quiet, stop);
  RunOutcome outcome;
  Registry& reg = registry();
  const bool ctrl_c = run_beside_python(stop, [&] {
    const ExperimentPlan plan = plan_experiment(options, reg);
    outcome = run_experiment(plan, reg, observer, stop);
  });
  observer.raise_callback_error();
  if (ctrl_c) {
    PyErr_SetString(
        PyExc_KeyboardInterrupt,
        fmt::format("stopped after a checkpoint; continue with neuroevo.resume('{}')", outcome.out_dir.string())
            .c_str());
    throw py::error_already_set();
  }
  py::dict result;
  result["interrupted"] = outcome.interrupted;
  result["out"] = outcome.out_dir.string();
  result["summary"] = to_python(outcome.summary);
  result["headline"] = observer.headline();
  return result;
}

int study(std::optional<std::string> file, std::optional<std::string> out, std::optional<int> jobs,
          std::optional<int> runs, std::optional<std::string> analyze, const std::string& program) {
  cli::StudyOptions options;
  if (file) options.file = *file;
  if (out) options.out = *out;
  options.jobs = jobs;
  options.runs = runs;
  if (analyze) options.analyze = *analyze;
  options.program = program;
  Registry& reg = registry();
  options.plugins = reg.plugin_files();
  std::atomic<bool> stop{false};
  int code = 0;
  const bool ctrl_c = run_beside_python(stop, [&] { code = cli::study_command(reg, options, stop); });
  if (ctrl_c) {
    PyErr_SetString(PyExc_KeyboardInterrupt, "study stopped: every run under way checkpointed; run it again to go on");
    throw py::error_already_set();
  }
  return code;
}

py::dict list_entries() {
  const Registry& reg = registry();
  py::dict tasks, algorithms;
  for (const auto& [name, e] : reg.tasks()) {
    py::dict d;
    d["summary"] = e.summary;
    d["origin"] = e.origin;
    tasks[py::str(name)] = d;
  }
  for (const auto& [name, e] : reg.algorithms()) {
    py::dict d;
    d["summary"] = e.summary;
    d["origin"] = e.origin;
    algorithms[py::str(name)] = d;
  }
  py::list kinds;
  for (const auto& [kind, e] : reg.policy_kinds()) kinds.append(kind);
  py::dict result;
  result["tasks"] = tasks;
  result["algorithms"] = algorithms;
  result["policy_kinds"] = kinds;
  return result;
}

py::list params_of(const ParamSchema& schema) {
  py::list params;
  for (const auto& spec : schema.specs()) {
    py::dict d;
    d["key"] = spec.key;
    d["type"] = std::string(to_string(spec.type));
    d["default"] = format_value(spec.default_value);
    d["range"] = spec.range_text();
    d["doc"] = spec.doc;
    params.append(d);
  }
  return params;
}

py::dict describe(const std::string& name) {
  const Registry& reg = registry();
  py::dict result;
  result["name"] = name;
  if (name == "experiment") {
    result["kind"] = "experiment";
    result["summary"] = "The experiment section of every config";
    result["params"] = params_of(experiment_schema());
  } else if (const auto t = reg.tasks().find(name); t != reg.tasks().end()) {
    result["kind"] = "task";
    result["summary"] = t->second.summary;
    result["origin"] = t->second.origin;
    result["params"] = params_of(t->second.schema);
  } else {
    const AlgorithmEntry& a = reg.algorithm(name);  // throws UsageError naming what is known
    result["kind"] = "algorithm";
    result["summary"] = a.summary;
    result["origin"] = a.origin;
    result["params"] = params_of(a.schema);
  }
  std::ostringstream text;
  cli::describe_command(reg, name, text);
  result["text"] = text.str();
  return result;
}

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The actions of a batch of observations (rows), as the Python value act() returns.
py::object act_on(Controller& controller, const DoubleArray& obs, int observation_size, const ActionSpace& space) {
  const bool single = obs.ndim() == 1;
  if (obs.ndim() == 0 || obs.ndim() > 2 || (single ? obs.shape(0) : obs.shape(1)) != observation_size)
    throw UsageError(fmt::format("act: expected observations of {} values (one row per lane), got shape {}",
                                 observation_size, py::str(obs.attr("shape")).cast<std::string>()));
  const int lanes = single ? 1 : static_cast<int>(obs.shape(0));
  Observations o(lanes, observation_size);
  const double* data = obs.data();
  for (int i = 0; i < lanes; ++i)
    for (int j = 0; j < observation_size; ++j)
      o(i, j) =
          data[static_cast<std::size_t>(i) * static_cast<std::size_t>(observation_size) + static_cast<std::size_t>(j)];
  const std::vector<std::uint8_t> active(static_cast<std::size_t>(lanes), 1);
  ActionBatch actions(space, lanes);
  {
    py::gil_scoped_release release;
    controller.act(o, active, actions);
  }
  if (space.is_discrete()) {
    py::array_t<std::int64_t> a(lanes);
    for (int i = 0; i < lanes; ++i) a.mutable_data()[i] = actions.index[static_cast<std::size_t>(i)];
    if (single) return py::int_(a.data()[0]);
    return py::object(a);
  }
  py::array_t<double> a({lanes, space.size()});
  for (int i = 0; i < lanes; ++i)
    for (int j = 0; j < space.size(); ++j) a.mutable_at(i, j) = actions.values(i, j);
  if (single) return a[py::int_(0)];
  return py::object(a);
}

struct PyPolicy {
  std::shared_ptr<const Policy> policy;

  ActionSpace space(std::optional<std::vector<double>> low, std::optional<std::vector<double>> high) const {
    if (low.has_value() != high.has_value()) throw UsageError("act: give both low and high for a box, or neither");
    if (low) {
      ActionSpace box = ActionSpace::box(*low, *high);
      if (!policy->supports(box))
        throw UsageError(fmt::format("act: a {} policy cannot act in {}", policy->kind(), box.describe()));
      return box;
    }
    std::vector<double> labels;
    labels.reserve(static_cast<std::size_t>(policy->action_count()));
    for (int k = 0; k < policy->action_count(); ++k) labels.push_back(k);
    ActionSpace discrete = ActionSpace::discrete(std::move(labels));
    if (!policy->supports(discrete))
      throw UsageError(fmt::format("act: a {} policy does not choose among {} actions; give low and high of its box",
                                   policy->kind(), policy->action_count()));
    return discrete;
  }
};

struct PyController {
  std::shared_ptr<const Policy> policy;
  std::unique_ptr<Controller> controller;
  ActionSpace space;
  int lanes;
};

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "neuroevo's C++ core (use the neuroevo package)";
  py::register_exception<UsageError>(m, "UsageError", PyExc_ValueError);
  if (!spdlog::get("neuroevo")) {
    auto logger = spdlog::stderr_color_mt("neuroevo");
    logger->set_pattern("neuroevo: %l: %v");
    logger->set_level(spdlog::level::warn);
    spdlog::set_default_logger(logger);
  }

  m.def("run", &run, py::arg("config") = py::none(), py::arg("config_text") = py::none(),
        py::arg("sets") = std::vector<std::string>{}, py::arg("seed") = py::none(), py::arg("threads") = py::none(),
        py::arg("out") = py::none(), py::arg("resume") = py::none(), py::arg("from_") = py::none(),
        py::arg("stop_after") = py::none(), py::arg("progress") = py::none(), py::arg("quiet") = false);
  m.def("study", &study, py::arg("file") = py::none(), py::arg("out") = py::none(), py::arg("jobs") = py::none(),
        py::arg("runs") = py::none(), py::arg("analyze") = py::none(), py::arg("program"));
  m.def("list_entries", &list_entries);
  m.def("describe", &describe, py::arg("name"));
  m.def(
      "load_plugin", [](const std::string& file) { registry().load_plugin(file); }, py::arg("file"));
  m.def("plugin_files", [] {
    std::vector<std::string> files;
    for (const auto& f : registry().plugin_files()) files.push_back(f.string());
    return files;
  });
  m.def("set_log_level", [](const std::string& level) { spdlog::set_level(spdlog::level::from_str(level)); });

  py::class_<PyController>(m, "Controller")
      .def_readonly("lanes", &PyController::lanes)
      .def(
          "act",
          [](PyController& c, const DoubleArray& obs) {
            return act_on(*c.controller, obs, c.policy->observation_size(), c.space);
          },
          py::arg("observations"))
      .def(
          "flush",
          [](PyController& c, const std::vector<bool>& lanes) {
            if (static_cast<int>(lanes.size()) != c.lanes)
              throw UsageError(fmt::format("flush: expected {} flags, got {}", c.lanes, lanes.size()));
            std::vector<std::uint8_t> flags(lanes.begin(), lanes.end());
            c.controller->flush(flags);
          },
          py::arg("lanes"));

  py::class_<PyPolicy>(m, "Policy")
      .def_property_readonly("kind", [](const PyPolicy& p) { return p.policy->kind(); })
      .def_property_readonly("observation_size", [](const PyPolicy& p) { return p.policy->observation_size(); })
      .def_property_readonly("action_count", [](const PyPolicy& p) { return p.policy->action_count(); })
      .def(
          "act",
          [](const PyPolicy& p, const DoubleArray& obs, std::optional<std::vector<double>> low,
             std::optional<std::vector<double>> high) {
            const ActionSpace space = p.space(std::move(low), std::move(high));
            const int lanes = obs.ndim() == 2 ? static_cast<int>(obs.shape(0)) : 1;
            auto controller = p.policy->controller(lanes);
            return act_on(*controller, obs, p.policy->observation_size(), space);
          },
          py::arg("observations"), py::arg("low") = py::none(), py::arg("high") = py::none())
      .def(
          "controller",
          [](const PyPolicy& p, int lanes, std::optional<std::vector<double>> low,
             std::optional<std::vector<double>> high) {
            if (lanes < 1) throw UsageError("controller: lanes must be at least 1");
            return PyController{p.policy, p.policy->controller(lanes), p.space(std::move(low), std::move(high)), lanes};
          },
          py::arg("lanes"), py::arg("low") = py::none(), py::arg("high") = py::none())
      .def_property_readonly("trace_names", [](const PyPolicy& p) { return p.policy->trace_names(); })
      .def(
          "trace",
          [](const PyPolicy& p, const std::vector<double>& observation) {
            if (static_cast<int>(observation.size()) != p.policy->observation_size())
              throw UsageError(
                  fmt::format("trace: expected {} values, got {}", p.policy->observation_size(), observation.size()));
            std::vector<double> out(p.policy->trace_names().size());
            p.policy->trace(observation, out);
            return out;
          },
          py::arg("observation"))
      .def("to_json", [](const PyPolicy& p) { return to_python(p.policy->to_json()); });

  m.def(
      "load_policy",
      [](const std::string& file) {
        const auto j = read_json(file, "policy");
        return PyPolicy{std::shared_ptr<const Policy>(registry().load_policy(j))};
      },
      py::arg("file"));
}
