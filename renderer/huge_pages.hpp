// An allocator for the large, short-lived arrays of a frame (framebuffer
// planes, vertex arrays, per-vertex and per-pixel scratch). Each first touch
// of a 4 KB page is a page fault, costly on virtual machines, and a 2 MB huge
// page takes one fault where small pages take 512. Arrays of 1 MB and more are
// therefore allocated
// 2 MB-aligned and marked MADV_HUGEPAGE (Linux; elsewhere, or when the
// kernel declines, they are plain memory). Smaller ones use malloc.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace glim::render {

inline constexpr std::size_t huge_page_bytes = std::size_t{2} << 20;
inline constexpr std::size_t huge_page_threshold = std::size_t{1} << 20;

/// `bytes` of memory that std::free releases: huge pages from the threshold
/// on, malloc below it. Null when out of memory.
inline void* allocate_block(std::size_t bytes) {
    if (bytes < huge_page_threshold) return std::malloc(bytes > 0 ? bytes : 1);
    // No object exceeds PTRDIFF_MAX bytes (and GCC warns of an allocation it cannot bound so).
    if (bytes > static_cast<std::size_t>(std::numeric_limits<std::ptrdiff_t>::max()) - huge_page_bytes) return nullptr;
    const std::size_t rounded = (bytes + huge_page_bytes - 1) / huge_page_bytes * huge_page_bytes;
    void* p = std::aligned_alloc(huge_page_bytes, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (p != nullptr) ::madvise(p, rounded, MADV_HUGEPAGE);  // advice only: failure leaves 4 KB pages
#endif
    return p;
}

template <class T>
struct HugePageAllocator {
    using value_type = T;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) {}

    T* allocate(std::size_t n) {
        if (n > std::numeric_limits<std::size_t>::max() / sizeof(T)) throw std::bad_array_new_length();
        void* p = allocate_block(n * sizeof(T));
        if (p == nullptr) throw std::bad_alloc();
        return static_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t) { std::free(p); }
    template <class U>
    friend bool operator==(const HugePageAllocator&, const HugePageAllocator<U>&) {
        return true;
    }
};

/// std::vector whose storage of 1 MB and more lives in huge pages.
template <class T>
using HugeVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace glim::render
