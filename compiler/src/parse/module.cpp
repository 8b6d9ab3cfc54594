// Programs and units: the outermost grammar, `uses` clauses, and collecting the compiler
// directives of the file into ast::Module::directives.
#include "parse/parser.hpp"

namespace roopc::parse {

using diag::DiagId;

// module = program | unit
std::unique_ptr<ast::Module> Parser::ParseModule() {
  auto m = std::make_unique<ast::Module>(Loc(), arena_);
  m->id = next_id_++;
  m->file = Loc().file;
  m->leading_comments = TakeComments(0, 1);
  if (At(TokenKind::KwUnit)) {
    ParseUnit(*m);
  } else if (At(TokenKind::KwLibrary)) {
    Report(Loc(), DiagId::not_supported, "a library (DLL)");
    Consume();
    ParseProgram(*m);
  } else {
    ParseProgram(*m);
  }
  // Text after `end.`: TP ignores it; say so once.
  if (!At(TokenKind::EndOfFile)) {
    Report(Loc(), DiagId::text_after_end);
  }
  const auto &toks = tokens_.tokens();
  if (!toks.empty())
    m->trailing_comments = TakeComments(pos_, toks.size());
  CollectDirectives(*m);
  m->node_count = next_id_;
  return m;
}

// program = [ "program" ident [ "(" ident { "," ident } ")" ] ";" ] [ uses ] block "."
void Parser::ParseProgram(ast::Module &m) {
  m.module_kind = ast::ModuleKind::Program;
  if (!AtAny({TokenKind::KwProgram, TokenKind::KwUses, TokenKind::KwBegin}) && !AtSectionStart()) {
    ErrorHere(DiagId::expected_program_or_unit, Found());
    SkipUntil({TokenKind::KwProgram, TokenKind::KwUses, TokenKind::KwBegin, TokenKind::KwConst,
               TokenKind::KwType, TokenKind::KwVar, TokenKind::KwLabel, TokenKind::KwProcedure,
               TokenKind::KwFunction, TokenKind::KwConstructor, TokenKind::KwDestructor});
  }
  if (Accept(TokenKind::KwProgram)) {
    m.name = ParseIdent();
    if (Accept(TokenKind::LParen)) {
      do {
        m.program_params.push_back(ParseIdent());
      } while (Accept(TokenKind::Comma));
      if (!Expect(TokenKind::RParen))
        SkipUntil({TokenKind::Semicolon});
    }
    if (!Expect(TokenKind::Semicolon))
      SyncDeclaration();
  }
  if (At(TokenKind::KwUses))
    m.uses = ParseUses();
  auto block = ParseBlock(false);
  m.block = std::move(*block);
  Expect(TokenKind::Dot);
}

// unit = "unit" ident ";"
//        "interface" [ uses ] { interface-declaration }
//        "implementation" [ uses ] { declaration }
//        ( "begin" statement-list "end" | "end" ) "."
void Parser::ParseUnit(ast::Module &m) {
  m.module_kind = ast::ModuleKind::Unit;
  Consume(); // unit
  m.name = ParseIdent();
  if (!Expect(TokenKind::Semicolon))
    SyncDeclaration();
  if (!Expect(TokenKind::KwInterface)) {
    SkipUntil({TokenKind::KwInterface, TokenKind::KwImplementation});
    Accept(TokenKind::KwInterface);
  }
  if (At(TokenKind::KwUses))
    m.uses = ParseUses();
  ParseDeclarations(m.interface_decls, DeclContext::Interface);
  if (!Expect(TokenKind::KwImplementation)) {
    SkipUntil({TokenKind::KwImplementation, TokenKind::KwBegin, TokenKind::KwEnd});
    Accept(TokenKind::KwImplementation);
  }
  if (At(TokenKind::KwUses))
    m.implementation_uses = ParseUses();
  ParseDeclarations(m.block.decls, DeclContext::Implementation);
  if (At(TokenKind::KwBegin)) {
    m.block.body = ParseCompound();
  } else {
    if (!Expect(TokenKind::KwEnd))
      SkipUntil({TokenKind::KwEnd});
    Accept(TokenKind::KwEnd);
  }
  Expect(TokenKind::Dot);
}

// uses = "uses" ident [ "in" string ] { "," ident [ "in" string ] } ";"
std::vector<ast::UsedUnit> Parser::ParseUses() {
  std::vector<ast::UsedUnit> uses;
  Consume(); // uses
  do {
    ast::UsedUnit u;
    u.name = ParseIdent();
    if (u.name.empty())
      break;
    if (Accept(TokenKind::KwIn)) {
      if (At(TokenKind::StringLiteral))
        u.in_file = tokens_.StringValue(Consume());
      else
        ErrorHere(DiagId::expected_token, "a file name string", Found());
    }
    uses.push_back(std::move(u));
  } while (Accept(TokenKind::Comma));
  if (!Expect(TokenKind::Semicolon))
    SyncDeclaration();
  return uses;
}

// Every directive trivia of the (preprocessed) buffer, in order. Switch lists such as
// {$R+,Q-} become one Directive per switch.
void Parser::CollectDirectives(ast::Module &m) const {
  for (const lex::Trivia &t : tokens_.trivia()) {
    if (t.kind != lex::Trivia::Kind::Directive)
      continue;
    const std::string &name = t.directive_name;
    const std::string &arg = t.directive_argument;
    bool switch_list = name.size() == 1 && !arg.empty() && (arg[0] == '+' || arg[0] == '-');
    if (!switch_list) {
      m.directives.push_back({t.loc, name, arg});
      continue;
    }
    m.directives.push_back({t.loc, name, std::string(1, arg[0])});
    // The rest: ",Q-,I+" -> more switches.
    std::size_t i = 1;
    while (i < arg.size()) {
      std::size_t comma = arg.find(',', i);
      if (comma == std::string::npos)
        break;
      std::size_t s = comma + 1;
      while (s < arg.size() && arg[s] == ' ')
        ++s;
      if (s + 1 < arg.size() + 1 && s < arg.size()) {
        char letter = arg[s];
        if (letter >= 'a' && letter <= 'z')
          letter = static_cast<char>(letter - 'a' + 'A');
        std::string value = s + 1 < arg.size() ? std::string(1, arg[s + 1]) : std::string();
        m.directives.push_back({t.loc, std::string(1, letter), value});
      }
      i = s + 1;
    }
  }
}

} // namespace roopc::parse
