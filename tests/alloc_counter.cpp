// Test-only allocation counter. Global operator new and delete are replaced
// (every form, so that whatever one allocates the other frees), on top of
// the C allocator. The C allocator's calls are counted by interposing
// malloc/calloc/realloc (forwarding to glibc's __libc_*); in a sanitizer
// build (framework/cmake/Sanitizers.cmake) the sanitizer owns malloc, so
// they are counted by its allocator hook instead. ThreadSanitizer's runtime
// defines operator new and delete as well: under it they are left alone and
// every allocation is counted by the hook.
#include "alloc_counter.hpp"

#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

#ifdef IMANAV_SANITIZER_BUILD
#include <sanitizer/allocator_interface.h>
#endif

#if defined(__SANITIZE_THREAD__)
#define IMANAV_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define IMANAV_TSAN 1
#endif
#endif

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_all{0};
std::atomic<long> g_operator_new{0};

inline void countAllocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_all.fetch_add(1, std::memory_order_relaxed);
}
[[maybe_unused]] inline void countOperatorNew() {
  if (g_counting.load(std::memory_order_relaxed)) g_operator_new.fetch_add(1, std::memory_order_relaxed);
}

#ifdef IMANAV_SANITIZER_BUILD
void onMalloc(const volatile void*, std::size_t) { countAllocation(); }
void onFree(const volatile void*) {}
const bool g_hooked = __sanitizer_install_malloc_and_free_hooks(onMalloc, onFree) != 0;
#endif

#if defined(IMANAV_SANITIZER_BUILD) && !defined(IMANAV_TSAN)
void* alignedMalloc(std::size_t n, std::size_t alignment) {
  void* p = nullptr;
  return posix_memalign(&p, alignment < sizeof(void*) ? sizeof(void*) : alignment, n) == 0 ? p : nullptr;
}
#elif !defined(IMANAV_SANITIZER_BUILD)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}

void* alignedMalloc(std::size_t n, std::size_t alignment) {
  countAllocation();
  return __libc_memalign(alignment, n);
}
#endif

#ifndef IMANAV_TSAN
void* allocate(std::size_t n) {
  countOperatorNew();
  return std::malloc(n == 0 ? 1 : n);
}
void* allocateAligned(std::size_t n, std::align_val_t a) {
  countOperatorNew();
  return alignedMalloc(n == 0 ? 1 : n, static_cast<std::size_t>(a));
}
#endif
}  // namespace

namespace alloc_counter {
void start() {
#ifdef IMANAV_SANITIZER_BUILD
  (void)g_hooked;
#endif
  g_all.store(0);
  g_operator_new.store(0);
  g_counting.store(true);
}
long stop() {
  g_counting.store(false);
  return g_all.load();
}
long stopOperatorNew() {
  g_counting.store(false);
#ifdef IMANAV_TSAN
  return g_all.load();
#else
  return g_operator_new.load();
#endif
}
bool separatesOperatorNew() {
#ifdef IMANAV_TSAN
  return false;
#else
  return true;
#endif
}
}  // namespace alloc_counter

#ifndef IMANAV_SANITIZER_BUILD
extern "C" {
void* malloc(std::size_t n) {
  countAllocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t s) {
  countAllocation();
  return __libc_calloc(n, s);
}
void* realloc(void* p, std::size_t n) {
  countAllocation();
  return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

#ifndef IMANAV_TSAN
void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return allocate(n); }
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = allocateAligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept { return allocateAligned(n, a); }
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  return allocateAligned(n, a);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
#endif
