// Tests of the translation's memory: the Arena (alignment, chunks beyond the first, taking back
// the last allocation, containers in it, Reset), ast::NodeTable (growth, moves that keep the entries,
// destruction of entries), ast::NodeMap, sema::Boxed in an arena and WordTable (exact and
// case-folded lookups).
#include "ast/node_table.hpp"
#include "sema/boxed.hpp"
#include "source/arena.hpp"
#include "source/word_table.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace roopc {
namespace {

bool Aligned(const void *p, std::size_t a) { return reinterpret_cast<std::uintptr_t>(p) % a == 0; }

TEST(Arena, AllocationsAreAlignedAndDistinct) {
  Arena arena;
  const std::size_t aligns[] = {1, 2, 4, 8, 16, 64};
  std::vector<char *> blocks;
  for (std::size_t align : aligns) {
    auto *p = static_cast<char *>(arena.Allocate(align * 3 + 1, align));
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(Aligned(p, align)) << align;
    for (std::size_t i = 0; i < align * 3 + 1; ++i)
      p[i] = static_cast<char>(align); // writable, and no later block overlaps it
    blocks.push_back(p);
  }
  for (std::size_t i = 0; i < blocks.size(); ++i)
    for (std::size_t k = 0; k < aligns[i] * 3 + 1; ++k)
      ASSERT_EQ(blocks[i][k], static_cast<char>(aligns[i]));
}

TEST(Arena, GrowsBeyondItsFirstChunk) {
  Arena arena(1); // the smallest first chunk
  const std::size_t big = Arena::kMinChunk / 3;
  std::vector<unsigned char *> blocks;
  for (int i = 0; i < 12; ++i) { // four times the first chunk
    auto *p = static_cast<unsigned char *>(arena.Allocate(big, 8));
    p[0] = static_cast<unsigned char>(i);
    p[big - 1] = static_cast<unsigned char>(i);
    blocks.push_back(p);
  }
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(blocks[i][0], i);
    EXPECT_EQ(blocks[i][big - 1], i);
  }
  // One allocation larger than any chunk so far gets a chunk of its own.
  auto *huge = static_cast<unsigned char *>(arena.Allocate(Arena::kMinChunk * 9, 16));
  huge[Arena::kMinChunk * 9 - 1] = 7;
  EXPECT_GE(arena.BytesUsed(), 12 * big + Arena::kMinChunk * 9);
  if (!Arena::kPlain) {
    EXPECT_GE(arena.BytesReserved(), arena.BytesUsed());
  }
}

TEST(Arena, TakesBackTheLastAllocation) {
  if (Arena::kPlain)
    GTEST_SKIP() << "plain mode: every allocation is a heap block";
  Arena arena;
  void *a = arena.Allocate(104, 8);
  const std::size_t used = arena.BytesUsed();
  void *b = arena.Allocate(200, 8);
  arena.deallocate(b, 200, 8);
  EXPECT_EQ(arena.BytesUsed(), used);
  arena.deallocate(a, 104, 8); // now the last one: taken back too
  void *c = arena.Allocate(104, 8);
  EXPECT_EQ(c, a);
  void *d = arena.Allocate(8, 8);
  arena.deallocate(c, 104, 8); // not the last one: stays
  EXPECT_NE(arena.Allocate(8, 8), c);
  (void)d;
}

TEST(Arena, HoldsStandardContainers) {
  Arena arena;
  std::pmr::vector<std::uint64_t> v(&arena);
  for (std::uint64_t i = 0; i < 100000; ++i)
    v.push_back(i * 3);
  std::uint64_t sum = 0;
  for (std::uint64_t x : v)
    sum += x;
  EXPECT_EQ(sum, 3ull * 100000 * 99999 / 2);
  std::pmr::string s(std::string(100, 'q'), &arena); // longer than the small-string buffer
  EXPECT_EQ(s.size(), 100u);
  EXPECT_EQ(s.back(), 'q');
}

TEST(Arena, NewConstructs) {
  Arena arena;
  struct Pair {
    int a;
    double b;
  };
  Pair *p = arena.New<Pair>(Pair{3, 2.5});
  EXPECT_EQ(p->a, 3);
  EXPECT_EQ(p->b, 2.5);
  EXPECT_TRUE(Aligned(p, alignof(Pair)));
}

TEST(Arena, ResetReusesTheChunks) {
  Arena arena(1);
  const std::size_t big = Arena::kMinChunk / 2;
  void *first = arena.Allocate(big, 16);
  for (int i = 0; i < 6; ++i) // three chunks' worth
    static_cast<char *>(arena.Allocate(big, 16))[0] = 1;
  const std::size_t reserved = arena.BytesReserved();
  arena.Reset();
  EXPECT_EQ(arena.BytesUsed(), 0u);
  void *again = arena.Allocate(big, 16);
  for (int i = 0; i < 6; ++i) // the same amount again fits in the chunks there are
    static_cast<char *>(arena.Allocate(big, 16))[0] = 2;
  if (!Arena::kPlain) { // plain mode has no chunks
    EXPECT_EQ(arena.BytesReserved(), reserved);
    EXPECT_EQ(again, first);
  }
  // something larger than every chunk still gets one of its own
  static_cast<char *>(arena.Allocate(Arena::kMinChunk * 5, 16))[Arena::kMinChunk * 5 - 1] = 3;
  if (!Arena::kPlain) {
    EXPECT_GT(arena.BytesReserved(), reserved);
  }
}

TEST(NodeTable, GrowsAndKeepsEntries) {
  auto arena = std::make_shared<Arena>();
  ast::NodeTable<int> t(arena, 3, 7);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[2], 7);
  t[1] = 5;
  t.resize(1000, -1);
  EXPECT_EQ(t.size(), 1000u);
  EXPECT_EQ(t[1], 5);
  EXPECT_EQ(t[999], -1);
  t.resize(10); // never shrinks
  EXPECT_EQ(t.size(), 1000u);
}

TEST(NodeTable, MovesTakeTheStorageAndOutliveTheirOwner) {
  ast::NodeTable<std::string> moved;
  {
    auto arena = std::make_shared<Arena>();
    ast::NodeTable<std::string> t(arena, 2, std::string(40, 'x'));
    const std::string *first = &t[0];
    moved = std::move(t); // move assignment into a table on the heap: no copy
    EXPECT_EQ(&moved[0], first);
    EXPECT_EQ(t.size(), 0u);
  } // the table keeps the arena alive
  EXPECT_EQ(moved[1], std::string(40, 'x'));
  ast::NodeTable<std::string> again(std::move(moved));
  EXPECT_EQ(again.size(), 2u);
}

TEST(NodeTable, OnTheHeapWithoutAnArena) {
  ast::NodeTable<double> t(nullptr, 4, 1.5);
  EXPECT_EQ(t[3], 1.5);
}

TEST(NodeMap, SetsFindsAndIteratesInOrder) {
  ast::NodeMap<std::string> m;
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.find(3), m.end());
  for (std::uint32_t id = 0; id < 1000; ++id)
    m[id * 7 + 1] = std::to_string(id);
  EXPECT_EQ(m.size(), 1000u);
  EXPECT_EQ(m.count(8), 1u);
  EXPECT_EQ(m.count(9), 0u);
  ASSERT_NE(m.find(7 * 500 + 1), m.end());
  EXPECT_EQ(m.find(7 * 500 + 1)->second, "500");
  m[1] += "!"; // an existing entry
  EXPECT_EQ(m.size(), 1000u);
  std::uint32_t expect = 0;
  for (const auto &[id, text] : m) { // the order they were added
    EXPECT_EQ(id, expect * 7 + 1);
    EXPECT_EQ(text, std::to_string(expect) + (expect == 0 ? "!" : ""));
    ++expect;
  }
  const ast::NodeMap<std::string> &c = m;
  EXPECT_EQ(c.find(0), c.end());
}

TEST(Boxed, KeepsItsValuesInItsResource) {
  Arena arena;
  const std::size_t before = arena.BytesUsed();
  sema::Boxed<std::string> b;
  b.use_memory(&arena);
  EXPECT_FALSE(b);
  b = std::string(50, 'a'); // built in the arena
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->size(), 50u);
  if (!Arena::kPlain) {
    EXPECT_GT(arena.BytesUsed(), before);
  }
  sema::Boxed<std::string> copy = b; // a copy keeps the resource
  *copy += "b";
  EXPECT_EQ(b->size(), 50u);
  EXPECT_EQ(copy->size(), 51u);
  sema::Boxed<std::string> heap(std::string("heap")); // no resource: the heap
  copy = std::move(heap); // different resources: the value is copied into copy's arena
  EXPECT_EQ(*copy, "heap");
  std::optional<std::string> o = copy;
  EXPECT_EQ(o.value_or(""), "heap");
  copy = std::nullopt;
  EXPECT_FALSE(copy.has_value());
  b.reset();
  EXPECT_EQ(b.value_or(std::string("none")), "none");
}

TEST(WordTable, FindsExactWords) {
  static constexpr std::array<std::string_view, 5> kWords = {"int", "main", "NULL", "x_y", "a"};
  static constexpr WordTable<5> table(kWords, false);
  for (std::size_t i = 0; i < kWords.size(); ++i)
    EXPECT_EQ(table.Find(kWords[i]), static_cast<int>(i)) << kWords[i];
  EXPECT_EQ(table.Find("Int"), -1);
  EXPECT_EQ(table.Find("null"), -1);
  EXPECT_EQ(table.Find("mai"), -1);
  EXPECT_EQ(table.Find(""), -1);
  static_assert(table.Find("main") == 1, "built and searched at compile time");
}

TEST(WordTable, FoldsCase) {
  static constexpr std::array<std::string_view, 3> kWords = {"begin", "end", "of"};
  static constexpr WordTable<3> table(kWords, true);
  EXPECT_EQ(table.Find("BEGIN"), 0);
  EXPECT_EQ(table.Find("EnD"), 1);
  EXPECT_EQ(table.Find("of"), 2);
  EXPECT_EQ(table.Find("o_"), -1); // '_' does not fold onto a letter
  EXPECT_EQ(table.Find("en"), -1);
  EXPECT_EQ(table.Find("ends"), -1);
}

} // namespace
} // namespace roopc
