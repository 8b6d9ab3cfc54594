// The parser's entry points. Parse builds the AST of a program or unit from a token stream by
// recursive descent (one file per grammar area: module.cpp, decls.cpp, types.cpp, objects.cpp,
// stmts.cpp, exprs.cpp), reporting syntax errors with recovery so one run finds several. It
// always returns a module, however broken the input.
#pragma once

#include "ast/ast.hpp"
#include "diag/diagnostic.hpp"
#include "lex/preprocess.hpp"
#include "lex/token.hpp"

#include <memory>

namespace roopc::parse {

struct ParseOptions {
  lex::PreprocessOptions preprocess;
  unsigned max_depth = 500; // nesting of statements/expressions/types before "nested too deeply"
  // Where the tree's nodes are made (ast::Module::arena). Null: a new arena, sized from the
  // tokens, owned by the module. A driver passes one arena for the program and its units.
  std::shared_ptr<Arena> arena;
};

std::unique_ptr<ast::Module> Parse(const lex::TokenizedBuffer &tokens,
                                   diag::DiagnosticEngine &diags, const ParseOptions &options = {});

// Lex + preprocess + parse one file already added to `sources` (include files get added too).
std::unique_ptr<ast::Module> ParseFile(SourceManager &sources, FileId file,
                                       diag::DiagnosticEngine &diags,
                                       const ParseOptions &options = {});

} // namespace roopc::parse
