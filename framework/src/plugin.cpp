#include "neuroevo/plugin.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <set>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {

void load_plugin(const std::filesystem::path& file, Registry& registry) {
  static std::set<std::filesystem::path> loaded;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    throw UsageError(fmt::format("plug-in {}: no such file", file.string()));
  const auto canonical = std::filesystem::canonical(file, ec);
  if (loaded.contains(canonical)) return;

  void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* err = dlerror();
    throw UsageError(fmt::format("plug-in {}: cannot be loaded: {}", file.string(), err ? err : "unknown error"));
  }
  using AbiFn = std::uint32_t (*)();
  using RegisterFn = void (*)(Registry&);
  auto abi = reinterpret_cast<AbiFn>(dlsym(handle, "neuroevo_plugin_abi_version"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "neuroevo_plugin_register"));
  if (abi == nullptr || reg == nullptr) {
    dlclose(handle);
    throw UsageError(fmt::format("plug-in {}: not a neuroevo plug-in (no NEUROEVO_PLUGIN entry point)", file.string()));
  }
  if (const auto version = abi(); version != NEUROEVO_PLUGIN_ABI_VERSION) {
    dlclose(handle);
    throw UsageError(
        fmt::format("plug-in {}: built for plug-in ABI {}, this neuroevo has ABI {}; rebuild it against "
                    "this SDK",
                    file.string(), version, NEUROEVO_PLUGIN_ABI_VERSION));
  }
  const std::string previous = registry.origin();
  registry.set_origin(canonical.string());
  try {
    reg(registry);
  } catch (const std::exception& e) {
    registry.set_origin(previous);
    throw UsageError(fmt::format("plug-in {}: registration failed: {}", file.string(), e.what()));
  }
  registry.set_origin(previous);
  spdlog::debug("loaded plug-in {}", canonical.string());
  loaded.insert(canonical);  // the library stays loaded: the registry now holds code from it
}

std::vector<std::filesystem::path> plugins_on_search_path() {
  std::vector<std::filesystem::path> found;
  const char* env = std::getenv("NEUROEVO_PLUGIN_PATH");
  if (env == nullptr) return found;
  const std::string path = env;
  std::size_t pos = 0;
  while (pos <= path.size()) {
    const std::size_t end = std::min(path.find(':', pos), path.size());
    const std::filesystem::path dir = path.substr(pos, end - pos);
    pos = end + 1;
    std::error_code ec;
    if (dir.empty() || !std::filesystem::is_directory(dir, ec)) continue;
    std::vector<std::filesystem::path> here;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().extension() == ".so") here.push_back(e.path());
    std::sort(here.begin(), here.end());
    found.insert(found.end(), here.begin(), here.end());
  }
  return found;
}

}  // namespace neuroevo
