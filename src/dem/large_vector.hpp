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
    if (n * sizeof(T) < detail::kHugePage) return std::allocator<T>{}.allocate(n);
    return static_cast<T*>(detail::map_large(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < detail::kHugePage) return std::allocator<T>{}.deallocate(p, n);
    detail::unmap_large(p, n * sizeof(T));
  }
  template <class U>
  bool operator==(const LargePageAllocator<U>&) const { return true; }
};

template <class T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

}  // namespace asbal::dem
