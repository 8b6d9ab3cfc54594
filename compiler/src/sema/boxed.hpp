// Boxed<T>: an optional T kept out of line, with std::optional's interface as sema uses it.
// ExprInfo holds one for every node of the tree (the constant value of an expression); inline,
// a std::optional<ConstValue> made ExprInfo 160 bytes, and writing that table was a fifth of a
// large translation (bench/NOTES.md). Few nodes have a constant value.
//
// The T lives in a memory resource: sema gives the Boxed of every ExprInfo the module's table
// arena, so the 30,000 constants of a large program are not 30,000 heap blocks (their page
// faults were a twelfth of the translation). A Boxed keeps its resource when assigned to:
// `info.value = ConstValue::Ordinal(...)` builds the value in the table's arena (or in the value
// already there). Without a resource it uses the heap. Deleting the value runs its destructor
// and gives the memory back to the resource.
#pragma once

#include <memory_resource>
#include <new>
#include <optional>
#include <utility>

namespace roopc::sema {

template <class T> class Boxed {
public:
  Boxed() = default;
  // Empty, with the values it will hold kept in `memory` (null: the heap).
  explicit Boxed(std::pmr::memory_resource *memory) : memory_(memory) {}
  Boxed(std::nullopt_t) {}
  Boxed(const T &v) { set(v); }
  Boxed(T &&v) { set(std::move(v)); }
  Boxed(const std::optional<T> &o) {
    if (o)
      set(*o);
  }
  Boxed(std::optional<T> &&o) {
    if (o)
      set(std::move(*o));
  }
  Boxed(const Boxed &o) : memory_(o.memory_) {
    if (o.p_)
      set(*o.p_);
  }
  Boxed(Boxed &&o) noexcept : p_(std::exchange(o.p_, nullptr)), memory_(o.memory_) {}
  ~Boxed() { reset(); }
  // Where an empty Boxed will keep the values assigned to it (null: the heap).
  void use_memory(std::pmr::memory_resource *memory) {
    reset();
    memory_ = memory;
  }

  // Assignments keep this Boxed's resource.
  Boxed &operator=(const Boxed &o) {
    if (this != &o) {
      if (o.p_)
        set(*o.p_);
      else
        reset();
    }
    return *this;
  }
  Boxed &operator=(Boxed &&o) noexcept {
    if (this == &o)
      return *this;
    if (o.memory_ == memory_) {
      reset();
      p_ = std::exchange(o.p_, nullptr);
    } else if (o.p_) {
      set(std::move(*o.p_));
      o.reset();
    } else {
      reset();
    }
    return *this;
  }
  Boxed &operator=(const T &v) {
    set(v);
    return *this;
  }
  Boxed &operator=(T &&v) {
    set(std::move(v));
    return *this;
  }
  Boxed &operator=(const std::optional<T> &o) {
    if (o)
      set(*o);
    else
      reset();
    return *this;
  }
  Boxed &operator=(std::nullopt_t) {
    reset();
    return *this;
  }

  bool has_value() const { return p_ != nullptr; }
  explicit operator bool() const { return p_ != nullptr; }
  T &operator*() { return *p_; }
  const T &operator*() const { return *p_; }
  T *operator->() { return p_; }
  const T *operator->() const { return p_; }
  T &value() { return *p_; }
  const T &value() const { return *p_; }
  template <class U> T value_or(U &&other) const {
    return p_ ? *p_ : static_cast<T>(std::forward<U>(other));
  }
  template <class... A> T &emplace(A &&...args) {
    reset();
    p_ = make(std::forward<A>(args)...);
    return *p_;
  }
  void reset() {
    if (p_ != nullptr) {
      p_->~T();
      memory()->deallocate(p_, sizeof(T), alignof(T));
      p_ = nullptr;
    }
  }
  operator std::optional<T>() const { return p_ ? std::optional<T>(*p_) : std::nullopt; }

private:
  std::pmr::memory_resource *memory() const {
    return memory_ != nullptr ? memory_ : std::pmr::new_delete_resource();
  }
  template <class... A> T *make(A &&...args) {
    void *m = memory()->allocate(sizeof(T), alignof(T));
    return ::new (m) T(std::forward<A>(args)...);
  }
  template <class U> void set(U &&v) {
    if (p_ != nullptr)
      *p_ = std::forward<U>(v);
    else
      p_ = make(std::forward<U>(v));
  }

  T *p_ = nullptr;
  std::pmr::memory_resource *memory_ = nullptr;
};

} // namespace roopc::sema
