// The preprocessor step between lexing and parsing: {$I file} includes (searched beside the
// including file, then in the include directories), conditional compilation ({$DEFINE},
// {$UNDEF}, {$IFDEF}, {$IFNDEF}, {$IFOPT}, {$ELSE}, {$ENDIF}). Tokens in inactive branches
// are dropped; every directive stays visible as trivia for the parser, which records the
// switches ({$R+} ...) in ast::Module::directives.
#pragma once

#include "diag/diagnostic.hpp"
#include "lex/token.hpp"

#include <string>
#include <vector>

namespace roopc::lex {

struct PreprocessOptions {
  std::vector<std::string> include_dirs;
  std::vector<std::string> defines; // predefined symbols (VER70, MSDOS, CPU86 and ROOPL are always on)
};

// Returns the preprocessed token stream. Include files are added to `sources` (so a driver
// can list them in a depfile).
TokenizedBuffer Preprocess(const TokenizedBuffer &input, SourceManager &sources,
                           diag::DiagnosticEngine &diags, const PreprocessOptions &options);

} // namespace roopc::lex
