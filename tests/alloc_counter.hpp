#pragma once
// Counts heap allocations between start() and stop(), for the tests that
// check a hot path allocates nothing (tests/alloc_counter.cpp; linked into a
// test executable as the imanav_alloc_counter object library).
namespace alloc_counter {

void start();
// Every allocation since start(): global operator new and the C allocator
// (which Eigen calls directly). Stops counting.
long stop();
// The calls of global operator new since start() only, for code beside a C
// library that allocates by itself (Cyclone DDS). Stops counting.
long stopOperatorNew();
// False under ThreadSanitizer: its runtime defines global operator new and
// delete itself, so they are not replaced and stopOperatorNew() counts every
// allocation (Cyclone DDS's own included). The Release and ASan runs check
// what it would.
bool separatesOperatorNew();

}  // namespace alloc_counter
