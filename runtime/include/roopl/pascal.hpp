// The one header generated C++ includes: Turbo Pascal's System unit for roopc's output
// (docs/codegen.md is the contract). Kept light: no Eigen, no fmt, nothing heavy.
#pragma once

#include "rt/arith.hpp"
#include "rt/array.hpp"
#include "rt/dirs.hpp"
#include "rt/loc.hpp"
#include "rt/math.hpp"
#include "rt/memory.hpp"
#include "rt/objects.hpp"
#include "rt/ordinal.hpp"
#include "rt/packed.hpp"
#include "rt/real48.hpp"
#include "rt/set.hpp"
#include "rt/string.hpp"
#include "rt/strings.hpp"
#include "rt/text.hpp"
#include "rt/types.hpp"
#include "rt/untyped.hpp"
#include "rt/varrec.hpp"
