#include "dem/large_vector.hpp"

#include <sys/mman.h>

#include <cstdint>

namespace asbal::dem::detail {

namespace {
constexpr std::size_t kSmallPage = 4096;
std::size_t pages(std::size_t bytes) { return (bytes + kSmallPage - 1) / kSmallPage * kSmallPage; }
}  // namespace

// Maps one huge page more than asked and gives back the unaligned head and the rest of the tail; the
// tail beyond the last whole huge page stays in small pages (nothing is rounded up to 2 MiB).
void* map_large(std::size_t bytes) {
  const std::size_t len = pages(bytes);
  void* raw = mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  const auto base = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = (base + kHugePage - 1) / kHugePage * kHugePage;
  if (aligned > base) munmap(raw, aligned - base);
  const std::size_t tail = base + len + kHugePage - (aligned + len);
  if (tail > 0) munmap(reinterpret_cast<void*>(aligned + len), tail);
  madvise(reinterpret_cast<void*>(aligned), len, MADV_HUGEPAGE);  // advice only: failure is harmless
  return reinterpret_cast<void*>(aligned);
}

void unmap_large(void* p, std::size_t bytes) { munmap(p, pages(bytes)); }

}  // namespace asbal::dem::detail
