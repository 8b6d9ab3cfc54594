// Sizes and alignments of TP types in roopc's two data layouts (layout.hpp).
#include "sema/layout.hpp"

#include <algorithm>

namespace roopc::sema {

namespace {

std::int64_t AlignUp(std::int64_t x, std::int64_t a) { return a <= 1 ? x : (x + a - 1) / a * a; }

// Alignment of a scalar of `size` bytes: 1 in TP's layout (Packed storage), natural in the
// native one.
Layout Scalar(std::int64_t size, DataLayout mode) {
  return Layout{size, mode == DataLayout::Turbo ? 1 : size};
}

bool HasVirtualBase(const Type *o) {
  for (const Type *p = o->object ? o->object->parent : nullptr; p && p->object;
       p = p->object->parent)
    if (p->object->hasVmt)
      return true;
  return false;
}

} // namespace

int EnumBytes(const Type *t) { return t->hi - t->lo + 1 > 256 ? 2 : 1; }

bool IsPackedScalar(const Type *t, DataLayout mode) {
  if (mode != DataLayout::Turbo || !t)
    return false;
  switch (t->kind) {
  case TypeKind::Integer:
    return IntBits(t->intKind) > 8;
  case TypeKind::Enum:
    return EnumBytes(t) > 1;
  case TypeKind::Subrange: {
    const Type *b = OrdinalBase(t);
    if (b && b->kind == TypeKind::Integer)
      return IntBits(StorageFor(t->lo, t->hi)) > 8;
    return b && IsPackedScalar(b, mode);
  }
  case TypeKind::Real:
    return true;
  default:
    return false;
  }
}

std::optional<Layout> RecordPartLayout(const Type *t, const std::vector<int> &prefix,
                                       DataLayout mode) {
  Layout l{0, 1};
  auto starts = [&](const Field &f) {
    return f.variant.size() >= prefix.size() &&
           std::equal(prefix.begin(), prefix.end(), f.variant.begin());
  };
  int maxVariant = -1;
  for (const Field &f : t->fields) {
    if (!starts(f))
      continue;
    if (f.variant.size() == prefix.size()) {
      auto fl = TypeLayout(f.type, mode);
      if (!fl)
        return std::nullopt;
      l.size = AlignUp(l.size, fl->align) + fl->size;
      l.align = std::max(l.align, fl->align);
    } else {
      maxVariant = std::max(maxVariant, f.variant[prefix.size()]);
    }
  }
  if (maxVariant >= 0) {
    // the variants overlay each other (a C++ union of one struct per variant)
    Layout u{0, 1};
    for (int v = 0; v <= maxVariant; ++v) {
      std::vector<int> p = prefix;
      p.push_back(v);
      auto vl = RecordPartLayout(t, p, mode);
      if (!vl)
        return std::nullopt;
      u.size = std::max(u.size, AlignUp(vl->size, vl->align));
      u.align = std::max(u.align, vl->align);
    }
    l.size = AlignUp(l.size, u.align) + u.size;
    l.align = std::max(l.align, u.align);
  }
  if (l.size == 0 && !prefix.empty())
    return l;
  // (C++ gives an empty struct 1 byte; TP's empty record has 0)
  l.size = AlignUp(std::max<std::int64_t>(l.size, prefix.empty() ? 1 : 0), l.align);
  return l;
}

std::optional<Layout> TypeLayout(const Type *t, DataLayout mode) {
  if (!t || IsError(t))
    return std::nullopt;
  switch (t->kind) {
  case TypeKind::Integer:
    return Scalar(IntBits(t->intKind) / 8, mode);
  case TypeKind::Boolean:
  case TypeKind::Char:
    return Layout{1, 1};
  case TypeKind::Enum:
    return Scalar(mode == DataLayout::Turbo ? EnumBytes(t) : (EnumBytes(t) > 1 ? 2 : 1), mode);
  case TypeKind::Subrange: {
    const Type *b = OrdinalBase(t);
    if (b && b->kind == TypeKind::Integer)
      return Scalar(IntBits(StorageFor(t->lo, t->hi)) / 8, mode);
    return TypeLayout(b, mode);
  }
  case TypeKind::Real:
    if (mode == DataLayout::Turbo) {
      switch (t->realKind) {
      case RealKind::Real:
        return Layout{6, 1};
      case RealKind::Single:
        return Layout{4, 1};
      case RealKind::Extended:
        return Layout{10, 1};
      default: // double, comp
        return Layout{8, 1};
      }
    }
    switch (t->realKind) {
    case RealKind::Single:
      return Layout{4, 4};
    case RealKind::Extended:
      return Layout{16, 16};
    default:
      return Layout{8, 8};
    }
  case TypeKind::String:
    return Layout{t->maxLen + 1, 1};
  case TypeKind::Array: {
    if (t->openArray)
      return std::nullopt;
    auto e = TypeLayout(t->base, mode);
    if (!e)
      return std::nullopt;
    return Layout{e->size * OrdCount(t->index), e->align};
  }
  case TypeKind::Set: {
    const std::int64_t lo = t->base ? OrdLow(t->base) : 0;
    const std::int64_t hi = t->base ? OrdHigh(t->base) : 255;
    return Layout{hi / 8 - lo / 8 + 1, 1};
  }
  case TypeKind::Pointer:
  case TypeKind::Procedural:
  case TypeKind::Nil:
    return Layout{8, 8};
  case TypeKind::Record:
    return RecordPartLayout(t, {}, mode);
  case TypeKind::Object: {
    // TP's layout of an object (what SizeOf reports): the fields, ancestors' first, and the
    // VMT link (8 bytes here, TP's was 2) after the fields of the first type in the chain
    // that has virtual methods. (The C++ class keeps its vptr first: docs/codegen.md.)
    std::vector<const Type *> chain;
    for (const Type *o = t; o && o->kind == TypeKind::Object && o->object; o = o->object->parent)
      chain.insert(chain.begin(), o);
    Layout l{0, 1};
    for (const Type *o : chain) {
      for (const Field &f : o->fields) {
        auto fl = TypeLayout(f.type, mode);
        if (!fl)
          return std::nullopt;
        l.size = AlignUp(l.size, fl->align) + fl->size;
        l.align = std::max(l.align, fl->align);
      }
      if (o->object->hasVmt && !HasVirtualBase(o)) {
        const std::int64_t link = mode == DataLayout::Turbo ? 8 : 2; // native: TP's size
        const std::int64_t align = mode == DataLayout::Turbo ? 1 : 2;
        l.size = AlignUp(l.size, align) + link;
        l.align = std::max(l.align, align);
      }
    }
    l.size = AlignUp(l.size, l.align);
    return l;
  }
  default:
    return std::nullopt;
  }
}

} // namespace roopc::sema
