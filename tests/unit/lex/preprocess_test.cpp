// Tests of the preprocessor: {$I} include files spliced in place (with their comments), search
// beside the including file and in include directories, conditional compilation with
// DEFINE/UNDEF/IFDEF/IFNDEF/IFOPT/ELSE/ENDIF, predefined symbols, and its errors.
#include "lex/lex.hpp"
#include "lex/preprocess.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace roopc::lex {
namespace {

namespace fs = std::filesystem;

class PreprocessTest : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("roopc_pp_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "inc");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void Write(const std::string &name, const std::string &text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
  }

  // Preprocesses `text` as if it were the file main.pas in the test folder; returns the
  // spellings of the tokens, space separated.
  std::string Run(const std::string &text, PreprocessOptions options = {}) {
    Write("main.pas", text);
    auto file = sm_.AddFile((dir_ / "main.pas").string());
    EXPECT_TRUE(file.has_value());
    out_ = std::make_unique<TokenizedBuffer>(Preprocess(*file, sm_, de_, options));
    std::string s;
    for (const Token &t : out_->tokens()) {
      if (t.kind == TokenKind::EndOfFile)
        break;
      if (!s.empty())
        s += ' ';
      s += out_->Spelling(t);
    }
    return s;
  }
  std::string Errors() const {
    std::string out;
    for (const auto &d : de_.diagnostics()) {
      LineCol lc = sm_.GetLineCol(d.loc);
      out += fs::path(sm_.Name(d.loc.file)).filename().string() + ":" + std::to_string(lc.line) +
             ":" + std::to_string(lc.column) + ": " + d.message + "\n";
    }
    return out;
  }

  fs::path dir_;
  SourceManager sm_;
  diag::DiagnosticEngine de_;
  std::unique_ptr<TokenizedBuffer> out_;
};

TEST_F(PreprocessTest, PassesPlainTokensThrough) {
  EXPECT_EQ(Run("a := 'x'#13 + 1.5 { c } ;"), "a := 'x'#13 + 1.5 ;");
  EXPECT_EQ(out_->StringValue(out_->tokens()[2]), "x\r");
  EXPECT_DOUBLE_EQ(out_->RealValue(out_->tokens()[4]), 1.5);
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, IncludesBesideTheFile) {
  Write("defs.inc", "const N = 1; { from include }");
  EXPECT_EQ(Run("a {$I defs.inc} b"), "a const N = 1 ; b");
  EXPECT_EQ(Errors(), "");
  // The included tokens point into the include file, so diagnostics name it.
  EXPECT_EQ(fs::path(sm_.Name(out_->tokens()[1].loc.file)).filename(), "defs.inc");
  // The include's trailing comment stays attached (to the next token, b).
  const Token &b = out_->tokens()[6];
  bool found = false;
  for (std::uint32_t i = b.trivia_begin; i < b.trivia_end; ++i)
    found |= out_->trivia()[i].text == " from include ";
  EXPECT_TRUE(found);
}

TEST_F(PreprocessTest, IncludeSearchesDirectoriesAndDefaultsToPas) {
  Write("inc/lib.pas", "x");
  PreprocessOptions opts;
  opts.include_dirs.push_back((dir_ / "inc").string());
  EXPECT_EQ(Run("{$I lib} y", opts), "x y");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, DosPathsAndUpperCaseNames) {
  Write("inc/part.inc", "z");
  // Backslashes are path separators; the name is also tried all in lower case, as DOS names
  // are case-insensitive.
  EXPECT_EQ(Run("{$I INC\\PART.INC} w"), "z w");
  EXPECT_EQ(Errors(), "");
}

// DOS kept 8 characters of a file name and 3 of its extension, so TP opened
// {$I Definitions.Include} as DEFINITI.INC
TEST_F(PreprocessTest, LongIncludeNamesFindTheirDosFile) {
  Write("definiti.inc", "d");
  EXPECT_EQ(Run("{$I Definitions.Include} e"), "d e");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, MissingInclude) {
  EXPECT_EQ(Run("a\n  {$I nothere.inc} b"), "a b");
  EXPECT_EQ(Errors(), "main.pas:2:3: cannot open include file 'nothere.inc'\n");
}

TEST_F(PreprocessTest, SelfIncludeIsStopped) {
  EXPECT_EQ(Run("a {$I main.pas} b"), "a b");
  EXPECT_NE(Errors().find("nested too deeply"), std::string::npos);
}

TEST_F(PreprocessTest, IncludeSwitchIsNotAnInclude) {
  EXPECT_EQ(Run("{$I-} a {$I+}"), "a");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, Conditionals) {
  EXPECT_EQ(Run("{$DEFINE A} {$IFDEF A} yes {$ELSE} no {$ENDIF} {$IFNDEF A} bad {$ENDIF} end"),
            "yes end");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, UndefAndNesting) {
  EXPECT_EQ(Run("{$DEFINE A}{$UNDEF A}{$IFDEF A} x {$IFDEF B} y {$ELSE} z {$ENDIF} {$ELSE} w "
                "{$ENDIF}"),
            "w");
}

TEST_F(PreprocessTest, InactiveNestedElseStaysInactive) {
  EXPECT_EQ(Run("{$IFDEF NOPE} {$IFDEF ALSO} a {$ELSE} b {$ENDIF} {$ENDIF} c"), "c");
}

TEST_F(PreprocessTest, PredefinedAndCommandLineSymbols) {
  PreprocessOptions opts;
  opts.defines.push_back("debug");
  EXPECT_EQ(Run("{$IFDEF VER70} tp7 {$ENDIF} {$IFDEF DEBUG} dbg {$ENDIF}", opts), "tp7 dbg");
}

TEST_F(PreprocessTest, IfOpt) {
  EXPECT_EQ(Run("{$IFOPT R+} on {$ELSE} off {$ENDIF} {$R+} {$IFOPT R+} on2 {$ENDIF} "
                "{$IFOPT I+} io {$ENDIF}"),
            "off on2 io");
}

TEST_F(PreprocessTest, SwitchListsAreTracked) {
  EXPECT_EQ(Run("{$R+,Q+} {$IFOPT Q+} q {$ENDIF}"), "q");
}

TEST_F(PreprocessTest, ConditionalErrors) {
  Run("{$ELSE}\n{$ENDIF}\n{$IFDEF X}\n a");
  EXPECT_EQ(Errors(), "main.pas:1:1: '{$ELSE}' without a matching '{$IFDEF}'\n"
                      "main.pas:2:1: '{$ENDIF}' without a matching '{$IFDEF}'\n"
                      "main.pas:3:1: '{$IFDEF}' is not closed by '{$ENDIF}'\n");
}

TEST_F(PreprocessTest, UnknownDirectiveWarns) {
  Run("{$FOO bar} x");
  EXPECT_EQ(Errors(), "main.pas:1:1: unknown compiler directive 'FOO' is ignored\n");
  EXPECT_FALSE(de_.HasErrors());
}

TEST_F(PreprocessTest, DirectivesStayAsTrivia) {
  Run("{$R+} x");
  const Token &x = out_->tokens()[0];
  ASSERT_EQ(x.trivia_end - x.trivia_begin, 1u);
  EXPECT_EQ(out_->trivia()[x.trivia_begin].directive_name, "R");
}

// The source ends at the final `end.`, as Turbo Pascal read no further: what follows is not
// lexed, so notes, unterminated quotes and comments and any bytes after it are no errors.
TEST_F(PreprocessTest, NothingAfterTheFinalEndIsLexed) {
  EXPECT_EQ(Run("begin x end.\nNotes: don't { forget\n\x7F\xFF ' (* $"), "begin x end .");
  EXPECT_EQ(Errors(), "");
  EXPECT_EQ(out_->tokens().back().kind, TokenKind::EndOfFile);
  EXPECT_EQ(out_->trivia().size(), 0u); // the comment after `end.` is not read either
}

TEST_F(PreprocessTest, EndAndDotMayBeApart) {
  EXPECT_EQ(Run("end { main } .\n'unterminated"), "end .");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, AnEndDotInAnInactiveBranchDoesNotEndTheSource) {
  EXPECT_EQ(Run("{$IFDEF NOPE} end. {$ELSE} a end. {$ENDIF} 'junk"), "a end .");
  EXPECT_EQ(Errors(), "");
  // the final `end.` inside an active branch: the open conditional is no error either
  EXPECT_EQ(Run("{$IFDEF VER70} b end. {$ELSE} c end. {$ENDIF"), "b end .");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, TheFinalEndInAnIncludeFileEndsTheSource) {
  Write("body.inc", "begin y end.\ntrailing 'notes");
  EXPECT_EQ(Run("program p; {$I body.inc} this ' is never read"), "program p ; begin y end .");
  EXPECT_EQ(Errors(), "");
}

TEST_F(PreprocessTest, EndWithoutDotGoesOn) {
  EXPECT_EQ(Run("end; end else end"), "end ; end else end");
}

} // namespace
} // namespace roopc::lex
