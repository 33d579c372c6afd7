// Append-only text outputs (NAME.out, NAME.log): every write is flushed, so what was written
// stays when a later error stops the run.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace asbal::deck {

class TextFile {
 public:
  explicit TextFile(std::string path);
  ~TextFile();
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;
  void write(std::string_view text);
  void line(std::string_view text) { write(std::string(text) + "\n"); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

}  // namespace asbal::deck
