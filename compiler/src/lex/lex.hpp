// The lexer's entry point: Lex turns one file of the SourceManager into a TokenizedBuffer,
// reporting malformed tokens (unterminated strings and comments, bad character codes, stray
// characters) to the DiagnosticEngine and always producing a well-formed buffer.
#pragma once

#include "diag/diagnostic.hpp"
#include "lex/token.hpp"

#include <memory>

namespace roopc::lex {

class Lexer;

// One file lexed on demand, token by token: the preprocessor pulls tokens from it and stops at
// the source's final `end.`, so whatever follows (notes, unterminated quotes and comments, any
// bytes) is never lexed and never reported.
class TokenStream {
public:
  // The buffer's tables are allocated from `memory` (the parser passes its token arena).
  TokenStream(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
              std::pmr::memory_resource *memory = std::pmr::new_delete_resource());
  ~TokenStream();
  TokenStream(const TokenStream &) = delete;
  TokenStream &operator=(const TokenStream &) = delete;

  // Lexes the next token into buffer() and returns it (valid until the next call); its leading
  // trivia are buffer().trivia()[trivia_begin, trivia_end). At the end of the file: the
  // EndOfFile token, again on every later call.
  const Token &Next();
  const TokenizedBuffer &buffer() const { return buffer_; }

private:
  TokenizedBuffer buffer_;
  std::unique_ptr<Lexer> lexer_;
  bool done_ = false;
};

// The buffer's tables are allocated from `memory`.
TokenizedBuffer Lex(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
                    std::pmr::memory_resource *memory = std::pmr::new_delete_resource());

// Lexes `file` and appends its tokens to `out`, with the final EndOfFile only if append_eof
// (without it, the trivia after the last token are left in out.trivia() unattached).
void LexInto(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
             TokenizedBuffer &out, bool append_eof);

} // namespace roopc::lex
