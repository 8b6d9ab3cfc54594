// The Arena's chunks: mapped with mmap, aligned to a huge page and marked MADV_HUGEPAGE on
// Linux (operator new elsewhere), and the plain mode used under AddressSanitizer.
#include "source/arena.hpp"

#include <algorithm>
#include <cassert>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace roopc {
namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;

std::size_t RoundUp(std::size_t n, std::size_t to) { return (n + to - 1) / to * to; }

#if defined(__linux__)
// Maps `size` bytes (a multiple of kHugePage) at a kHugePage-aligned address, or returns null.
// The address space is reserved without committing memory (MAP_NORESERVE): a page is only
// faulted in when it is first written.
void *MapAligned(std::size_t size) {
  const std::size_t span = size + kHugePage;
  void *raw = mmap(nullptr, span, PROT_READ | PROT_WRITE,
                   MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (raw == MAP_FAILED)
    return nullptr;
  const auto start = reinterpret_cast<std::uintptr_t>(raw);
  const std::uintptr_t aligned = RoundUp(start, kHugePage);
  if (aligned > start)
    munmap(raw, aligned - start);
  const std::uintptr_t tail = aligned + size;
  if (start + span > tail)
    munmap(reinterpret_cast<void *>(tail), start + span - tail);
  // Where transparent huge pages are offered for madvised regions this turns 512 faults into
  // one; where they are not (THP `never`, an old kernel) madvise fails and nothing changes.
  madvise(reinterpret_cast<void *>(aligned), size, MADV_HUGEPAGE);
  return reinterpret_cast<void *>(aligned);
}
#endif

} // namespace

void AdviseHugePages(void *p, std::size_t bytes) {
#if defined(__linux__)
  const auto start = RoundUp(reinterpret_cast<std::uintptr_t>(p), kHugePage);
  const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) / kHugePage * kHugePage;
  if (end > start)
    madvise(reinterpret_cast<void *>(start), end - start, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

Arena::Arena(std::size_t expected)
    : nextChunk_(RoundUp(std::max(expected, kMinChunk), kHugePage)) {}

Arena::~Arena() {
  if constexpr (kPlain) {
    for (const auto &[p, sizeAlign] : live_)
      ::operator delete(p, sizeAlign.first, std::align_val_t{sizeAlign.second});
  }
  for (const Chunk &c : chunks_) {
#if defined(__linux__)
    if (c.mapped) {
      munmap(c.base, c.size);
      continue;
    }
#endif
    ::operator delete(c.base, c.size, std::align_val_t{kHugePage});
  }
}

std::size_t Arena::BytesUsed() const {
  if constexpr (kPlain) {
    std::size_t n = 0;
    for (const auto &entry : live_)
      n += entry.second.first;
    return n;
  }
  if (chunks_.empty())
    return 0;
  return usedInFullChunks_ + (cur_ - reinterpret_cast<std::uintptr_t>(chunks_[current_].base));
}

void Arena::Reset() {
  if constexpr (kPlain) {
    for (const auto &[p, sizeAlign] : live_)
      ::operator delete(p, sizeAlign.first, std::align_val_t{sizeAlign.second});
    live_.clear();
    return;
  }
  usedInFullChunks_ = 0;
  if (!chunks_.empty())
    Enter(0);
}

void Arena::Enter(std::size_t chunk) {
  current_ = chunk;
  cur_ = reinterpret_cast<std::uintptr_t>(chunks_[chunk].base);
  end_ = cur_ + chunks_[chunk].size;
}

void Arena::NextChunk(std::size_t atLeast) {
  if (!chunks_.empty())
    usedInFullChunks_ += cur_ - reinterpret_cast<std::uintptr_t>(chunks_[current_].base);
  // After a Reset the chunks beyond the current one are free: take the next that fits.
  for (std::size_t i = chunks_.empty() ? 0 : current_ + 1; i < chunks_.size(); ++i)
    if (chunks_[i].size >= atLeast) {
      Enter(i);
      return;
    }
  std::size_t size = RoundUp(std::max(nextChunk_, atLeast), kHugePage);
  void *base = nullptr;
  bool mapped = false;
#if defined(__linux__)
  // A large reservation may be refused (strict overcommit, a ulimit on address space): try
  // smaller ones down to what this allocation needs.
  for (std::size_t s = size;; s = std::max(RoundUp(s / 2, kHugePage), RoundUp(atLeast, kHugePage))) {
    base = MapAligned(s);
    if (base != nullptr) {
      size = s;
      mapped = true;
      break;
    }
    if (s <= RoundUp(atLeast, kHugePage))
      break;
  }
#endif
  if (base == nullptr) // throws std::bad_alloc when memory is exhausted, as new does
    base = ::operator new(size, std::align_val_t{kHugePage});
  chunks_.push_back(Chunk{base, size, mapped});
  reserved_ += size;
  nextChunk_ = size * 2;
  Enter(chunks_.size() - 1);
}

void *Arena::AllocateSlow(std::size_t bytes, std::size_t align) {
  if constexpr (kPlain) {
    void *p = ::operator new(std::max<std::size_t>(bytes, 1), std::align_val_t{align});
    live_.emplace(p, std::make_pair(std::max<std::size_t>(bytes, 1), align));
    return p;
  }
  NextChunk(bytes + align);
  void *p = Allocate(bytes, align);
  assert(p != nullptr);
  return p;
}

void Arena::do_deallocate(void *p, std::size_t bytes, std::size_t align) {
  if constexpr (kPlain) {
    auto it = live_.find(p);
    assert(it != live_.end() && "Arena: deallocating memory it did not hand out");
    if (it == live_.end())
      return;
    ::operator delete(p, it->second.first, std::align_val_t{it->second.second});
    live_.erase(it);
    return;
  }
  (void)align;
  // The most recent allocation is taken back (a vector that grew at the end and moved away);
  // anything else stays until the arena goes.
  const auto addr = reinterpret_cast<std::uintptr_t>(p);
  if (addr + bytes == cur_)
    cur_ = addr;
}

} // namespace roopc
