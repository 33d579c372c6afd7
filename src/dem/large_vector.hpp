// A std::vector whose storage of 2 MiB or more is mapped on its own, 2 MiB-aligned, and offered to the
// kernel for transparent huge pages: a million particles' arrays span about 10⁵ small pages, far more
// than the TLB holds, and the pair loop's gathers then miss it on most reads.
#pragma once

#include <cstddef>
#include <memory>
#include <new>
#include <vector>

namespace asbal::dem {

namespace detail {
inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
inline constexpr std::size_t kLine = 64;  // smaller storage: cache-line aligned (whole vector loads)
void* map_large(std::size_t bytes);            // 2 MiB-aligned, zero, huge pages advised
void unmap_large(void* p, std::size_t bytes);
}  // namespace detail

template <class T>
struct LargePageAllocator {
  using value_type = T;
  LargePageAllocator() = default;
  template <class U>
  LargePageAllocator(const LargePageAllocator<U>&) {}

  T* allocate(std::size_t n) {
    if (n * sizeof(T) < detail::kHugePage)
      return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t{detail::kLine}));
    return static_cast<T*>(detail::map_large(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < detail::kHugePage) return ::operator delete(p, std::align_val_t{detail::kLine});
    detail::unmap_large(p, n * sizeof(T));
  }
  template <class U>
  bool operator==(const LargePageAllocator<U>&) const { return true; }
};

template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace asbal::dem
