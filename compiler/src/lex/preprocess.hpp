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
  std::vector<std::string> defines; // predefined symbols (VER70, MSDOS, CPU86 are always on)
};

// Lexes `file` on demand and returns its preprocessed token stream, which ends after the
// source's final `end.` (nothing after it is lexed). Include files are added to `sources` (so
// a driver can list them in a depfile).
// The buffers' tables are allocated from `memory` (the parser's token arena).
TokenizedBuffer Preprocess(FileId file, SourceManager &sources, diag::DiagnosticEngine &diags,
                           const PreprocessOptions &options,
                           std::pmr::memory_resource *memory = std::pmr::new_delete_resource());

} // namespace roopc::lex
