// GetMem/FreeMem over the C heap, and MemAvail/MaxAvail, on a heap of bounded size.
//
// TP's heap was what DOS had left of 640 KB: a program that allocates until MaxAvail is too
// small, or until New fails with run-time error 203, found its end quickly. Here the heap is
// the C++ heap, bounded by ROOPL_HEAP bytes (K, M or G may follow the number; 256 MB when
// unset): every allocation, New's (the global operator new) and GetMem's, is counted, MemAvail
// and MaxAvail report what is left of the bound, and an allocation beyond it is run-time error
// 203 at the line of its New or GetMem. So such a program ends as it did under DOS instead of
// filling the machine's memory. Sanitizer builds leave operator new to the sanitizer: there
// pas::New and pas::Dispose count their blocks (count_new), as GetMem does.
#include "dosmachine/machine.hpp"

#include <roopl/rt/memory.hpp>

#include <atomic>
#include <cstdlib>
#include <malloc.h>
#include <new>

namespace pas {

namespace detail {

namespace {

std::atomic<long long> heap_used{0};
thread_local const Loc *heap_site = nullptr; // the New running, if any

long long heap_limit() {
  static const long long limit = [] {
    const char *v = std::getenv("ROOPL_HEAP");
    long long n = 256LL << 20;
    if (v && *v) {
      char *end = nullptr;
      long long k = std::strtoll(v, &end, 10);
      if (end && (*end == 'k' || *end == 'K'))
        k <<= 10;
      else if (end && (*end == 'm' || *end == 'M'))
        k <<= 20;
      else if (end && (*end == 'g' || *end == 'G'))
        k <<= 30;
      if (k > 0)
        n = k;
    }
    return n;
  }();
  return limit;
}

thread_local bool reporting = false;

/// Counts a new block; false when it goes beyond the bound (and then it is not counted).
bool take(void *p) {
  auto n = static_cast<long long>(malloc_usable_size(p));
  if (heap_used.fetch_add(n) + n > heap_limit() && !reporting) {
    heap_used.fetch_sub(n);
    return false;
  }
  return true;
}

void give(void *p) {
  if (p)
    heap_used.fetch_sub(static_cast<long long>(malloc_usable_size(p)));
}

[[noreturn]] void heap_overflow(Loc loc) {
  reporting = true; // the exit path may allocate
  RunError(203, loc);
}

void *allocate(std::size_t n, bool nothrow) {
  void *p = std::malloc(n ? n : 1);
  if (!p) {
    if (nothrow)
      return nullptr;
    heap_overflow(heap_site ? *heap_site : pc::program_loc());
  }
  if (!take(p)) {
    std::free(p);
    if (nothrow)
      return nullptr;
    heap_overflow(heap_site ? *heap_site : pc::program_loc());
  }
  return p;
}

void release(void *p) {
  give(p);
  std::free(p);
}

} // namespace

void *get_mem(long long size, Loc loc) {
  if (size < 0)
    RunError(203, loc);
  void *p = std::calloc(1, static_cast<std::size_t>(size > 0 ? size : 1));
  if (!p)
    heap_overflow(loc); // TP: heap overflow
  if (!take(p)) {
    std::free(p);
    heap_overflow(loc);
  }
  return p;
}
void free_mem(void *p, Loc loc) {
  if (!p)
    invalid_pointer(loc);
  release(p);
}

HeapSite::HeapSite(Loc loc) {
  static thread_local Loc current;
  current = loc;
  heap_site = &current;
}
HeapSite::~HeapSite() { heap_site = nullptr; }

void invalid_pointer(Loc loc) { RunError(204, loc); }

void count_new(void *p, Loc loc) {
  if (!take(p)) {
    ::operator delete(p);
    heap_overflow(loc);
  }
}
void count_dispose(void *p) { give(p); }

} // namespace detail

longint MemAvail() {
  long long left = detail::heap_limit() - detail::heap_used.load();
  if (left < 0)
    left = 0;
  return static_cast<longint>(left > 0x7FFFFFF0 ? 0x7FFFFFF0 : left);
}
longint MaxAvail() { return MemAvail(); }

} // namespace pas

#if !defined(__SANITIZE_ADDRESS__)
// New and Dispose are C++'s new and delete: counted against the heap's bound.
void *operator new(std::size_t n) { return pas::detail::allocate(n, false); }
void *operator new[](std::size_t n) { return pas::detail::allocate(n, false); }
void *operator new(std::size_t n, const std::nothrow_t &) noexcept {
  return pas::detail::allocate(n, true);
}
void *operator new[](std::size_t n, const std::nothrow_t &) noexcept {
  return pas::detail::allocate(n, true);
}
void operator delete(void *p) noexcept { pas::detail::release(p); }
void operator delete[](void *p) noexcept { pas::detail::release(p); }
void operator delete(void *p, std::size_t) noexcept { pas::detail::release(p); }
void operator delete[](void *p, std::size_t) noexcept { pas::detail::release(p); }
void operator delete(void *p, const std::nothrow_t &) noexcept { pas::detail::release(p); }
void operator delete[](void *p, const std::nothrow_t &) noexcept { pas::detail::release(p); }
#endif
