#include "runner/atomic_file.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace dssi::runner {

AtomicFile::AtomicFile(std::filesystem::path final_path, std::string_view tag)
    : final_(std::move(final_path)), partial_(final_.string() + std::string(tag) + ".partial") {
  f_ = std::fopen(partial_.c_str(), "wb");
  if (!f_) throw std::runtime_error("cannot write " + partial_.string() + ": " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (f_) std::fclose(f_);
}

void AtomicFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size())
    throw std::runtime_error("write failed on " + partial_.string() + ": " + std::strerror(errno));
}

void AtomicFile::flush() { std::fflush(f_); }

void AtomicFile::commit() {
  if (std::fflush(f_) != 0 || ::fsync(fileno(f_)) != 0)
    throw std::runtime_error("cannot flush " + partial_.string() + ": " + std::strerror(errno));
  std::fclose(f_);
  f_ = nullptr;
  std::filesystem::rename(partial_, final_);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  // a name of its own per process: two shards of a matrix write the same plan.json, and the
  // last shard and the collect job the same results.csv; one shared .partial would be renamed
  // away under the other writer
  AtomicFile f(path, fmt::format(".{}", ::getpid()));
  f.write(text);
  f.commit();
}

}  // namespace dssi::runner
