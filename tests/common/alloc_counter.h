// Counts heap allocations for the "does not allocate" tests. Eigen allocates with std::malloc,
// not operator new, so the count is taken at the malloc level (operator new allocates there
// too):
//  - in a plain glibc build this header replaces malloc, calloc, realloc, aligned_alloc,
//    posix_memalign and free, forwarding to glibc's __libc_* entry points (glibc's documented
//    way to replace malloc). The replacements are weak so that several test files of one
//    executable can include this header: the linker keeps one copy;
//  - under AddressSanitizer, which owns malloc, it installs the sanitizer's malloc hook once
//    per executable (an inline variable).
// Counting happens only while an AllocationCounter is alive and not paused. Each test that
// relies on a zero count also checks, with CounterSeesMallocNewAndEigen, that the hook is live.
#pragma once

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace b747::test_alloc {

inline std::atomic<bool> g_counting{false};
inline std::atomic<long> g_allocations{0};

inline void note_allocation() noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}

// Counts heap allocations on any thread between construction and count().
class AllocationCounter {
 public:
  AllocationCounter() {
    g_allocations = 0;
    g_counting = true;
  }
  ~AllocationCounter() { g_counting = false; }
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;

  // Test-harness work in between (a plant simulation, building inputs) is not counted.
  void pause() const { g_counting = false; }
  void resume() const { g_counting = true; }

  long count() const {
    g_counting = false;
    return g_allocations.load();
  }
};

}  // namespace b747::test_alloc

#if defined(__SANITIZE_ADDRESS__)
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, std::size_t), void (*free_hook)(const volatile void*));

namespace b747::test_alloc {
inline void sanitizer_malloc_hook(const volatile void*, std::size_t) { note_allocation(); }
inline void sanitizer_free_hook(const volatile void*) {}
inline const int g_hooks_installed =
    __sanitizer_install_malloc_and_free_hooks(sanitizer_malloc_hook, sanitizer_free_hook);
}  // namespace b747::test_alloc
#else
#if !defined(__GLIBC__)
#error "alloc_counter.h: the malloc counter is written for glibc"
#endif
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);

__attribute__((weak)) void* malloc(std::size_t size) noexcept {
  b747::test_alloc::note_allocation();
  return __libc_malloc(size);
}
__attribute__((weak)) void* calloc(std::size_t count, std::size_t size) noexcept {
  b747::test_alloc::note_allocation();
  return __libc_calloc(count, size);
}
__attribute__((weak)) void* realloc(void* pointer, std::size_t size) noexcept {
  b747::test_alloc::note_allocation();
  return __libc_realloc(pointer, size);
}
__attribute__((weak)) void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  b747::test_alloc::note_allocation();
  return __libc_memalign(alignment, size);
}
__attribute__((weak)) int posix_memalign(void** pointer, std::size_t alignment, std::size_t size) noexcept {
  b747::test_alloc::note_allocation();
  *pointer = __libc_memalign(alignment, size);
  return *pointer == nullptr ? ENOMEM : 0;
}
__attribute__((weak)) void free(void* pointer) noexcept { __libc_free(pointer); }
}
#endif
