// Tests of the lexer: keywords in any case, identifiers, every operator, numbers, string
// constants with '' and #codes, comments and directives as trivia, and lexical errors with
// their positions.
#include "lex/lex.hpp"

#include <gtest/gtest.h>

namespace roopc::lex {
namespace {

struct Lexed {
  SourceManager sm;
  diag::DiagnosticEngine de;
  FileId file;
  TokenizedBuffer tb;
  explicit Lexed(std::string text)
      : file(sm.AddBuffer("t.pas", std::move(text))), tb(Lex(sm, file, de)) {}

  std::vector<TokenKind> Kinds() const {
    std::vector<TokenKind> out;
    for (const Token &t : tb.tokens())
      out.push_back(t.kind);
    return out;
  }
  const Token &operator[](std::size_t i) const { return tb.tokens()[i]; }
  std::string Errors() const {
    std::string out;
    for (const auto &d : de.diagnostics()) {
      LineCol lc = sm.GetLineCol(d.loc);
      out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": " + d.message + "\n";
    }
    return out;
  }
};

using K = TokenKind;

TEST(Lexer, EmptyInputIsJustEndOfFile) {
  Lexed l("");
  EXPECT_EQ(l.Kinds(), std::vector<K>{K::EndOfFile});
  EXPECT_FALSE(l.de.HasErrors());
}

TEST(Lexer, KeywordsInAnyCase) {
  Lexed l("BEGIN End pRoCeDuRe object Constructor DESTRUCTOR inherited asm inline");
  EXPECT_EQ(l.Kinds(),
            (std::vector<K>{K::KwBegin, K::KwEnd, K::KwProcedure, K::KwObject, K::KwConstructor,
                            K::KwDestructor, K::KwInherited, K::KwAsm, K::KwInline, K::EndOfFile}));
}

TEST(Lexer, EveryReservedWord) {
  const char *words[] = {"and",     "asm",         "array",      "begin",     "case",
                         "const",   "constructor", "destructor", "div",       "do",
                         "downto",  "else",        "end",        "exports",   "file",
                         "for",     "function",    "goto",       "if",        "implementation",
                         "in",      "inherited",   "inline",     "interface", "label",
                         "library", "mod",         "nil",        "not",       "object",
                         "of",      "or",          "packed",     "procedure", "program",
                         "record",  "repeat",      "set",        "shl",       "shr",
                         "string",  "then",        "to",         "type",      "unit",
                         "until",   "uses",        "var",        "while",     "with",
                         "xor"};
  for (const char *w : words) {
    EXPECT_TRUE(IsKeyword(KeywordKind(w))) << w;
    EXPECT_EQ(Describe(KeywordKind(w)), std::string("'") + w + "'");
  }
}

TEST(Lexer, DirectivesAreIdentifiers) {
  Lexed l("virtual forward external private absolute interrupt far near assembler");
  for (std::size_t i = 0; i + 1 < l.tb.tokens().size(); ++i)
    EXPECT_EQ(l[i].kind, K::Identifier) << i;
}

TEST(Lexer, IdentifiersKeepSpelling) {
  Lexed l("MyVar _x a1_b2");
  EXPECT_EQ(l.tb.Spelling(l[0]), "MyVar");
  EXPECT_EQ(l.tb.Spelling(l[1]), "_x");
  EXPECT_EQ(l.tb.Spelling(l[2]), "a1_b2");
}

TEST(Lexer, AllOperators) {
  Lexed l("+ - * / = <> < <= > >= := : ; , . .. ( ) [ ] (. .) ^ @");
  EXPECT_EQ(l.Kinds(),
            (std::vector<K>{K::Plus,     K::Minus,    K::Star,      K::Slash,    K::Equal,
                            K::NotEqual, K::Less,     K::LessEqual, K::Greater,  K::GreaterEqual,
                            K::Assign,   K::Colon,    K::Semicolon, K::Comma,    K::Dot,
                            K::DotDot,   K::LParen,   K::RParen,    K::LBracket, K::RBracket,
                            K::LBracket, K::RBracket, K::Caret,     K::At,       K::EndOfFile}));
}

TEST(Lexer, OperatorsWithoutSpaces) {
  Lexed l("a:=b<>c;x[1..2]^.y");
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::Identifier, K::Assign, K::Identifier, K::NotEqual,
                                       K::Identifier, K::Semicolon, K::Identifier, K::LBracket,
                                       K::IntLiteral, K::DotDot, K::IntLiteral, K::RBracket,
                                       K::Caret, K::Dot, K::Identifier, K::EndOfFile}));
}

TEST(Lexer, Integers) {
  Lexed l("0 42 32767 2147483647 $FF $ffff $7FFFFFFF");
  EXPECT_EQ(l.tb.IntValue(l[0]), 0u);
  EXPECT_EQ(l.tb.IntValue(l[1]), 42u);
  EXPECT_EQ(l.tb.IntValue(l[2]), 32767u);
  EXPECT_EQ(l.tb.IntValue(l[3]), 2147483647u);
  EXPECT_EQ(l.tb.IntValue(l[4]), 255u);
  EXPECT_EQ(l.tb.IntValue(l[5]), 65535u);
  EXPECT_EQ(l.tb.IntValue(l[6]), 0x7FFFFFFFu);
  EXPECT_FALSE(l.de.HasErrors());
}

TEST(Lexer, Reals) {
  Lexed l("1.5 1e10 2.5E-3 3.0e+2 0.1");
  for (int i = 0; i < 5; ++i)
    EXPECT_EQ(l[i].kind, K::RealLiteral);
  EXPECT_DOUBLE_EQ(l.tb.RealValue(l[0]), 1.5);
  EXPECT_DOUBLE_EQ(l.tb.RealValue(l[1]), 1e10);
  EXPECT_DOUBLE_EQ(l.tb.RealValue(l[2]), 2.5e-3);
  EXPECT_DOUBLE_EQ(l.tb.RealValue(l[3]), 300.0);
  EXPECT_EQ(l.tb.Spelling(l[2]), "2.5E-3");
}

TEST(Lexer, RangeIsNotAReal) {
  Lexed l("1..10");
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::IntLiteral, K::DotDot, K::IntLiteral, K::EndOfFile}));
}

TEST(Lexer, StringsWithQuotesAndCodes) {
  Lexed l("'abc' 'it''s' '' #13 #$0D 'a'#13#10'b' #65#66 ''''");
  EXPECT_EQ(l.tb.StringValue(l[0]), "abc");
  EXPECT_EQ(l.tb.StringValue(l[1]), "it's");
  EXPECT_EQ(l.tb.StringValue(l[2]), "");
  EXPECT_EQ(l.tb.StringValue(l[3]), "\r");
  EXPECT_EQ(l.tb.StringValue(l[4]), "\r");
  EXPECT_EQ(l.tb.StringValue(l[5]), "a\r\nb");
  EXPECT_EQ(l.tb.StringValue(l[6]), "AB");
  EXPECT_EQ(l.tb.StringValue(l[7]), "'");
  EXPECT_EQ(l[8].kind, K::EndOfFile);
  EXPECT_FALSE(l.de.HasErrors());
}

TEST(Lexer, StringKeepsCp437Bytes) {
  Lexed l("'\x82t\xE9'");
  EXPECT_EQ(l.tb.StringValue(l[0]), "\x82t\xE9");
}

TEST(Lexer, CaretIsAlwaysAToken) {
  Lexed l("^M p^");
  EXPECT_EQ(l.Kinds(),
            (std::vector<K>{K::Caret, K::Identifier, K::Identifier, K::Caret, K::EndOfFile}));
}

TEST(Lexer, CommentsAreTriviaOfTheNextToken) {
  Lexed l("{ one } x (* two *) { three } y {end}");
  ASSERT_EQ(l.tb.tokens().size(), 3u);
  EXPECT_EQ(l[0].trivia_end - l[0].trivia_begin, 1u);
  EXPECT_EQ(l.tb.trivia()[l[0].trivia_begin].text, " one ");
  EXPECT_EQ(l[1].trivia_end - l[1].trivia_begin, 2u);
  EXPECT_EQ(l.tb.trivia()[l[1].trivia_begin].style, Trivia::Style::ParenStar);
  EXPECT_EQ(l.tb.trivia()[l[1].trivia_begin].text, " two ");
  EXPECT_EQ(l[2].kind, K::EndOfFile);
  EXPECT_EQ(l.tb.trivia()[l[2].trivia_begin].text, "end");
}

TEST(Lexer, CommentsDoNotNestOrCrossStyles) {
  Lexed l("{ (* } x (* { *) y");
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::Identifier, K::Identifier, K::EndOfFile}));
  EXPECT_FALSE(l.de.HasErrors());
}

TEST(Lexer, Directives) {
  Lexed l("{$R+} (*$I-*) {$I myfile.inc} {$define Debug} x");
  const auto &tv = l.tb.trivia();
  ASSERT_EQ(tv.size(), 4u);
  EXPECT_EQ(tv[0].kind, Trivia::Kind::Directive);
  EXPECT_EQ(tv[0].directive_name, "R");
  EXPECT_EQ(tv[0].directive_argument, "+");
  EXPECT_EQ(tv[1].directive_name, "I");
  EXPECT_EQ(tv[1].directive_argument, "-");
  EXPECT_EQ(tv[2].directive_argument, "myfile.inc");
  EXPECT_EQ(tv[3].directive_name, "DEFINE");
  EXPECT_EQ(tv[3].directive_argument, "Debug");
}

TEST(Lexer, CommentsKnowWhetherTheyShareTheLineOfThePreviousToken) {
  Lexed l("{ top }\nx := 1; { trailing } { also }\n{ own line }\ny");
  const auto &tv = l.tb.trivia();
  ASSERT_EQ(tv.size(), 4u);
  EXPECT_FALSE(tv[0].same_line);
  EXPECT_TRUE(tv[1].same_line);
  EXPECT_TRUE(tv[2].same_line);
  EXPECT_FALSE(tv[3].same_line);
}

TEST(Lexer, CommentWithDollarLaterIsAComment) {
  Lexed l("{ $R+ } x");
  EXPECT_EQ(l.tb.trivia()[0].kind, Trivia::Kind::Comment);
}

TEST(Lexer, Locations) {
  Lexed l("program p;\r\n  x := 1;");
  EXPECT_EQ(l[3].loc.offset, 14u); // x
  LineCol lc = l.sm.GetLineCol(l[3].loc);
  EXPECT_EQ(lc.line, 2u);
  EXPECT_EQ(lc.column, 3u);
  EXPECT_EQ(l[4].length, 2u); // :=
}

TEST(Lexer, SpaceBefore) {
  Lexed l("a b{c}d(e");
  EXPECT_TRUE(l[1].space_before);
  EXPECT_TRUE(l[2].space_before);
  EXPECT_FALSE(l[3].space_before);
}

TEST(LexerErrors, UnterminatedString) {
  Lexed l("x := 'abc\ny := 1;");
  EXPECT_EQ(l.Errors(), "1:6: unterminated string literal\n");
  // The next line lexes normally.
  EXPECT_EQ(l.tb.Spelling(l[3]), "y");
}

TEST(LexerErrors, UnterminatedComments) {
  EXPECT_EQ(Lexed("x { abc").Errors(), "1:3: unterminated comment\n");
  EXPECT_EQ(Lexed("\n(* abc *").Errors(), "2:1: unterminated comment\n");
  EXPECT_EQ(Lexed("{$R+").Errors(), "1:1: unterminated comment\n");
}

TEST(LexerErrors, BadCharacterCodes) {
  EXPECT_EQ(Lexed("#256").Errors(), "1:1: character code 256 is out of range (0..255)\n");
  EXPECT_EQ(Lexed("'a'#").Errors(), "1:4: '#' must be followed by a character code\n");
  EXPECT_EQ(Lexed("#$").Errors(), "1:1: '#' must be followed by a character code\n");
}

TEST(LexerErrors, BadNumbers) {
  EXPECT_EQ(Lexed("x := $;").Errors(), "1:6: '$' must be followed by hexadecimal digits\n");
  EXPECT_EQ(Lexed("$123456789").Errors(), "1:1: integer constant $123456789 is out of range\n");
  EXPECT_EQ(Lexed("99999999999999999999999").Errors(),
            "1:1: integer constant 99999999999999999999999 is out of range\n");
  EXPECT_EQ(Lexed("1.5e+").Errors(), "1:4: real constant has an exponent without digits\n");
}

TEST(LexerErrors, InvalidCharactersReportedOncePerRun) {
  Lexed l("a ? b !!! c \x7F \x9A");
  EXPECT_EQ(l.Errors(), "1:3: invalid character '?' in the source\n"
                        "1:7: invalid character '!' in the source\n"
                        "1:13: invalid character #127 in the source\n");
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::Identifier, K::Identifier, K::Identifier, K::EndOfFile}));
}

// Turbo Pascal's scanner took every byte below #32 for a blank: tabs and form feeds, and the
// #0, #1 and #31 bytes old editors and file transfers left behind.
TEST(Lexer, ControlBytesAreBlanks) {
  const char text[] = "i\0j\tk\fl\x01m\x1Fn\x0Bo";
  Lexed l(std::string(text, sizeof text - 1)); // (the #0 inside: not a C string)
  EXPECT_EQ(l.Errors(), "");
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::Identifier, K::Identifier, K::Identifier, K::Identifier,
                                       K::Identifier, K::Identifier, K::Identifier, K::EndOfFile}));
  EXPECT_EQ(l.tb.Spelling(l[6]), "o");
  EXPECT_TRUE(l[1].space_before);
}

TEST(Lexer, ControlBytesInsideAStringStay) {
  Lexed l(std::string("s := 'a\tb\x01" "c'"));
  EXPECT_EQ(l.Errors(), "");
  EXPECT_EQ(l.tb.StringValue(l[2]), std::string("a\tb\x01" "c"));
}

TEST(LexerErrors, StrayClosingBrace) {
  EXPECT_EQ(Lexed("x } y").Errors(), "1:3: invalid character '}' in the source\n");
}

TEST(LexerErrors, CtrlZEndsInput) {
  Lexed l(std::string("a \x1A b", 5));
  EXPECT_EQ(l.Kinds(), (std::vector<K>{K::Identifier, K::EndOfFile}));
}

} // namespace
} // namespace roopc::lex
