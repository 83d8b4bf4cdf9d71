// The estimator tests' allocation counter (global operator new and malloc
// interposition), compiled into test_fusion as well.
#include "../filters/alloc_counter.cpp"
