// Append-only text outputs (NAME.out, NAME.log): every write is flushed, so what was written
// stays when a later error stops the run.
#pragma once

#include <string>
#include <string_view>

#include "deck/file_util.hpp"

namespace asbal::deck {

class TextFile {
 public:
  explicit TextFile(std::string path) : file_(std::move(path)) {}
  void write(std::string_view text) { file_.append(text); }  // whole, or not at all
  void line(std::string_view text) { write(std::string(text) + "\n"); }
  const std::string& path() const { return file_.path(); }

 private:
  AppendFile file_;
};

}  // namespace asbal::deck
