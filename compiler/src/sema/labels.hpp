// The labels of one block and the gotos to them, for TP 7's rules: a label is declared in the
// block's `label` section, defined once on a statement of that block's statement part (at any
// depth: inside repeat, while, for, if, case, with and compound statements), and a goto reaches
// it only from the same block (not from a nested or an enclosing routine). Checked when the
// block's statements are done, since a goto may jump forward.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "source/source_loc.hpp"

namespace roopc::sema {

struct BlockLabels {
  struct Label {
    std::string spelling;
    bool defined = false;
    SourceLoc definedAt;
    // The `for` and `with` statements around the definition, outermost first (their node
    // ids): a goto from outside one of them cannot be translated (C++ cannot jump past the
    // loop's range or the with's reference), so it must be inside all of them.
    std::vector<int> enclosing;
  };
  struct Jump {
    std::string key; // the label's name in lower case
    std::string spelling;
    SourceLoc loc;
    std::vector<int> enclosing;
  };
  std::unordered_map<std::string, Label> labels; // by lower-case name
  std::vector<Jump> jumps;
};

} // namespace roopc::sema
