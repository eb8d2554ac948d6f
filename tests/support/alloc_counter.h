// Heap-allocation counting for lightlab-bench and raster_alloc_test: alloc_counter.cpp replaces
// the global operator new (every form) with one that counts into an atomic before calling malloc,
// so a benchmark or a test can count allocations in a steady-state frame. Link it (the
// lightlab_alloc_counter library) into a binary only where that is wanted.
#pragma once

#include <cstdint>

namespace lightlab::testing {

/// Calls of any global operator new (or new[]) since the process started.
std::uint64_t allocationCount();

}  // namespace lightlab::testing
