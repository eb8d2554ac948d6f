// Heap-allocation counting for lightlab-bench: alloc_counter.cpp replaces the global operator
// new (every form) with one that counts into an atomic before calling malloc, so a benchmark can
// report allocations per steady-state frame. Link it into one binary only.
#pragma once

#include <cstdint>

namespace lightlab::bench {

/// Calls of any global operator new (or new[]) since the process started.
std::uint64_t allocationCount();

}  // namespace lightlab::bench
