// Counts every heap allocation of the process (malloc, calloc, realloc: Eigen, std::vector,
// CHOLMOD, UMFPACK, HDF5 alike) while armed. The overrides live in malloc_counter.cpp; link the
// `rubsim_malloc_counter` object library into a test executable to use them (one per process).
#pragma once

namespace rubsim::test {

/// Arms (true) or disarms (false) the counter; arming resets the count to zero.
void count_mallocs(bool on);
/// Allocations counted since the counter was last armed.
long malloc_count();

}  // namespace rubsim::test
