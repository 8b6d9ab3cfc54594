// The lexer's entry point: Lex turns one file of the SourceManager into a TokenizedBuffer,
// reporting malformed tokens (unterminated strings and comments, bad character codes, stray
// characters) to the DiagnosticEngine and always producing a well-formed buffer.
#pragma once

#include "diag/diagnostic.hpp"
#include "lex/token.hpp"

namespace roopc::lex {

// The buffer's tables are allocated from `memory`.
TokenizedBuffer Lex(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
                    std::pmr::memory_resource *memory = std::pmr::new_delete_resource());

// Lexes `file` and appends its tokens to `out`, with the final EndOfFile only if append_eof
// (without it, the trivia after the last token are left in out.trivia() unattached).
void LexInto(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
             TokenizedBuffer &out, bool append_eof);

} // namespace roopc::lex
