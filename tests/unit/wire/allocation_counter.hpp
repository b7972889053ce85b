#pragma once
// Counts what the global operator new hands out (allocation_counter.cpp replaces it in
// wire_tests), so that a test can say how much one call allocated.

#include <cstddef>

namespace test::wire {

struct Allocations {
    std::size_t calls;
    std::size_t bytes;
};

// Since the program started; subtract two readings around a call.
Allocations allocations_so_far() noexcept;

}  // namespace test::wire
