// Token kind names and keyword lookup (from token_kinds.def) and the TokenizedBuffer's tables.
#include "lex/token.hpp"

#include <array>

#include "source/word_table.hpp"

namespace roopc::lex {
namespace {

constexpr std::array kDescriptions = {
#define ROOPC_TOKEN(Name, Description) std::string_view(Description),
#define ROOPC_KEYWORD(Name, Spelling) std::string_view("'" Spelling "'"),
#define ROOPC_PUNCT(Name, Spelling) std::string_view("'" Spelling "'"),
#include "lex/token_kinds.def"
};

struct KeywordEntry {
  std::string_view spelling;
  TokenKind kind;
};

constexpr std::array kKeywords = {
#define ROOPC_KEYWORD(Name, Spelling) KeywordEntry{Spelling, TokenKind::Kw##Name},
#include "lex/token_kinds.def"
};

constexpr TokenKind kFirstKeyword = kKeywords.front().kind;
constexpr TokenKind kLastKeyword = kKeywords.back().kind;

} // namespace

std::string_view Describe(TokenKind kind) { return kDescriptions[static_cast<std::size_t>(kind)]; }

bool IsKeyword(TokenKind kind) { return kind >= kFirstKeyword && kind <= kLastKeyword; }

TokenKind KeywordKind(std::string_view text) {
  // Every identifier the lexer reads is looked up here: a hash table built at compile time.
  static constexpr WordTable<kKeywords.size()> kTable(
      [] {
        std::array<std::string_view, kKeywords.size()> words{};
        for (std::size_t i = 0; i < kKeywords.size(); ++i)
          words[i] = kKeywords[i].spelling;
        return words;
      }(),
      /*foldCase=*/true);
  const int i = kTable.Find(text);
  return i < 0 ? TokenKind::Identifier : kKeywords[static_cast<std::size_t>(i)].kind;
}

std::string_view TokenizedBuffer::Spelling(const Token &token) const {
  return sources_->Text(token.loc.file).substr(token.loc.offset, token.length);
}

std::uint32_t TokenizedBuffer::AddInt(std::uint64_t v) {
  ints_.push_back(v);
  return static_cast<std::uint32_t>(ints_.size() - 1);
}
std::uint32_t TokenizedBuffer::AddReal(double v) {
  reals_.push_back(v);
  return static_cast<std::uint32_t>(reals_.size() - 1);
}
std::uint32_t TokenizedBuffer::AddString(std::string v) {
  strings_.push_back(std::move(v));
  return static_cast<std::uint32_t>(strings_.size() - 1);
}
std::uint32_t TokenizedBuffer::AddTrivia(Trivia t) {
  trivia_.push_back(std::move(t));
  return static_cast<std::uint32_t>(trivia_.size() - 1);
}

} // namespace roopc::lex
