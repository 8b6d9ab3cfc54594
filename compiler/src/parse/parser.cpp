// The parser's machinery: token cursor, "expected X, found Y" reporting with one error per
// token, synchronisation for recovery, bounded recursion, comment attachment, and the two
// entry functions of parse.hpp.
#include "parse/parser.hpp"

#include "lex/lex.hpp"

#include <algorithm>

namespace roopc::parse {

using diag::DiagId;

namespace {

// About how much tree a token stream gives (nodes, their names and child lists), for sizing a
// module's own arena when the driver does not pass one.
std::size_t ExpectedTreeBytes(std::size_t tokens) { return tokens * 64; }

// The tokens of a file of `bytes` bytes: the lexer reserves room for one a byte (28 bytes each,
// address space only), plus trivia and literals; the preprocessed copy when there is one.
std::size_t ExpectedTokenBytes(std::size_t bytes) { return bytes * 40; }

} // namespace

Parser::Parser(const lex::TokenizedBuffer &tokens, diag::DiagnosticEngine &diags,
               const ParseOptions &options)
    : tokens_(tokens), diags_(diags), options_(options),
      arena_(options.arena ? options.arena
                           : std::make_shared<Arena>(ExpectedTreeBytes(tokens.tokens().size()))),
      tokens_begin_(tokens.tokens().data()), token_count_(tokens.tokens().size()),
      last_(tokens.tokens().empty() ? &eof_ : &tokens.tokens().back()) {
  const auto &toks = tokens.tokens();
  for (std::size_t i = 0; i < toks.size(); ++i)
    if (toks[i].trivia_begin != toks[i].trivia_end)
      trivia_tokens_.push_back(static_cast<std::uint32_t>(i));
  trivia_taken_.assign(trivia_tokens_.size(), false);
  eof_.kind = TokenKind::EndOfFile;
  if (!tokens.tokens().empty())
    eof_.loc = tokens.tokens().back().loc;
}

bool Parser::AtAny(std::initializer_list<TokenKind> kinds) const {
  TokenKind k = Kind();
  for (TokenKind want : kinds)
    if (k == want)
      return true;
  return false;
}

bool Parser::AtIdent(std::string_view name, std::size_t ahead) const {
  const Token &t = Tok(ahead);
  return t.kind == TokenKind::Identifier && ast::SameName(Spelling(t), name);
}

const Token &Parser::Consume() {
  const Token &t = Tok();
  if (t.kind != TokenKind::EndOfFile)
    ++pos_;
  return t;
}

bool Parser::Accept(TokenKind kind) {
  if (!At(kind))
    return false;
  Consume();
  return true;
}

bool Parser::Expect(TokenKind kind) {
  if (Accept(kind))
    return true;
  ErrorHere(DiagId::expected_token, lex::Describe(kind), Found());
  return false;
}

bool Parser::ExpectEnd(SourceLoc opener_loc, std::string_view opener) {
  if (Accept(TokenKind::KwEnd))
    return true;
  bool at_eof = At(TokenKind::EndOfFile);
  if (ErrorHere(DiagId::expected_token, lex::Describe(TokenKind::KwEnd), Found()) && at_eof)
    Report(opener_loc, DiagId::note_unclosed, opener);
  return false;
}

std::string Parser::Found() const {
  const Token &t = Tok();
  if (t.kind == TokenKind::EndOfFile)
    return "end of file";
  return "'" + std::string(Spelling(t)) + "'";
}

bool Parser::AtSectionStart() const {
  return AtAny({TokenKind::KwConst, TokenKind::KwType, TokenKind::KwVar, TokenKind::KwLabel,
                TokenKind::KwProcedure, TokenKind::KwFunction, TokenKind::KwConstructor,
                TokenKind::KwDestructor, TokenKind::KwImplementation, TokenKind::KwInterface,
                TokenKind::KwUses});
}

void Parser::SkipUntil(std::initializer_list<TokenKind> stops) {
  while (!At(TokenKind::EndOfFile)) {
    for (TokenKind s : stops)
      if (At(s))
        return;
    Consume();
  }
}

void Parser::SyncStatement() {
  while (!At(TokenKind::EndOfFile)) {
    if (AtAny({TokenKind::Semicolon, TokenKind::KwEnd, TokenKind::KwElse, TokenKind::KwUntil}) ||
        AtSectionStart())
      return;
    Consume();
  }
}

void Parser::SyncDeclaration() {
  while (!At(TokenKind::EndOfFile)) {
    if (Accept(TokenKind::Semicolon))
      return;
    if (AtSectionStart() || At(TokenKind::KwBegin))
      return;
    Consume();
  }
}

void Parser::TooDeep() {
  if (!depth_reported_) {
    depth_reported_ = true;
    Error(Loc(), DiagId::nesting_too_deep, options_.max_depth);
  }
}

std::vector<ast::Comment> Parser::TakeComments(std::size_t from) {
  return TakeComments(from, pos_);
}

std::vector<ast::Comment> Parser::TakeComments(std::size_t from, std::size_t to) {
  std::vector<ast::Comment> out;
  const auto &toks = tokens_.tokens();
  to = std::min(to, toks.size());
  auto first = std::lower_bound(trivia_tokens_.begin(), trivia_tokens_.end(), from);
  for (std::size_t n = static_cast<std::size_t>(first - trivia_tokens_.begin());
       n < trivia_tokens_.size() && trivia_tokens_[n] < to; ++n) {
    if (trivia_taken_[n])
      continue;
    trivia_taken_[n] = true;
    const std::size_t i = trivia_tokens_[n];
    for (std::uint32_t k = toks[i].trivia_begin; k < toks[i].trivia_end; ++k) {
      const lex::Trivia &t = tokens_.trivia()[k];
      ast::Comment c;
      c.loc = t.loc;
      c.style = t.style == lex::Trivia::Style::Brace ? ast::Comment::Style::Brace
                                                     : ast::Comment::Style::ParenStar;
      c.text = t.text;
      c.is_directive = t.kind == lex::Trivia::Kind::Directive;
      c.same_line = t.same_line;
      out.push_back(std::move(c));
    }
  }
  return out;
}

ast::Ident Parser::IdentFrom(const Token &t) const {
  return ast::Ident{std::string(Spelling(t)), t.loc};
}

bool Parser::AtDeclName(std::initializer_list<TokenKind> followers) const {
  if (At(TokenKind::Identifier))
    return true;
  if (!lex::IsKeyword(Kind()))
    return false;
  for (TokenKind f : followers)
    if (Kind(1) == f)
      return true;
  return false;
}

ast::Ident Parser::ParseDeclName() {
  if (lex::IsKeyword(Kind())) {
    ErrorHere(DiagId::reserved_word_as_name, Spelling(Tok()));
    return IdentFrom(Consume());
  }
  return ParseIdent();
}

ast::Ident Parser::ParseIdent() {
  if (At(TokenKind::Identifier))
    return IdentFrom(Consume());
  ErrorHere(DiagId::expected_identifier, Found());
  return ast::Ident{"", Loc()};
}

std::unique_ptr<ast::Module> Parse(const lex::TokenizedBuffer &tokens,
                                   diag::DiagnosticEngine &diags, const ParseOptions &options) {
  Parser parser(tokens, diags, options);
  return parser.ParseModule();
}

std::unique_ptr<ast::Module> ParseFile(SourceManager &sources, FileId file,
                                       diag::DiagnosticEngine &diags, const ParseOptions &options) {
  // The tokens (raw and preprocessed) live in an arena of their own, sized from the file.
  // Once the tree is built it is reset and handed to the module for sema's side tables,
  // which so reuse pages that are faulted in and zeroed already.
  auto scratch = std::make_shared<Arena>(ExpectedTokenBytes(sources.Text(file).size()));
  std::unique_ptr<ast::Module> module;
  {
    // lexed on demand up to the final `end.` (lex/README.md)
    lex::TokenizedBuffer tokens =
        lex::Preprocess(file, sources, diags, options.preprocess, scratch.get());
    module = Parse(tokens, diags, options);
  }
  scratch->Reset();
  module->table_arena = std::move(scratch);
  module->file = file;
  return module;
}

} // namespace roopc::parse
