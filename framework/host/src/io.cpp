#include "neuroevo/host/io.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "neuroevo/errors.hpp"

namespace neuroevo {

namespace {

std::string errno_text(int error) {
  return std::strerror(error);
}

// Writes all of `content` to `fd`; returns 0 or the errno of the failure.
int write_all(int fd, const std::string& content) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return 0;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& file, const std::string& content) {
  const auto tmp = std::filesystem::path(file.string() + fmt::format(".tmp{}", ::getpid()));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), errno_text(errno)));
  // The data reaches the disk (fsync) before the rename makes it visible: a full disk, a quota or a failing network
  // file system is caught here, and the previous version of `file` stays as it was.
  int error = write_all(fd, content);
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error == 0 && ::rename(tmp.c_str(), file.c_str()) != 0) error = errno;
  if (error != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), errno_text(error)));
  }
}

void write_json_atomic(const std::filesystem::path& file, const nlohmann::json& j) {
  write_file_atomic(file, j.dump(2) + "\n");
}

void append_to_file(const std::filesystem::path& file, const std::string& content) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), errno_text(errno)));
  int error = write_all(fd, content);
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) throw std::runtime_error(fmt::format("cannot write {}: {}", file.string(), errno_text(error)));
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError(fmt::format("{}: cannot open file", file.string()));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_json(const std::filesystem::path& file, const std::string& what) {
  const std::string text = read_file(file);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw UsageError(fmt::format("{}: corrupt {}: {}", file.string(), what, e.what()));
  }
}

bool folder_has_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return false;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
    if (entry.path().filename() != kFolderLockName) return true;
  return false;
}

std::optional<std::string> FolderLock::holder(const std::filesystem::path& dir) {
  const auto file = dir / kFolderLockName;
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  std::optional<std::string> who;
  if (::flock(fd, LOCK_SH | LOCK_NB) != 0) {
    std::string text(512, '\0');
    const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
    text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
    who = text.empty() ? std::string("a process that has not said who it is") : text;
  }
  ::close(fd);
  return who;
}

void FolderLock::refuse_if_held(const std::filesystem::path& dir) {
  if (const auto who = holder(dir))
    throw UsageError(fmt::format("{} is in use: {} is writing it; wait for it to end, or choose another folder",
                                 dir.string(), *who));
}

FolderLock::FolderLock(const std::filesystem::path& dir, const std::string& what) : file_(dir / kFolderLockName) {
  for (;;) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(fmt::format("cannot write {}: {}", file_.string(), errno_text(errno)));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK)
        throw std::runtime_error(fmt::format("cannot lock {}: {}", file_.string(), errno_text(error)));
      refuse_if_held(dir);
      throw UsageError(
          fmt::format("{} is in use by another process; wait for it to end, or choose another folder", dir.string()));
    }
    // The holder before us may have removed the file between our open and our lock: then we hold a lock on a file
    // nobody else can find, and must lock the one that is there now.
    struct stat held {};
    struct stat there {};
    if (::fstat(fd_, &held) == 0 && ::stat(file_.c_str(), &there) == 0 && held.st_ino == there.st_ino &&
        held.st_dev == there.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
  }
  char host[256] = {};
  ::gethostname(host, sizeof(host) - 1);
  const std::string who = fmt::format("{} (process {} on {})\n", what, ::getpid(), host);
  if (::ftruncate(fd_, 0) != 0 || write_all(fd_, who) != 0) {
    // A lock whose holder cannot be named still locks; the message of a refused run is then less precise.
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) {
    ::unlink(file_.c_str());
    ::close(fd_);
  }
}

}  // namespace neuroevo
