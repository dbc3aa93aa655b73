#pragma once
// Counts every malloc of the program that includes this header (in exactly one of its files):
// glibc's malloc is interposed and forwards to __libc_malloc; operator new and Eigen allocate
// through malloc too. Not for the sanitizer builds, whose own malloc this would bypass.

#include <atomic>
#include <cstddef>

namespace tss::test {
inline constinit std::atomic<long> malloc_calls{0};
}  // namespace tss::test

extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  tss::test::malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
