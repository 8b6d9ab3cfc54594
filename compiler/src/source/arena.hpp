// The translation's memory: an Arena hands out memory by bumping a pointer through large
// chunks and gives it all back at once when it is destroyed. The tokens, the syntax tree and
// sema's side tables of a translation live in arenas sized from the input, so a large program
// faults in a few large pages instead of tens of thousands of 4 KB ones (bench/NOTES.md:
// page faults were half of roopc's time on the 60,000-line benchmark).
//
// - A chunk is mapped with mmap, aligned to 2 MB and marked MADV_HUGEPAGE, so where the kernel
//   offers transparent huge pages (`enabled` = always or madvise) each 2 MB of it costs one
//   fault. Reserving address space costs nothing: pages are faulted in only when written, so a
//   chunk may be sized generously from the input (the parser sizes its arenas from the file).
// - Reset() makes everything free again but keeps the chunks, whose pages are faulted in and
//   zeroed already: the tokens' arena is reset after parsing and takes sema's side tables
//   (zeroing fresh pages was a sixth of a large translation once the faults were gone).
//   Memory from an arena is not zeroed: whoever allocates initialises.
// - It is a std::pmr::memory_resource, so standard containers can live in it
//   (std::pmr::vector<Token>); New<T> constructs one object. Deallocation is a no-op except
//   for the most recent allocation, which is taken back (a vector growing at the end).
// - The arena never runs destructors: what owns other memory (a node's std::vector) must be
//   destroyed by its owner (ast::Ptr's deleter does that for the tree).
// - Plain mode (kPlain): under AddressSanitizer every allocation is its own heap block, freed
//   on deallocation and, if still live, when the arena dies, so the sanitizer still sees
//   overflows, use after free and leaks of each object. ROOPC_ARENA_PLAIN=1 at compile time
//   forces it (valgrind's memcheck, for instance).
// One arena belongs to one translation (or one test) and is not shared between threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory_resource>
#include <new>
#include <unordered_map>
#include <utility>
#include <vector>

#ifndef ROOPC_ARENA_PLAIN
#if defined(__SANITIZE_ADDRESS__)
#define ROOPC_ARENA_PLAIN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ROOPC_ARENA_PLAIN 1
#endif
#endif
#endif
#ifndef ROOPC_ARENA_PLAIN
#define ROOPC_ARENA_PLAIN 0
#endif

namespace roopc {

class Arena final : public std::pmr::memory_resource {
public:
  static constexpr bool kPlain = ROOPC_ARENA_PLAIN != 0;

  // `expected`: about how many bytes the arena will hand out; the first chunk reserves that
  // much address space (at least kMinChunk). Later chunks double.
  explicit Arena(std::size_t expected = 0);
  ~Arena() override;
  Arena(const Arena &) = delete;
  Arena &operator=(const Arena &) = delete;

  void *Allocate(std::size_t bytes, std::size_t align = alignof(std::max_align_t)) {
    if constexpr (!kPlain) {
      const std::uintptr_t p = (cur_ + (align - 1)) & ~static_cast<std::uintptr_t>(align - 1);
      if (p < end_ && bytes <= end_ - p) {
        cur_ = p + bytes;
        return reinterpret_cast<void *>(p);
      }
    }
    return AllocateSlow(bytes, align);
  }

  // Constructs a T in the arena. Its destructor is not run by the arena.
  template <class T, class... Args> T *New(Args &&...args) {
    return ::new (Allocate(sizeof(T), alignof(T))) T(std::forward<Args>(args)...);
  }

  // Everything handed out becomes free; the chunks stay for what is allocated next. Nothing
  // allocated before may be used after (in plain mode it is freed).
  void Reset();

  // Bytes handed out since construction or Reset (alignment padding included), and address
  // space reserved.
  std::size_t BytesUsed() const;
  std::size_t BytesReserved() const { return reserved_; }

  static constexpr std::size_t kMinChunk = std::size_t{2} << 20; // one huge page

private:
  void *do_allocate(std::size_t bytes, std::size_t align) override {
    return Allocate(bytes, align);
  }
  void do_deallocate(void *p, std::size_t bytes, std::size_t align) override;
  bool do_is_equal(const std::pmr::memory_resource &other) const noexcept override {
    return this == &other;
  }
  void *AllocateSlow(std::size_t bytes, std::size_t align);
  void NextChunk(std::size_t atLeast); // a later free chunk that fits, or a new one
  void Enter(std::size_t chunk);

  struct Chunk {
    void *base;
    std::size_t size;
    bool mapped; // from mmap (else from operator new)
  };
  std::vector<Chunk> chunks_;
  std::size_t current_ = 0; // the chunk cur_ is in (when there is one)
  std::uintptr_t cur_ = 0;  // next free byte of the current chunk
  std::uintptr_t end_ = 0;  // end of the current chunk
  std::size_t usedInFullChunks_ = 0;
  std::size_t reserved_ = 0;
  std::size_t nextChunk_;
  // Plain mode: the live allocations and their size and alignment.
  std::unordered_map<void *, std::pair<std::size_t, std::size_t>> live_;
};

// Asks for transparent huge pages on the whole 2 MB pages inside [p, p + bytes): for a large
// buffer that is not in an arena (the generated C++ text), one fault per 2 MB instead of 512.
// Nothing happens where the kernel does not offer them or the range holds no whole huge page.
void AdviseHugePages(void *p, std::size_t bytes);

} // namespace roopc
