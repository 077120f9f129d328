// Heap in use, for the tests that check memory does not grow with the simulated time (issue 7).
// glibc's mallinfo2() counts the bytes malloc has handed out and not got back (uordblks, plus
// hblkhd for blocks it mmaps), in every arena: real growth, unlike the RSS, which also holds
// memory freed but not returned to the system. AddressSanitizer replaces malloc and older glibc
// lacks mallinfo2, so there RUBSIM_HEAP_COUNTED is 0 and heap_in_use() returns 0.
#pragma once

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 33)) && \
    !defined(__SANITIZE_ADDRESS__)
#define RUBSIM_HEAP_COUNTED 1
#else
#define RUBSIM_HEAP_COUNTED 0
#endif

namespace rubsim::test {

/// Bytes of heap in use [B] (0 where it cannot be counted).
inline double heap_in_use() {
#if RUBSIM_HEAP_COUNTED
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks) + static_cast<double>(m.hblkhd);
#else
  return 0.0;
#endif
}

}  // namespace rubsim::test
