// NodeTable<T>: a side table indexed by node id (ast::Node::id, dense from 0), as sema keeps
// beside the tree (the type and value of every expression, the type of every type denoter).
// Its storage comes from a memory resource, normally the module's arena (ast::Module::arena),
// so a table of a few hundred thousand entries costs a few huge-page faults instead of one
// fault per 4 KB. The table keeps its memory resource alive (a shared_ptr), so it may outlive
// the module. Unlike a std::pmr::vector, moving a table (or move-assigning it, as
// `checked = sema::Check(...)` does) always takes the storage over, never copies the entries.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <memory_resource>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace roopc::ast {

template <class T> class NodeTable {
public:
  NodeTable() = default;
  // `memory` null: the heap.
  explicit NodeTable(std::shared_ptr<std::pmr::memory_resource> memory)
      : owner_(std::move(memory)),
        memory_(owner_ ? owner_.get() : std::pmr::new_delete_resource()) {}
  NodeTable(std::shared_ptr<std::pmr::memory_resource> memory, std::size_t size,
            const T &value = T())
      : NodeTable(std::move(memory)) {
    resize(size, value);
  }
  NodeTable(NodeTable &&other) noexcept
      : owner_(std::move(other.owner_)), memory_(std::exchange(other.memory_, std::pmr::new_delete_resource())),
        data_(std::exchange(other.data_, nullptr)),
        size_(std::exchange(other.size_, 0)), capacity_(std::exchange(other.capacity_, 0)) {}
  NodeTable &operator=(NodeTable &&other) noexcept {
    if (this != &other) {
      release();
      owner_ = std::move(other.owner_);
      memory_ = std::exchange(other.memory_, std::pmr::new_delete_resource());
      data_ = std::exchange(other.data_, nullptr);
      size_ = std::exchange(other.size_, 0);
      capacity_ = std::exchange(other.capacity_, 0);
    }
    return *this;
  }
  NodeTable(const NodeTable &) = delete;
  NodeTable &operator=(const NodeTable &) = delete;
  ~NodeTable() { release(); }

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T &operator[](std::size_t i) {
    assert(i < size_);
    return data_[i];
  }
  const T &operator[](std::size_t i) const {
    assert(i < size_);
    return data_[i];
  }
  T *begin() { return data_; }
  T *end() { return data_ + size_; }
  const T *begin() const { return data_; }
  const T *end() const { return data_ + size_; }

  // Room for `capacity` entries without moving them.
  void reserve(std::size_t capacity) {
    if (capacity > capacity_)
      grow(capacity);
  }
  // Grows to `size` entries, the new ones copies of `value` (a table never shrinks).
  void resize(std::size_t size, const T &value = T()) {
    if (size <= size_)
      return;
    if (size > capacity_)
      grow(size > capacity_ * 2 ? size : capacity_ * 2);
    for (std::size_t i = size_; i < size; ++i)
      ::new (static_cast<void *>(data_ + i)) T(value);
    size_ = size;
  }

private:
  void grow(std::size_t capacity) {
    T *fresh = static_cast<T *>(memory_->allocate(capacity * sizeof(T), alignof(T)));
    for (std::size_t i = 0; i < size_; ++i) {
      ::new (static_cast<void *>(fresh + i)) T(std::move(data_[i]));
      data_[i].~T();
    }
    if (data_ != nullptr)
      memory_->deallocate(data_, capacity_ * sizeof(T), alignof(T));
    data_ = fresh;
    capacity_ = capacity;
  }
  void release() {
    if constexpr (!std::is_trivially_destructible_v<T>)
      for (std::size_t i = 0; i < size_; ++i)
        data_[i].~T();
    if (data_ != nullptr)
      memory_->deallocate(data_, capacity_ * sizeof(T), alignof(T));
    data_ = nullptr;
    size_ = capacity_ = 0;
  }

  std::shared_ptr<std::pmr::memory_resource> owner_;
  std::pmr::memory_resource *memory_ = std::pmr::new_delete_resource();
  T *data_ = nullptr;
  std::size_t size_ = 0;
  std::size_t capacity_ = 0;
};

// NodeMap<V>: a side table for the few nodes that have an entry (a declaration's symbols, a
// routine's sema record, a with statement's first binding), with the part of
// std::unordered_map's interface sema and the emitter use: m[id] = v, find(id) / end(),
// count(id), iteration over the entries as `[id, value]` (in the order they were added).
// The entries sit in one compact list; an open-addressing index of node ids points into it:
// no heap node per entry (those lookups, cache misses mostly, were a tenth of a large
// translation's time with std::unordered_map). Both live in a memory resource (sema passes
// the module's table arena, with room for the entries it expects), like NodeTable, and a
// move takes them over.
template <class V> class NodeMap {
public:
  struct Entry {
    std::uint32_t first; // the node id
    V second;
  };
  using iterator = Entry *;
  using const_iterator = const Entry *;

  NodeMap() = default;
  // Room for about `expected` entries in `memory` (null: the heap).
  NodeMap(std::shared_ptr<std::pmr::memory_resource> memory, std::size_t expected)
      : memory_(memory), entries_(memory), slots_(memory) {
    entries_.reserve(expected);
    rehash(SlotsFor(expected));
  }

  V &operator[](std::uint32_t id) {
    if (Entry *e = find(id); e != end())
      return e->second;
    if ((size_ + 1) * 2 > slots_.size())
      rehash(slots_.empty() ? 16 : slots_.size() * 2);
    slots_[freeSlot(id)] = Slot{id + 1, static_cast<std::uint32_t>(size_)};
    entries_.resize(size_ + 1, Entry{id, V()});
    return entries_[size_++].second;
  }
  iterator find(std::uint32_t id) {
    const std::uint32_t at = position(id);
    return at == kNone ? end() : entries_.begin() + at;
  }
  const_iterator find(std::uint32_t id) const {
    const std::uint32_t at = position(id);
    return at == kNone ? end() : entries_.begin() + at;
  }
  std::size_t count(std::uint32_t id) const { return position(id) == kNone ? 0 : 1; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  iterator begin() { return entries_.begin(); }
  iterator end() { return entries_.begin() + size_; }
  const_iterator begin() const { return entries_.begin(); }
  const_iterator end() const { return entries_.begin() + size_; }

private:
  static constexpr std::uint32_t kNone = UINT32_MAX;
  struct Slot {
    std::uint32_t key = 0; // id + 1; 0: free
    std::uint32_t at = 0;  // position in entries_
  };
  static std::size_t SlotsFor(std::size_t entries) {
    std::size_t n = 16;
    while (n < entries * 2)
      n *= 2;
    return n;
  }
  std::size_t first(std::uint32_t id) const {
    return (id * 0x9E3779B1u) & (slots_.size() - 1);
  }
  std::uint32_t position(std::uint32_t id) const {
    if (slots_.empty())
      return kNone;
    for (std::size_t i = first(id);; i = (i + 1) & (slots_.size() - 1)) {
      if (slots_[i].key == id + 1)
        return slots_[i].at;
      if (slots_[i].key == 0)
        return kNone;
    }
  }
  std::size_t freeSlot(std::uint32_t id) const {
    std::size_t i = first(id);
    while (slots_[i].key != 0)
      i = (i + 1) & (slots_.size() - 1);
    return i;
  }
  void rehash(std::size_t slots) {
    slots_ = NodeTable<Slot>(memory_, slots, Slot{});
    for (std::uint32_t at = 0; at < size_; ++at)
      slots_[freeSlot(entries_[at].first)] = Slot{entries_[at].first + 1, at};
  }

  std::shared_ptr<std::pmr::memory_resource> memory_;
  NodeTable<Entry> entries_; // [0, size_) in the order they were added
  NodeTable<Slot> slots_;    // a power of two, at most half full
  std::size_t size_ = 0;
};

} // namespace roopc::ast
