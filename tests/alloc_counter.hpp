#pragma once
// Counts every heap allocation (global operator new and the C allocator,
// which Eigen calls directly) between start() and stop().
namespace alloc_counter {

void start();
// Allocations since start(); stops counting.
long stop();

}  // namespace alloc_counter
