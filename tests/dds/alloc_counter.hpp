#pragma once
// Counts calls of the global operator new in this test executable
// (alloc_counter.cpp replaces it), to check that a hot path allocates nothing.
#include <atomic>
#include <cstdint>

namespace imanav::dds::test {

std::uint64_t allocationCount();

}  // namespace imanav::dds::test
