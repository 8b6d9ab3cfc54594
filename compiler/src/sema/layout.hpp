// Data layout: the size and alignment of every TP type as roopc's C++ lays it out, in
// Turbo Pascal's layout (the default: records and arrays packed without padding, `real` 6
// bytes, `extended` 10, enumerations 1 or 2) or in the native one (`{$ROOPL NATIVELAYOUT}`,
// `roopc --native-layout`: C++ alignment, `real` as an 8-byte double). SizeOf folds these
// sizes, the emitter writes the matching storage types (docs/codegen.md, "Data layout").
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "sema/types.hpp"

namespace roopc::sema {

enum class DataLayout : std::uint8_t { Turbo, Native };

struct Layout {
  std::int64_t size, align;
};

// The C++ size and alignment of t; nullopt where only the C++ compiler knows them (files,
// open arrays). Pointers and procedural values are 8 bytes aligned to 8 in both layouts (the
// one difference from TP's memory), so a record holding one has C++ padding around it.
std::optional<Layout> TypeLayout(const Type *t, DataLayout mode);

// The part of record t whose variant path starts with `prefix` (TypeLayout of a record is
// RecordPartLayout(t, {}, mode)).
std::optional<Layout> RecordPartLayout(const Type *t, const std::vector<int> &prefix,
                                       DataLayout mode);

// Whether a variable of type t is held in a storage type in TP's layout: a multi-byte
// number (integer, word, longint, a subrange of them, an enumeration of more than 256
// values, single, double, extended, comp) as pas::Packed<T>, `real` as pas::Real48.
bool IsPackedScalar(const Type *t, DataLayout mode);

// Whether a variable of type t whose bytes nothing sees (Symbol::addressed false, not in a
// unit's interface) is held as a plain C++ value instead (a `real` as pas::RoundedReal, a
// double rounded to the 6-byte real on every store): what IsPackedScalar says.
inline bool HeldAsValue(const Type *t, DataLayout mode) { return IsPackedScalar(t, mode); }

// The number of bytes TP gives an enumeration: 1 up to 256 values, else 2.
int EnumBytes(const Type *t);

} // namespace roopc::sema
