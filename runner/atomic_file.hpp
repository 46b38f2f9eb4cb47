#pragma once
// A file that appears under its final name only when complete: written as NAME.partial (or
// NAME<tag>.partial), then flushed and renamed in one step. An interrupted or failed run leaves
// at most the .partial.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace dssi::runner {

class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path final_path, std::string_view tag = "");
  ~AtomicFile();  // an uncommitted file stays as .partial, never under the final name
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view text);
  void flush();
  // Flushes, syncs and renames to the final name.
  void commit();

 private:
  std::filesystem::path final_, partial_;
  std::FILE* f_ = nullptr;
};

// Writes a whole file atomically, through a temporary of this process's own (NAME.<pid>.partial):
// several processes may write the same file, the last rename wins, none fails.
void write_file_atomically(const std::filesystem::path& path, std::string_view text);

}  // namespace dssi::runner
