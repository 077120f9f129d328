#include "tests/support/malloc_counter.h"

#include <cstddef>

extern "C" void* __libc_malloc(size_t size);
extern "C" void* __libc_calloc(size_t n, size_t size);
extern "C" void* __libc_realloc(void* p, size_t size);

namespace {
bool g_armed = false;
long g_count = 0;
}  // namespace

extern "C" void* malloc(size_t size) {
  if (g_armed) ++g_count;
  return __libc_malloc(size);
}
extern "C" void* calloc(size_t n, size_t size) {
  if (g_armed) ++g_count;
  return __libc_calloc(n, size);
}
extern "C" void* realloc(void* p, size_t size) {
  if (g_armed) ++g_count;
  return __libc_realloc(p, size);
}

namespace rubsim::test {

void count_mallocs(bool on) {
  if (on) g_count = 0;
  g_armed = on;
}

long malloc_count() { return g_count; }

}  // namespace rubsim::test
