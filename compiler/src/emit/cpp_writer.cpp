// Implementation of CppWriter and the literal/name helpers of the emitter.
#include "emit/cpp_writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <string>

#include "source/arena.hpp"
#include "source/word_table.hpp"

namespace roopc::emit {

CppWriter::CppWriter(std::string fileName, bool lineDirectives)
    : file_(std::move(fileName)), lineDirectives_(lineDirectives) {}

void CppWriter::reserve(std::size_t bytes) {
  out_.reserve(bytes);
  AdviseHugePages(out_.data(), out_.capacity());
}

void CppWriter::newline() {
  out_ += '\n';
  if (mapped_ > 0)
    ++mapped_;
}

void CppWriter::setSourceLine(int line, std::string_view file) {
  const std::string_view name = file.empty() ? std::string_view(file_) : file;
  if (!lineDirectives_ || line <= 0 || (line == mapped_ && name == mappedFile_))
    return;
  if (name != mappedFile_)
    mappedFile_ = name;
  char digits[16];
  const auto [end, ec] = std::to_chars(digits, digits + sizeof digits, line);
  (void)ec; // an int always fits
  out_ += "#line ";
  out_.append(digits, end);
  out_ += " \"";
  if (name.find_first_of("\"\\") == std::string_view::npos) {
    out_ += name; // the usual file name: nothing to escape
  } else {
    for (char c : name) {
      if (c == '"' || c == '\\')
        out_ += '\\';
      out_ += c;
    }
  }
  out_ += "\"\n";
  mapped_ = line;
}

void CppWriter::line(std::string_view text) {
  if (!text.empty())
    out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  out_ += text;
  newline();
}

void CppWriter::raw(std::string_view text) {
  out_ += text;
  newline();
}

void CppWriter::open(std::string_view text) {
  // as line(text + " {"), without a temporary string
  out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  out_ += text;
  out_ += text.empty() ? "{" : " {";
  newline();
  ++depth_;
}

void CppWriter::dedent() {
  if (depth_ > 0)
    --depth_;
}

void CppWriter::close(std::string_view suffix) {
  dedent();
  // as line("}" + suffix), without a temporary string
  out_.append(static_cast<std::size_t>(depth_) * 2, ' ');
  out_ += '}';
  out_ += suffix;
  newline();
}

void CppWriter::blank() {
  out_ += '\n';
  if (mapped_ > 0)
    ++mapped_;
}

void CppWriter::comment(std::string_view text) {
  // Trim blank lines around the text, keep its inner layout.
  std::size_t b = 0, e = text.size();
  while (b < e && std::isspace(static_cast<unsigned char>(text[b])))
    ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(text[e - 1])))
    --e;
  std::string_view body = text.substr(b, e - b);
  std::size_t start = 0;
  while (true) {
    std::size_t nl = body.find('\n', start);
    std::string_view piece =
        body.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    std::string l(piece);
    while (!l.empty() && (l.back() == '\r' || l.back() == ' ' || l.back() == '\t'))
      l.pop_back();
    // a backslash at the end of a // comment would continue it onto the next line
    if (!l.empty() && l.back() == '\\')
      l += ' ';
    line(l.empty() ? "//" : "// " + l);
    if (nl == std::string_view::npos)
      break;
    start = nl + 1;
  }
}

bool CppWriter::trailingComment(std::string_view text) {
  std::string t(text);
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back())))
    t.pop_back();
  std::size_t b = 0;
  while (b < t.size() && std::isspace(static_cast<unsigned char>(t[b])))
    ++b;
  t = t.substr(b);
  if (t.find('\n') != std::string::npos || t.find('\r') != std::string::npos)
    return false;
  if (!t.empty() && t.back() == '\\')
    t += ' ';
  if (out_.size() < 2 || out_.back() != '\n')
    return false;
  const std::size_t start = out_.rfind('\n', out_.size() - 2);
  const std::string_view last(out_.data() + (start == std::string::npos ? 0 : start + 1),
                              out_.size() - 1 - (start == std::string::npos ? 0 : start + 1));
  if (last.empty() || last[0] == '#' || last.find("//") != std::string_view::npos)
    return false;
  out_.insert(out_.size() - 1, t.empty() ? std::string(" //") : " // " + t);
  return true;
}

std::string CppStringLiteral(std::string_view bytes) {
  std::string s = "\"";
  bool lastWasOctal = false;
  for (char ch : bytes) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      s += '\\';
      s += static_cast<char>(c);
    } else if (c >= 32 && c < 127 && c != '?') {
      // a digit right after an octal escape would extend it: split the literal there
      if (lastWasOctal && c >= '0' && c <= '7')
        s += "\" \"";
      s += static_cast<char>(c);
    } else if (c == '?') {
      s += "\\?"; // no trigraphs in any compiler mode
    } else {
      const char oct[] = {'\\', static_cast<char>('0' + (c >> 6)),
                          static_cast<char>('0' + ((c >> 3) & 7)), static_cast<char>('0' + (c & 7)),
                          0};
      s += oct;
      lastWasOctal = true;
      continue;
    }
    lastWasOctal = false;
  }
  s += '"';
  return s;
}

std::string CppCharLiteral(unsigned char c) {
  if (c == '\'' || c == '\\')
    return std::string("'\\") + static_cast<char>(c) + "'";
  if (c >= 32 && c < 127)
    return std::string("'") + static_cast<char>(c) + "'";
  return "pas::Char(" + std::to_string(c) + ")";
}

std::string CppName(std::string_view pascalName) {
  static constexpr std::array<std::string_view, 120> kReserved = {
      "alignas",   "alignof",      "and",        "and_eq",       "asm",
      "auto",      "bitand",       "bitor",      "bool",         "break",
      "case",      "catch",        "char",       "char8_t",      "char16_t",
      "char32_t",  "class",        "compl",      "concept",      "const",
      "consteval", "constexpr",    "constinit",  "const_cast",   "continue",
      "co_await",  "co_return",    "co_yield",   "decltype",     "default",
      "delete",    "do",           "double",     "dynamic_cast", "else",
      "enum",      "explicit",     "export",     "extern",       "false",
      "float",     "for",          "friend",     "goto",         "if",
      "inline",    "int",          "long",       "mutable",      "namespace",
      "new",       "noexcept",     "not",        "not_eq",       "nullptr",
      "operator",  "or",           "or_eq",      "private",      "protected",
      "public",    "register",     "reinterpret_cast", "requires", "return",
      "short",     "signed",       "sizeof",     "static",       "static_assert",
      "static_cast", "struct",     "switch",     "template",     "this",
      "thread_local", "throw",     "true",       "try",          "typedef",
      "typeid",    "typename",     "union",      "unsigned",     "using",
      "virtual",   "void",         "volatile",   "wchar_t",      "while",
      "xor",       "xor_eq",       "main",       "std",          "pas",
      "errno",     "assert",       "NULL",       "EOF",          "stdin",
      "stdout",    "stderr",       "offsetof",   "setjmp",       "va_arg",
      "final",     "override",     "import",     "module",       "int8_t",
      "int16_t",   "int32_t",      "int64_t",    "uint8_t",      "uint16_t",
      "uint32_t",  "size_t",       "unix",       "linux",        "main_program",
  };
  // Called for every name the emitter writes: the list is a hash table built at compile time.
  static constexpr WordTable<kReserved.size()> kTable(kReserved, /*foldCase=*/false);
  const std::string_view name = pascalName;
  bool clash = kTable.Find(name) >= 0;
  if (name.find("__") != std::string_view::npos ||
      (name.size() > 1 && name[0] == '_' && std::isupper(static_cast<unsigned char>(name[1]))))
    clash = true;
  // names the emitter itself generates end in _result or start with pas_: keep them distinct
  if (name.ends_with("_result") || name.ends_with("_for") || name.ends_with("_type"))
    clash = true;
  // `with1`, `with2`, ... name the records of with statements
  if (name.size() > 4 && name.starts_with("with") &&
      std::all_of(name.begin() + 4, name.end(),
                  [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    clash = true;
  std::string result;
  result.reserve(name.size() + 1);
  result.append(name);
  if (clash)
    result += '_';
  return result;
}

} // namespace roopc::emit

namespace roopc::emit {

std::string CppNamespace(std::string_view lowerName) {
  static constexpr std::array<std::string_view, 64> kGlobals = {
      "abort", "abs",    "acos",   "asin",   "atan",    "atan2",  "atof",  "atoi",
      "bsearch", "calloc", "ceil",  "clock",  "close",   "cos",    "cosh",  "div",
      "dup",   "exit",   "exp",    "fabs",   "floor",   "fmod",   "fork",  "free",
      "frexp", "gamma",  "getchar", "index", "kill",    "labs",   "ldexp", "ldiv",
      "link",  "log",    "log10",  "malloc", "memcpy",  "memset", "modf",  "open",
      "pipe",  "pow",    "printf", "putchar", "puts",   "qsort",  "raise", "rand",
      "random", "read",  "realloc", "remove", "rename", "round",  "select", "signal",
      "sin",   "sinh",   "sleep",  "sqrt",   "srand",   "stat",   "system", "time",
  };
  std::string name = CppName(lowerName);
  if (std::find(kGlobals.begin(), kGlobals.end(), lowerName) != kGlobals.end())
    name += '_';
  return name;
}

} // namespace roopc::emit
