// CppWriter: the positional writer of generated C++. It owns indentation, emits `#line`
// directives only where the C++ line would otherwise map to the wrong Pascal line, and turns
// Pascal comments into C++ comments. Output depends only on what is written (reproducible).
#pragma once

#include <string>
#include <string_view>

namespace roopc::emit {

class CppWriter {
public:
  // `fileName` is written into `#line` directives exactly as given (callers pass a relative
  // path); with `lineDirectives` false none are written.
  CppWriter(std::string fileName, bool lineDirectives);

  // Declares that what is written next comes from Pascal line `line` (1-based); writes
  // `#line` if the next C++ line would not already map there. 0 means "no source line".
  // `file`, when given, names the source file the line is in (an include file); otherwise the
  // writer's file.
  void setSourceLine(int line, std::string_view file = {});
  // Writes one line of C++ at the current indentation.
  void line(std::string_view text);
  // Writes `text` followed by " {" and indents.
  void open(std::string_view text);
  // Dedents and writes "}" followed by `suffix` (e.g. ";" for a lambda, " else {").
  void close(std::string_view suffix = "");
  void indent() { ++depth_; }
  void dedent();
  void blank();
  // Writes a Pascal comment's text (without its { } or (* *) delimiters) as a C++ comment.
  void comment(std::string_view text);
  // Appends ` // text` to the last line written (a comment that followed code on its line).
  // Returns false (and writes nothing) when the last line cannot take it.
  bool trailingComment(std::string_view text);
  // Writes a line with no indentation (preprocessor lines such as #include).
  void raw(std::string_view text);

  // Room for `bytes` of output before the text has to grow (in huge pages when it is large).
  void reserve(std::size_t bytes);
  int depth() const { return depth_; }
  const std::string &str() const { return out_; }
  std::string take() { return std::move(out_); }

private:
  void newline();

  std::string file_;
  bool lineDirectives_;
  std::string out_;
  int depth_ = 0;
  // The Pascal line the next C++ line maps to under the last #line, or 0 when unmapped.
  int mapped_ = 0;
  std::string mappedFile_;
};

// A Pascal string's bytes as a C++ string literal (escaping quotes, backslashes, control and
// non-ASCII bytes with octal escapes so the result is plain ASCII).
std::string CppStringLiteral(std::string_view bytes);
// A character as a C++ expression of type pas::Char: 'a', '\'' or pas::Char(200).
std::string CppCharLiteral(unsigned char c);
// A Pascal identifier made safe as a C++ name: C++ keywords, standard names that would clash
// (`main`, `std`, `pas`, ...) and names with `__` get a trailing underscore.
std::string CppName(std::string_view pascalName);
// A program's or unit's (lower-case) name as a namespace at global scope: also steers clear
// of the C library's global functions (a unit named `log` becomes namespace `log_`).
std::string CppNamespace(std::string_view lowerName);

} // namespace roopc::emit
