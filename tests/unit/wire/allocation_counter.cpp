#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::size_t> calls{0};
std::atomic<std::size_t> bytes{0};

}  // namespace

namespace test::wire {

Allocations allocations_so_far() noexcept { return {calls.load(), bytes.load()}; }

}  // namespace test::wire

// The replaceable global allocation functions: the array forms and the nothrow forms
// call these by default, so counting here counts every ordinary new.
void* operator new(std::size_t size) {
    calls.fetch_add(1, std::memory_order_relaxed);
    bytes.fetch_add(size, std::memory_order_relaxed);
    if (void* memory = std::malloc(size == 0 ? 1 : size)) {
        return memory;
    }
    throw std::bad_alloc();
}

void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }
