// libFuzzer target: the runs.csv reader of `neuroevo study` (a study's record of its finished runs, read when it
// continues). Any text gives rows or a UsageError; every row has exactly the header's columns.
#include <cstddef>
#include <cstdint>
#include <string>

#include "neuroevo/errors.hpp"
#include "neuroevo/host/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto rows = neuroevo::parse_runs_csv(text, "fuzz");
    for (const auto& row : rows)
      if (row.size() != rows.front().size()) __builtin_trap();
  } catch (const neuroevo::UsageError&) {
  }
  return 0;
}
