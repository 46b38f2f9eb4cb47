#pragma once
// One writer per output directory: an advisory lock (flock) on a file in it, held while the
// OutputLock lives and released by the kernel when the process ends, however it ends (kill -9
// included), so a stale lock never needs cleaning up. The file also names its holder (pid, host,
// what it runs) for the error of the process it turns away.
//
// A run and a whole matrix take DIR/.dssi.lock exclusively. Shards of one matrix share it (each
// takes it shared, plus its own shard's file exclusively): they may run side by side, and neither
// a run nor an unsharded matrix may join them. Each matrix job runs as `dssi run` into its own job
// directory, which it locks in turn.
//
// On NFS, Linux emulates flock with POSIX byte-range locks, which the server's lock manager
// (NLM for NFSv3, the protocol itself for v4) holds across clients; docs/matrices.md says so.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace dssi::runner {

// Another process holds the directory: refused before anything in it was touched.
struct DirectoryInUse : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputLock {
 public:
  enum class Mode { exclusive, shared };
  // Creates `dir` if needed. `holder` says what this process runs ("dssi run scene.yaml").
  // With wait_seconds > 0 a held lock is tried again until then before the refusal.
  OutputLock(const std::filesystem::path& dir, Mode mode, std::string_view holder,
             std::string_view file = ".dssi.lock", double wait_seconds = 0);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  OutputLock(OutputLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  OutputLock& operator=(OutputLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace dssi::runner
