#include "deck/log.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

namespace asbal::deck {

TextFile::TextFile(std::string path) : path_(std::move(path)) {
  f_ = std::fopen(path_.c_str(), "w");
  if (!f_) throw std::runtime_error(fmt::format("{}: cannot write: {}", path_, std::strerror(errno)));
}

TextFile::~TextFile() {
  if (f_) std::fclose(f_);
}

void TextFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), f_) != text.size() || std::fflush(f_) != 0)
    throw std::runtime_error(fmt::format("{}: write failed", path_));
}

}  // namespace asbal::deck
