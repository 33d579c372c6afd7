#include "deck/state_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <fmt/format.h>

#include "deck/file_util.hpp"

namespace asbal::deck {
namespace {

constexpr char kMagic[8] = {'A', 'S', 'B', 'A', 'L', 'S', 'A', 'V'};
constexpr std::size_t kHeader = 8 + 4 + 4 + 8 + 8;

void put64(std::vector<std::uint8_t>& v, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
}
void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
}
std::uint64_t get(const std::uint8_t* p, int n) {
  std::uint64_t x = 0;
  for (int i = 0; i < n; ++i) x |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return x;
}

}  // namespace

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t n) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= data[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::vector<std::uint8_t> encode_state(const SavedState& s) {
  std::vector<std::uint8_t> payload;
  put64(payload, s.engine.size());
  payload.insert(payload.end(), s.engine.begin(), s.engine.end());
  put64(payload, s.settings.size());
  payload.insert(payload.end(), s.settings.begin(), s.settings.end());
  std::vector<std::uint8_t> out(kMagic, kMagic + 8);
  put32(out, kStateFileVersion);
  put32(out, 0);
  put64(out, payload.size());
  put64(out, fnv1a64(payload.data(), payload.size()));
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

SavedState decode_state(const std::vector<std::uint8_t>& b, const std::string& what) {
  auto fail = [&](const std::string& why) {
    throw std::runtime_error(fmt::format("{}: not a usable asbal state file: {}", what, why));
  };
  if (b.size() < 8 || std::memcmp(b.data(), kMagic, 8) != 0)
    fail("it does not begin with \"ASBALSAV\" (not written by asbal SAVE)");
  if (b.size() < kHeader) fail(fmt::format("truncated header ({} bytes)", b.size()));
  auto version = static_cast<std::uint32_t>(get(b.data() + 8, 4));
  if (version != kStateFileVersion)
    fail(fmt::format("format version {}, this program reads version {}", version, kStateFileVersion));
  std::uint64_t len = get(b.data() + 16, 8);
  std::uint64_t sum = get(b.data() + 24, 8);
  if (b.size() - kHeader < len)
    fail(fmt::format("truncated: the header announces {} payload bytes, the file has {}", len, b.size() - kHeader));
  if (b.size() - kHeader > len) fail(fmt::format("{} bytes after the payload", b.size() - kHeader - len));
  const std::uint8_t* p = b.data() + kHeader;
  if (fnv1a64(p, len) != sum) fail("checksum mismatch (the file is corrupted)");
  SavedState s;
  std::size_t at = 0;
  auto section = [&](auto& dst) {
    if (len - at < 8) fail("malformed payload");
    std::uint64_t n = get(p + at, 8);
    at += 8;
    if (len - at < n) fail("malformed payload");
    dst.assign(p + at, p + at + n);
    at += n;
  };
  section(s.engine);
  section(s.settings);
  if (at != len) fail("malformed payload");
  return s;
}

void write_state_file(const std::string& path, const SavedState& s) {
  auto bytes = encode_state(s);
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

SavedState read_state_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the state file", path));
  std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decode_state(bytes, path);
}

}  // namespace asbal::deck
