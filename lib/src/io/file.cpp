// SPDX-License-Identifier: MIT
// Whole-file reading and crash-safe writing.
#include <cspace/error.hpp>
#include <cspace/scene_io.hpp>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace cspace {

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw ParseError(path, 1, 1, "cannot read file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path, 1, 1, std::string("cannot open file: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw ParseError(path, 1, 1, "cannot read file");
  return std::move(content).str();
}

namespace {

[[noreturn]] void cannot_write(const std::string& path, int err) {
  throw Error("cannot write " + path + ": " + std::strerror(err));
}

// One file of a batch: where it really goes (links followed), and its temporary file.
struct Pending {
  std::string path;         // as the caller named it (for messages)
  std::string target;       // the file itself, symbolic links followed
  std::string temp;         // beside it, or empty for a direct write
  std::string_view content;
  bool direct = false;      // a device or pipe (/dev/stdout, /dev/null): written in place
};

// Writes all of `content` to fd; false with errno set on failure.
bool write_all(int fd, std::string_view content) {
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

// Makes the temporary file of `p` and writes the content into it.
void prepare(Pending& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path target(p.path);
  // Writing through a symbolic link writes the file it names, as a shell redirection would.
  if (fs::is_symlink(fs::symlink_status(target, ec))) {
    target = fs::weakly_canonical(target, ec);
    if (ec) cannot_write(p.path, ec.value());
  }
  p.target = target.string();
  struct stat existing {};
  const bool exists = ::stat(p.target.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) cannot_write(p.path, EISDIR);
  if (exists && !S_ISREG(existing.st_mode)) {
    p.direct = true;  // a device or a pipe: there is nothing to replace atomically
    return;
  }
  // An existing file must be writable, and keeps its permissions.
  if (exists && ::access(p.target.c_str(), W_OK) != 0) cannot_write(p.path, errno);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // A short name of its own (not the target's, which may already be as long as a name can be),
  // created with mode 0666 so the kernel applies the umask as for any new file; O_EXCL makes it
  // ours, and a name taken is tried again.
  static std::atomic<unsigned> counter{0};
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    const auto tick = static_cast<unsigned long>(std::chrono::steady_clock::now().time_since_epoch().count());
    char name[64];
    std::snprintf(name, sizeof name, ".cspace-%x-%x-%lx.tmp", static_cast<unsigned>(::getpid()), counter.fetch_add(1),
                  tick & 0xffffffUL);
    p.temp = (folder / name).string();
    fd = ::open(p.temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const int err = errno;
    p.temp.clear();
    cannot_write(p.path, err);
  }
  if (!write_all(fd, p.content) || (exists && ::fchmod(fd, existing.st_mode & 07777) != 0)) {
    const int err = errno;
    ::close(fd);
    cannot_write(p.path, err);
  }
  if (::close(fd) != 0) cannot_write(p.path, errno);
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string_view>>& files) {
  std::vector<Pending> pending;
  pending.reserve(files.size());
  for (const auto& [path, content] : files) {
    Pending p;
    p.path = path;
    p.content = content;
    pending.push_back(std::move(p));
  }
  auto discard = [&] {
    for (const Pending& p : pending) {
      if (!p.temp.empty()) ::unlink(p.temp.c_str());
    }
  };
  // Every temporary file is complete before any file is replaced: a failure leaves every
  // target as it was.
  try {
    for (Pending& p : pending) prepare(p);
  } catch (...) {
    discard();
    throw;
  }
  for (std::size_t i = 0; i < pending.size(); ++i) {
    Pending& p = pending[i];
    if (p.direct) continue;
    if (std::rename(p.temp.c_str(), p.target.c_str()) != 0) {
      const int err = errno;
      discard();  // what is renamed already is gone from the temporary names
      cannot_write(p.path, err);
    }
    p.temp.clear();
  }
  // Devices and pipes last: they cannot be undone.
  for (const Pending& p : pending) {
    if (!p.direct) continue;
    const int fd = ::open(p.target.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd < 0) cannot_write(p.path, errno);
    const bool ok = write_all(fd, p.content);
    const int err = errno;
    ::close(fd);
    if (!ok) cannot_write(p.path, err);
  }
}

void write_file_atomically(const std::string& path, std::string_view content) {
  write_files_atomically({{path, content}});
}

}  // namespace cspace
