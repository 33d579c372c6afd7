// SAVE / RESTART files: a versioned, checksummed container around the engine's serialized bytes
// and the interpreter's own settings.
//
// Layout (little-endian):
//   8 bytes  magic "ASBALSAV"
//   u32      format version (kStateFileVersion)
//   u32      reserved, 0
//   u64      payload length in bytes
//   u64      FNV-1a 64 checksum of the payload
//   payload: u64 engine length, engine bytes (dem::Engine::serialize), u64 length, settings text
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace asbal::deck {

inline constexpr std::uint32_t kStateFileVersion = 1;

struct SavedState {
  std::vector<std::uint8_t> engine;  // dem::Engine::serialize()
  std::string settings;              // interpreter settings (JSON)
};

std::uint64_t fnv1a64(const std::uint8_t* data, std::size_t n);

std::vector<std::uint8_t> encode_state(const SavedState& s);
// Throws std::runtime_error naming `what` (a file name) when the bytes are truncated, corrupted
// (checksum), not a state file (magic) or of another version.
SavedState decode_state(const std::vector<std::uint8_t>& bytes, const std::string& what);

// Written to a temporary name in the same directory, then renamed over `path`.
void write_state_file(const std::string& path, const SavedState& s);
SavedState read_state_file(const std::string& path);

}  // namespace asbal::deck
