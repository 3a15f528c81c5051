#pragma once
// Run-time plug-ins. A plug-in is a shared library built against the neuroevo SDK (this header set and the
// `neuroevo::framework` CMake target) that defines its entry point with NEUROEVO_PLUGIN:
//
//     void register_my_task(neuroevo::Registry& r) { r.add_task({...}); }
//     NEUROEVO_PLUGIN(register_my_task)
//
// The host loads it with `--plugin lib.so` or from the folders in NEUROEVO_PLUGIN_PATH, checks that it was built for
// the same plug-in ABI, then calls the entry point. Every failure is a UsageError naming the file and the reason.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "neuroevo/registry.hpp"

// Bumped whenever a public interface a plug-in compiles against changes incompatibly.
#define NEUROEVO_PLUGIN_ABI_VERSION 1u

#define NEUROEVO_PLUGIN(fn)                                                                                \
  extern "C" __attribute__((visibility("default"))) std::uint32_t neuroevo_plugin_abi_version() {          \
    return NEUROEVO_PLUGIN_ABI_VERSION;                                                                    \
  }                                                                                                        \
  extern "C" __attribute__((visibility("default"))) void neuroevo_plugin_register(neuroevo::Registry& r) { \
    fn(r);                                                                                                 \
  }

namespace neuroevo {

// Loads one plug-in library into `registry`. Loading the same file twice is a no-op.
void load_plugin(const std::filesystem::path& file, Registry& registry);

// Plug-in files found in the folders of NEUROEVO_PLUGIN_PATH (colon-separated): every *.so, sorted by name.
std::vector<std::filesystem::path> plugins_on_search_path();

}  // namespace neuroevo
