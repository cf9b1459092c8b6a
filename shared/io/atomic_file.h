#pragma once
// Files written so that a crash or kill -9 at any moment leaves either the old content or the new,
// never a mix: the bytes go to "<path>.tmp", are flushed, and the temporary is renamed over the path.
// Every failure (unwritable folder, full disk) throws std::runtime_error naming the path and the
// reason, so an output the user asked for is never silently missing.
#include <string>
#include <string_view>

namespace mmrl::io {

// Replaces `path` with `bytes` atomically (same folder, so rename() is atomic on POSIX).
void write_file_atomic(const std::string& path, std::string_view bytes);

// Throws (naming the path and the reason) unless `path`'s folder exists and this process may create
// files in it: called before long work whose result goes there.
void check_writable(const std::string& path);

// Removes "<path>.tmp" left by a write that was killed before its rename; returns whether one was there.
bool remove_stale_temporary(const std::string& path);

// A file that only grows: each append() is one write(2) of a whole record, so a kill can at most
// leave the last record torn (readers drop a torn last line). Opened for appending; created if missing.
class AppendFile {
 public:
  AppendFile() = default;
  explicit AppendFile(const std::string& path);
  ~AppendFile();
  AppendFile(AppendFile&& o) noexcept;
  AppendFile& operator=(AppendFile&& o) noexcept;
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void append(std::string_view record);
  const std::string& path() const { return path_; }

 private:
  int fd_ = -1;
  std::string path_;
};

// Fault injection for the kill -9 tests: when the environment variable MMRL_KILL_AT_WRITE is N, the
// process kills itself with SIGKILL at the N-th write point (1-based). Each write_file_atomic has three
// points (half the temporary written, temporary complete, after the rename), each append() one (half the
// record written). Without the variable this is a counter increment.
void write_point();

}  // namespace mmrl::io
