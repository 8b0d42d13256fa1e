#include "acyclic/core/files.hpp"

#include <cstdlib>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <new>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"

namespace acyclic {
namespace fs = std::filesystem;

namespace {
std::string megabytes(std::size_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return buf;
}
}  // namespace

std::string whyNotReadable(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno == ENOENT || errno == ENOTDIR ? "not found" : std::strerror(errno);
  if (S_ISDIR(st.st_mode)) return "is a directory, expected a file";
  if (!S_ISREG(st.st_mode)) return "is not a regular file (a FIFO, device or socket): only regular files are read";
  return "";
}

std::string readFile(const std::string& path, std::size_t maxBytes) {
  // O_NONBLOCK: opening a FIFO without a writer must not block; fstat() then rejects it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw InputError(path, "", "file not found");
    throw InputError(path, "", std::string("cannot open: ") + std::strerror(e));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw InputError(path, "", std::string("cannot open: ") + std::strerror(e));
  }
  if (S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw InputError(path, "", "is a directory, expected a file");
  }
  if (!S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(path, "", "is not a regular file (a FIFO, device or socket): only regular files are read");
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size > maxBytes) {
    ::close(fd);
    throw InputError(path, "",
                     "file is " + megabytes(size) + ", above the limit of " + megabytes(maxBytes) +
                         " for this kind of file (resource policy, docs/reliability.md)");
  }
  std::string out;
  try {
    out.resize(size + 1);  // one byte more: the read that sees the end does not grow the buffer
  } catch (const std::bad_alloc&) {
    ::close(fd);
    throw Error(path + ": out of memory reading " + megabytes(size));
  }
  std::size_t got = 0;
  for (;;) {
    if (got == out.size()) {
      if (out.size() >= maxBytes + 1) break;  // grew past the limit while being read
      out.resize(std::min(maxBytes + 1, std::max<std::size_t>(4096, 2 * out.size())));
    }
    const ssize_t n = ::read(fd, &out[got], out.size() - got);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw InputError(path, "", std::string("cannot read: ") + std::strerror(e));
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  if (got > maxBytes)
    throw InputError(path, "",
                     "file is above the limit of " + megabytes(maxBytes) +
                         " for this kind of file (resource policy, docs/reliability.md)");
  out.resize(got);
  return out;
}

std::string readFile(const std::string& path) { return readFile(path, limits::kMaxInputFileBytes); }

void checkFileSize(const std::string& path, std::size_t maxBytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return;  // reported by the reader
  if (static_cast<std::size_t>(st.st_size) > maxBytes)
    throw InputError(path, "",
                     "file is " + megabytes(static_cast<std::size_t>(st.st_size)) + ", above the limit of " +
                         megabytes(maxBytes) + " for this kind of file (resource policy, docs/reliability.md)");
}

namespace {

// Writes all of `contents` to `fd` and syncs it; false with errno set on failure.
bool writeAll(int fd, const std::string& contents) {
  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  return ::fsync(fd) == 0;
}

[[noreturn]] void writeFailed(const std::string& path, int err) {
  throw Error(path + ": cannot write: " + std::strerror(err));
}

}  // namespace

void writeFileAtomic(const std::string& path, const std::string& contents) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  // First choice: an unnamed file in the target's folder (O_TMPFILE), given the temporary
  // name only once complete: a run killed while writing leaves no file at all. Where the file
  // system has no O_TMPFILE (or /proc is missing), a named temporary file, removed on failure.
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  int fd = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
  if (fd >= 0) {
    if (!writeAll(fd, contents)) {
      const int e = errno;
      ::close(fd);
      writeFailed(path, e);
    }
    const std::string self = "/proc/self/fd/" + std::to_string(fd);
    int linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW);
    if (linked != 0 && errno == EEXIST) {  // left by a killed run that had the same pid
      ::unlink(tmp.c_str());
      linked = ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW);
    }
    ::close(fd);
    if (linked != 0) fd = -1;  // no /proc: fall back to the named temporary file
  }
  if (fd < 0) {
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) writeFailed(path, errno);
    const bool ok = writeAll(fd, contents);
    const int e = errno;
    if (::close(fd) != 0 || !ok) {
      const int err = ok ? errno : e;
      ::unlink(tmp.c_str());
      writeFailed(path, err);
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    writeFailed(path, e);
  }
}

void checkWritable(const std::string& path, const std::string& field) {
  auto fail = [&](const std::string& why) { throw InputError(path, field, why + " (nothing done)"); };
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) fail("is a directory, expected a file to write");
    if (!S_ISREG(st.st_mode)) fail("is not a regular file (a FIFO, device or socket): cannot write it");
  }
  std::string dir = fs::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  if (::stat(dir.c_str(), &st) != 0) fail("cannot write: folder '" + dir + "' does not exist");
  if (!S_ISDIR(st.st_mode)) fail("cannot write: '" + dir + "' is not a folder");
  // The probe is the temporary file writeFileAtomic() would create, then removed: the only
  // test that holds for root, read-only mounts and pseudo file systems (/proc) alike.
  const std::string probe = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EEXIST) return;  // left by a killed run with this pid: writeFileAtomic replaces it
    fail(std::string("cannot write in folder '") + dir + "': " + std::strerror(errno));
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

std::string resolveRelativeTo(const std::string& referencingFile, const std::string& relative) {
  fs::path p(relative);
  if (p.is_absolute() || referencingFile.empty()) return p.lexically_normal().string();
  return (fs::path(referencingFile).parent_path() / p).lexically_normal().string();
}

bool fileExists(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

bool isPackageUri(const std::string& uri) { return uri.rfind("package://", 0) == 0; }

namespace {
std::vector<std::string> splitSearchPath(const char* env) {
  std::vector<std::string> out;
  if (!env) return out;
  std::string item;
  for (const char* c = env;; ++c) {
    if (*c == ':' || *c == '\0') {
      if (!item.empty()) out.push_back(item);
      item.clear();
      if (*c == '\0') break;
    } else {
      item += *c;
    }
  }
  return out;
}
}  // namespace

std::string findPackageFile(const std::string& uri, const std::vector<std::string>& packageDirs,
                            std::string* searched) {
  namespace fs = std::filesystem;
  const std::string rest = uri.substr(std::string("package://").size());
  const auto slash = rest.find('/');
  if (!isPackageUri(uri) || slash == std::string::npos || slash == 0)
    throw InputError("", "", "malformed package URI '" + uri + "' (expected package://NAME/path)");
  const std::string name = rest.substr(0, slash), sub = rest.substr(slash + 1);
  std::vector<std::string> dirs = packageDirs;
  for (const auto& d : splitSearchPath(std::getenv("ROS_PACKAGE_PATH"))) dirs.push_back(d);
  for (const char* var : {"AMENT_PREFIX_PATH", "CMAKE_PREFIX_PATH"})
    for (const auto& d : splitSearchPath(std::getenv(var))) dirs.push_back((fs::path(d) / "share").string());
  auto isFile = [](const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  for (const auto& d : dirs) {
    std::string trimmed = d;
    while (trimmed.size() > 1 && trimmed.back() == '/') trimmed.pop_back();
    const fs::path dir(trimmed);
    if (dir.filename() == name && isFile(dir / sub)) return (dir / sub).lexically_normal().string();
    if (isFile(dir / name / sub)) return (dir / name / sub).lexically_normal().string();
  }
  if (searched) {
    searched->clear();
    for (const auto& d : dirs) *searched += (searched->empty() ? "" : ", ") + d;
    if (searched->empty()) *searched = "no package_dirs, ROS_PACKAGE_PATH, AMENT_PREFIX_PATH or CMAKE_PREFIX_PATH";
  }
  return "";
}

}  // namespace acyclic
