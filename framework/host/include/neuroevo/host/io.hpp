#pragma once
// Small file helpers shared by the runner and the commands (host side: not part of the plug-in SDK).
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace neuroevo {

// Writes `content` to `file` atomically (a temporary file in the same folder, flushed to disk, then renamed): a reader
// never sees a half-written file, even if the process is killed. A write that fails (disk full, quota, read-only
// folder) throws std::runtime_error naming `file` and the reason; `file` keeps its previous content and no
// temporary file is left behind.
void write_file_atomic(const std::filesystem::path& file, const std::string& content);
void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j);
// Appends `content` to `file` (created if missing); throws std::runtime_error naming the file when it cannot.
void append_to_file(const std::filesystem::path& file, const std::string& content);

// The file in an output folder that a live run holds locked (flock), and which says who that run is.
inline constexpr const char* kFolderLockName = ".neuroevo.lock";

// Whether `dir` exists and holds anything besides a lock file.
bool folder_has_files(const std::filesystem::path& dir);

// An exclusive claim on an output folder for as long as the object lives: a second run (or study) given the same
// folder is refused with a UsageError naming the folder and the process that holds it. The lock is the kernel's
// (flock), so a run that dies, even by SIGKILL, leaves the folder free.
class FolderLock {
 public:
  // `what` says who holds it ("neuroevo run"), for the message another process gets.
  FolderLock(const std::filesystem::path& dir, const std::string& what);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  // Who holds the lock of `dir`, if a live process does.
  static std::optional<std::string> holder(const std::filesystem::path& dir);
  // Throws the UsageError a second claim gets when a live process holds `dir` (before anything is written there).
  static void refuse_if_held(const std::filesystem::path& dir);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

// Reads a whole file; throws UsageError naming the file when it cannot.
std::string read_file(const std::filesystem::path& file);
// Reads and parses a JSON file; throws UsageError naming the file and the parse error.
nlohmann::json read_json(const std::filesystem::path& file, const std::string& what);

}  // namespace neuroevo
