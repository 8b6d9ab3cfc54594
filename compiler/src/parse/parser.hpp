// The Parser class shared by the grammar-area files (module.cpp, decls.cpp, types.cpp,
// objects.cpp, stmts.cpp, exprs.cpp); parser.cpp holds the token cursor, error reporting,
// recovery and comment attachment. Internal to roopc_parse.
//
// Error handling: a syntax error is reported once per token (a second error at the same token
// is suppressed, so recovery does not cascade), then the caller synchronises by skipping to a
// token that can continue the enclosing construct (';', 'end', a section keyword...). Every
// loop either consumes a token or stops, so no input makes the parser hang; recursion is
// bounded by ParseOptions::max_depth.
#pragma once

#include "parse/parse.hpp"

#include <initializer_list>

namespace roopc::parse {

using lex::Token;
using lex::TokenKind;

class Parser {
public:
  Parser(const lex::TokenizedBuffer &tokens, diag::DiagnosticEngine &diags,
         const ParseOptions &options);

  std::unique_ptr<ast::Module> ParseModule();

  // ---- cursor ---------------------------------------------------------------------------
  // Inline: the parser asks for the current token several times per token.
  const Token &Tok(std::size_t ahead = 0) const {
    // Once the error limit is hit everything looks like the end of the file, so parsing stops.
    if (diags_.LimitReached())
      return eof_;
    const std::size_t i = pos_ + ahead;
    return i < token_count_ ? tokens_begin_[i] : *last_;
  }
  TokenKind Kind(std::size_t ahead = 0) const { return Tok(ahead).kind; }
  bool At(TokenKind kind) const { return Kind() == kind; }
  bool AtAny(std::initializer_list<TokenKind> kinds) const;
  // The current token is an identifier spelled `name` (any case): standard directives such as
  // forward, virtual, private are identifiers.
  bool AtIdent(std::string_view name, std::size_t ahead = 0) const;
  SourceLoc Loc() const { return Tok().loc; }
  std::size_t Pos() const { return pos_; }
  const Token &Consume();
  bool Accept(TokenKind kind);
  // Consumes `kind` or reports "expected K, found X" (without consuming). Returns success.
  bool Expect(TokenKind kind);
  std::string Found() const; // the current token as a message quotes it
  std::string_view Spelling(const Token &t) const { return tokens_.Spelling(t); }

  // ---- diagnostics and recovery -----------------------------------------------------------
  // Returns whether the error was reported (false: another one was already at this token).
  template <class... Args> bool Error(SourceLoc loc, diag::DiagId id, const Args &...args) {
    if (pos_ == last_error_pos_)
      return false;
    last_error_pos_ = pos_;
    diags_.Report(loc, id, args...);
    return true;
  }
  template <class... Args> bool ErrorHere(diag::DiagId id, const Args &...args) {
    return Error(Loc(), id, args...);
  }
  // Expects the `end` closing a construct opened by `opener` (begin, case, record...); at the
  // end of the file a note points at the opener.
  bool ExpectEnd(SourceLoc opener_loc, std::string_view opener);
  // Unconditional (warnings, "not supported"): not subject to one-error-per-token.
  template <class... Args> void Report(SourceLoc loc, diag::DiagId id, const Args &...args) {
    diags_.Report(loc, id, args...);
  }
  // Skips tokens until one of `stops` (or end of file), not consuming it.
  void SkipUntil(std::initializer_list<TokenKind> stops);
  // Skips to the end of a broken statement: ';', 'end', 'else', 'until' or a section keyword.
  void SyncStatement();
  // Skips to the next declaration: after a ';' or at a section keyword / 'begin'.
  void SyncDeclaration();
  bool AtSectionStart() const;
  bool NextStatementOnLaterLine() const;

  // Bounded recursion: the guard reports nesting_too_deep once and marks itself failed.
  class DepthGuard {
  public:
    explicit DepthGuard(Parser &p) : p_(p), ok_(++p.depth_ <= p.options_.max_depth) {
      if (!ok_)
        p_.TooDeep(); // inline: a guard is made for every nested construct
    }
    ~DepthGuard() { --p_.depth_; }
    DepthGuard(const DepthGuard &) = delete;
    DepthGuard &operator=(const DepthGuard &) = delete;
    bool ok() const { return ok_; }

  private:
    Parser &p_;
    bool ok_;
  };

  // ---- building nodes ---------------------------------------------------------------------
  template <class T> ast::Ptr<T> Make(SourceLoc loc) {
    ast::Ptr<T> node = ast::New<T>(*arena_, loc);
    node->id = next_id_++;
    return node;
  }
  // Comments and directives of tokens [from, Pos()) not yet attached to a node.
  std::vector<ast::Comment> TakeComments(std::size_t from);
  std::vector<ast::Comment> TakeComments(std::size_t from, std::size_t to);
  ast::Ident ParseIdent(); // reports and returns an empty Ident on error
  // At the name of a declaration: an identifier, or a reserved word that is followed by one of
  // `followers` (`begin: integer;`), which is reported and then taken as the name.
  bool AtDeclName(std::initializer_list<TokenKind> followers) const;
  ast::Ident ParseDeclName();
  ast::Ident IdentFrom(const Token &t) const;

  // ---- module.cpp -------------------------------------------------------------------------
  void ParseProgram(ast::Module &m);
  void ParseUnit(ast::Module &m);
  std::vector<ast::UsedUnit> ParseUses();
  void CollectDirectives(ast::Module &m) const;

  // ---- decls.cpp --------------------------------------------------------------------------
  enum class DeclContext : std::uint8_t { Block, Interface, Implementation };
  void ParseDeclarations(std::vector<ast::DeclPtr> &decls, DeclContext context);
  void ParseLabelSection(std::vector<ast::DeclPtr> &decls);
  void ParseConstSection(std::vector<ast::DeclPtr> &decls);
  void ParseTypeSection(std::vector<ast::DeclPtr> &decls);
  void ParseVarSection(std::vector<ast::DeclPtr> &decls);
  ast::DeclPtr ParseRoutineDecl(DeclContext context);
  ast::RoutineHeading ParseRoutineHeading(bool allow_qualified, bool anonymous);
  std::vector<ast::ParamGroup> ParseParams();
  ast::TypePtr ParseParamType();
  void ParseRoutineDirectives(ast::RoutineHeading &h, bool in_object);
  std::unique_ptr<ast::Block> ParseBlock(bool assembler);
  ast::ExprPtr ParseTypedConstValue();

  // ---- types.cpp --------------------------------------------------------------------------
  ast::TypePtr ParseType();
  ast::TypePtr ParseTypeIdent(); // a (possibly unit-qualified) type identifier or `string`
  ast::TypePtr ParseArrayType(bool packed, SourceLoc loc);
  ast::TypePtr ParseRecordType(bool packed, SourceLoc loc);
  void ParseFieldList(ast::FieldList &list, TokenKind closer);
  std::vector<ast::CaseLabel> ParseCaseLabels();

  // ---- objects.cpp ------------------------------------------------------------------------
  ast::TypePtr ParseObjectType(SourceLoc loc);

  // ---- stmts.cpp --------------------------------------------------------------------------
  ast::StmtPtr ParseStatement();
  ast::Ptr<ast::CompoundStmt> ParseCompound();
  void ParseStatementList(std::vector<ast::StmtPtr> &stmts,
                          std::initializer_list<TokenKind> terminators);
  ast::StmtPtr ParseIf();
  ast::StmtPtr ParseCase();
  ast::StmtPtr ParseWhile();
  ast::StmtPtr ParseRepeat();
  ast::StmtPtr ParseFor();
  ast::StmtPtr ParseWith();
  ast::StmtPtr ParseGoto();
  ast::Ptr<ast::AsmStmt> ParseAsm();
  ast::StmtPtr ParseInlineStmt();
  ast::StmtPtr ParseSimpleStatement();
  bool AtLabelPrefix() const;
  bool AtStatementStart() const;

  // ---- exprs.cpp --------------------------------------------------------------------------
  // expression = simple-expression [ relop simple-expression ]; `first` (optional) is an
  // already parsed leading factor (typed-constant parentheses).
  ast::ExprPtr ParseExpr(ast::ExprPtr first = nullptr);
  ast::ExprPtr ParseSimpleExpr(ast::ExprPtr first = nullptr);
  ast::ExprPtr ParseTerm(ast::ExprPtr first = nullptr);
  ast::ExprPtr ParseFactor();
  ast::ExprPtr ParseDesignator(); // identifier / inherited with selectors (statements)
  ast::ExprPtr ParseSelectors(ast::ExprPtr base);
  ast::ExprPtr ParseSetConstructor();
  ast::ExprPtr ParseStringPieces();
  ast::ExprPtr ParseCallArg();
  bool AtControlChar() const;
  ast::ExprPtr Error_Expr(SourceLoc loc) { return Make<ast::ErrorExpr>(loc); }

  const lex::TokenizedBuffer &tokens_;
  diag::DiagnosticEngine &diags_;
  const ParseOptions &options_;

private:
  void TooDeep(); // reports nesting_too_deep once
  std::shared_ptr<Arena> arena_; // the nodes' memory (ParseOptions::arena or a new one)
  const Token *tokens_begin_;  // tokens_.tokens(), which does not change while parsing
  std::size_t token_count_;
  const Token *last_;          // what Tok gives past the end: the last token (or eof_)
  std::size_t pos_ = 0;
  std::size_t last_error_pos_ = SIZE_MAX;
  unsigned depth_ = 0;
  bool depth_reported_ = false;
  std::uint32_t next_id_ = 0;
  // The tokens that have leading trivia (comments, directives), in order, and whether a node
  // took them: TakeComments visits only these, not every token of its range.
  std::vector<std::uint32_t> trivia_tokens_;
  std::vector<bool> trivia_taken_; // parallel to trivia_tokens_
  Token eof_;

public:
  bool case_arm_ = false; // parsing the statement of a case arm: `; else` belongs to the case
  std::uint32_t NodeCount() const { return next_id_; }
  const std::shared_ptr<Arena> &arena() const { return arena_; }
};

} // namespace roopc::parse
