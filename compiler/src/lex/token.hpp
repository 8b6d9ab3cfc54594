// Token kinds (token_kinds.def), the Token record and the TokenizedBuffer the lexer produces
// and the parser reads. Comments and directives are not tokens: they are trivia attached to the
// token that follows them, so the parser can hand them to the AST and the emitter to the C++.
#pragma once

#include "source/source_manager.hpp"

#include <cstdint>
#include <memory_resource>
#include <string>
#include <string_view>
#include <vector>

namespace roopc::lex {

enum class TokenKind : std::uint8_t {
#define ROOPC_TOKEN(Name, Description) Name,
#define ROOPC_KEYWORD(Name, Spelling) Kw##Name,
#define ROOPC_PUNCT(Name, Spelling) Name,
#include "lex/token_kinds.def"
};

// "identifier", "'begin'", "':='": how a kind is named in "expected ..." messages.
std::string_view Describe(TokenKind kind);
bool IsKeyword(TokenKind kind);
// The keyword spelled `text` (any case), or Identifier.
TokenKind KeywordKind(std::string_view text);

// A comment or a compiler directive between tokens.
struct Trivia {
  enum class Kind : std::uint8_t { Comment, Directive };
  enum class Style : std::uint8_t { Brace, ParenStar };
  Kind kind = Kind::Comment;
  Style style = Style::Brace;
  SourceLoc loc;
  std::uint32_t length = 0; // of the whole comment including delimiters
  std::string text;         // the content between the delimiters
  bool same_line = false;   // no line break between the previous token and the comment
  // Directives only: the name in upper case ("R", "I", "DEFINE") and its argument, trimmed.
  std::string directive_name;
  std::string directive_argument;
};

struct Token {
  TokenKind kind = TokenKind::EndOfFile;
  SourceLoc loc;
  std::uint32_t length = 0;       // bytes of source spelling
  std::uint32_t value = 0;        // literals: index into the buffer's value table of that kind
  std::uint32_t trivia_begin = 0; // leading trivia: buffer.trivia()[trivia_begin, trivia_end)
  std::uint32_t trivia_end = 0;
  bool space_before = false; // whitespace or a comment separates it from the previous token
};

// The lexer's output: tokens in order, always ending with exactly one EndOfFile token (which
// carries the trivia at the end of the file), literal values and trivia. Its tables live in
// `memory` (the parser passes an arena sized from the file: source/arena.hpp).
class TokenizedBuffer {
public:
  explicit TokenizedBuffer(const SourceManager &sources,
                           std::pmr::memory_resource *memory = std::pmr::new_delete_resource())
      : sources_(&sources), tokens_(memory), trivia_(memory), ints_(memory), reals_(memory),
        strings_(memory) {}

  const std::pmr::vector<Token> &tokens() const { return tokens_; }
  const std::pmr::vector<Trivia> &trivia() const { return trivia_; }
  std::pmr::memory_resource *memory() const { return tokens_.get_allocator().resource(); }
  const SourceManager &sources() const { return *sources_; }

  std::string_view Spelling(const Token &token) const;
  std::uint64_t IntValue(const Token &token) const { return ints_[token.value]; }
  double RealValue(const Token &token) const { return reals_[token.value]; }
  const std::string &StringValue(const Token &token) const { return strings_[token.value]; }

  // Building (used by the lexer and the preprocessor).
  std::uint32_t AddInt(std::uint64_t v);
  std::uint32_t AddReal(double v);
  std::uint32_t AddString(std::string v);
  std::uint32_t AddTrivia(Trivia t);
  void AddToken(const Token &token) { tokens_.push_back(token); }
  // Room for about `count` tokens: growing the vector token by token reallocates and faults in
  // fresh pages again and again (a fifth of the time of a large translation, bench/NOTES.md).
  void ReserveTokens(std::size_t count) { tokens_.reserve(count); }
  std::pmr::vector<Token> &mutable_tokens() { return tokens_; }

private:
  const SourceManager *sources_;
  std::pmr::vector<Token> tokens_;
  std::pmr::vector<Trivia> trivia_;
  std::pmr::vector<std::uint64_t> ints_;
  std::pmr::vector<double> reals_;
  std::pmr::vector<std::string> strings_;
};

} // namespace roopc::lex
