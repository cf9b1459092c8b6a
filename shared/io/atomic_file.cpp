#include "shared/io/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace mmrl::io {
namespace {

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
  throw std::runtime_error("cannot write " + path + ": " + what + " (" + std::strerror(err) + ")");
}

// Writes all of [p, p+n) to fd, retrying short writes and EINTR.
int write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  return 0;
}

long kill_at() {
  static const long n = [] {
    const char* v = std::getenv("MMRL_KILL_AT_WRITE");
    return v ? std::strtol(v, nullptr, 10) : 0L;
  }();
  return n;
}

std::string folder_of(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

void write_point() {
  static long count = 0;
  const long n = kill_at();
  if (n > 0 && ++count == n) {
#ifdef SIGKILL
    ::kill(::getpid(), SIGKILL);
#endif
    std::_Exit(137);
  }
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create " + tmp, path, errno);
  const size_t half = bytes.size() / 2;
  int err = write_all(fd, bytes.data(), half);
  if (!err) {
    write_point();
    err = write_all(fd, bytes.data() + half, bytes.size() - half);
  }
  // fsync: the rename must not reach the disk before the data (power loss, not only kill -9).
  if (!err && ::fsync(fd) != 0 && errno != EINVAL) err = errno;
  if (::close(fd) != 0 && !err) err = errno;
  if (err) {
    ::unlink(tmp.c_str());
    fail("writing " + tmp + " failed", path, err);
  }
  write_point();
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    err = errno;
    ::unlink(tmp.c_str());
    fail("cannot rename " + tmp, path, err);
  }
  write_point();
  // The rename itself is durable once the folder is synced; failing to open the folder is harmless.
  const int dir = ::open(folder_of(path).c_str(), O_RDONLY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

void check_writable(const std::string& path) {
  const std::string folder = folder_of(path);
  if (::access(folder.c_str(), W_OK | X_OK) != 0) fail("folder " + folder + " is not writable", path, errno);
}

bool remove_stale_temporary(const std::string& path) {
  const std::string tmp = path + ".tmp";
  return std::remove(tmp.c_str()) == 0;
}

AppendFile::AppendFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot open for appending", path, errno);
}

AppendFile::~AppendFile() {
  if (fd_ >= 0) ::close(fd_);
}

AppendFile::AppendFile(AppendFile&& o) noexcept : fd_(o.fd_), path_(std::move(o.path_)) { o.fd_ = -1; }

AppendFile& AppendFile::operator=(AppendFile&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    path_ = std::move(o.path_);
    o.fd_ = -1;
  }
  return *this;
}

void AppendFile::append(std::string_view record) {
  if (fd_ < 0) throw std::runtime_error("AppendFile: not open");
  if (kill_at() > 0) {  // the torn-record case, only under fault injection (else one write)
    const size_t half = record.size() / 2;
    if (int err = write_all(fd_, record.data(), half)) fail("append failed", path_, err);
    write_point();
    if (int err = write_all(fd_, record.data() + half, record.size() - half)) fail("append failed", path_, err);
    return;
  }
  write_point();
  if (int err = write_all(fd_, record.data(), record.size())) fail("append failed", path_, err);
}

}  // namespace mmrl::io
