// The data layout a translation asks for: {$ROOPL NATIVELAYOUT} in the program (or unit) read
// from its directives (the preprocessor accepts it; TP would not, so programs that must still
// compile under TP write it as {$IFDEF ROOPL} {$ROOPL NATIVELAYOUT} {$ENDIF}).
#include <cctype>
#include <string>

#include "driver/translate.hpp"

namespace roopc::driver {

bool WantsNativeLayout(const ast::Module &m) {
  for (const ast::Directive &d : m.directives) {
    if (d.name != "ROOPL")
      continue;
    std::string arg;
    for (char c : d.argument)
      arg += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (arg.rfind("NATIVELAYOUT", 0) == 0)
      return true;
  }
  return false;
}

} // namespace roopc::driver
