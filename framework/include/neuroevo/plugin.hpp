#pragma once
// Run-time plug-ins. A plug-in is a shared library built against the neuroevo SDK (the installed headers and the
// `neuroevo::framework` CMake target; plugins/README.md) that defines its entry point with NEUROEVO_PLUGIN:
//
//     void register_my_task(neuroevo::Registrar& r) { r.add_task(...); }
//     NEUROEVO_PLUGIN(register_my_task)
//
// The host loads it with `--plugin lib.so` or from the folders in NEUROEVO_PLUGIN_PATH (Registry::load_plugin),
// checks that it was built for the same plug-in ABI, then calls the entry point with a Registrar that records the
// library's file as the origin of everything it adds.
#include <cstdint>

#include "neuroevo/registry.hpp"

// Bumped whenever a public interface a plug-in compiles against changes incompatibly.
// 2: Task API with action spaces and optional capabilities; Registrar entry point; settings declared once.
// 3: trials within an episode (EpisodeBatch::new_trial, Controller::flush), task-defined goals.
// 4: Evaluator gains an episode backend (the host's MPI distribution) and simulate().
// 5: map-valued parameters (ParamType::Map, GivenValue::structured); Algorithm::artifacts() replaces
//    write_artifacts (the runner writes the files).
// 6: episode tasks (neuroevo/episode.hpp), Task::observation_bounds, Starts::point_names/coverage_radius/spread,
//    Task::pictures.
// 7: Task::goal_is_success_point.
// 8: Policy::trace_names/trace (what decides a decision, for trajectories).
#define NEUROEVO_PLUGIN_ABI_VERSION 9u

#define NEUROEVO_PLUGIN(fn)                                                                                 \
  extern "C" __attribute__((visibility("default"))) std::uint32_t neuroevo_plugin_abi_version() {           \
    return NEUROEVO_PLUGIN_ABI_VERSION;                                                                     \
  }                                                                                                         \
  extern "C" __attribute__((visibility("default"))) void neuroevo_plugin_register(neuroevo::Registrar& r) { \
    fn(r);                                                                                                  \
  }
