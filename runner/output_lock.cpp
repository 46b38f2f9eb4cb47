#include "runner/output_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>
#include <cstring>
#include <string>

namespace dssi::runner {
namespace {

std::string host_name() {
  char buf[256] = {};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("?");
}

std::string read_all(int fd) {
  std::string text;
  char buf[512];
  ::lseek(fd, 0, SEEK_SET);
  for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

}  // namespace

OutputLock::OutputLock(const std::filesystem::path& dir, Mode mode, std::string_view holder, std::string_view file,
                       double wait_seconds) {
  std::filesystem::create_directories(dir);
  const auto path = dir / file;
  // O_CLOEXEC: the matrix's job processes must not inherit (and so keep) the matrix's lock
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(fmt::format("cannot open {}: {}", path.string(), std::strerror(errno)));
  const int how = (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB;
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_seconds);
  int got = ::flock(fd_, how);
  while (got != 0 && errno == EWOULDBLOCK && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    got = ::flock(fd_, how);
  }
  if (got != 0) {
    const int err = errno;
    std::string who = read_all(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err != EWOULDBLOCK)
      throw std::runtime_error(fmt::format("cannot lock {}: {}", path.string(), std::strerror(err)));
    throw DirectoryInUse(fmt::format("{} is in use by {}; wait for it to end, or choose another output directory",
                                     dir.string(), who.empty() ? "another process" : who));
  }
  // Shared holders overwrite each other's line: the file names the last of them, enough to find
  // the matrix they belong to.
  const std::string line = fmt::format("pid {} on {} ({})\n", ::getpid(), host_name(), holder);
  if (::ftruncate(fd_, 0) == 0) {
    ::lseek(fd_, 0, SEEK_SET);
    [[maybe_unused]] const auto n = ::write(fd_, line.data(), line.size());
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the lock
}

}  // namespace dssi::runner
