// The hand-written Turbo Pascal lexer. One pass over the file's bytes:
// - blanks, line breaks and every other ASCII control byte (tab, form feed, #0, ...) separate
//   tokens, as in Turbo Pascal, whose scanner took any byte below #32 for a blank (a Ctrl-Z
//   never gets here: the SourceManager ends the text at it);
// - { } and (* *) comments do not nest and do not close each other; a comment starting with
//   '$' is a compiler directive; both become trivia of the next token;
// - identifiers are letters, digits and '_' (spelling kept, keywords matched in any case);
// - numbers: decimal, $hex, reals with a fraction and/or exponent ("1..2" is a range);
// - a string constant is a run of adjacent pieces 'quoted' (with '' for a quote), #65 and #$41
//   decoded into one byte string;
// - '^' is always the Caret token: whether ^M is a control character or a pointer is a
//   question of grammar position the parser answers;
// - (. and .) are the same tokens as [ and ].
// Errors are reported and lexing goes on, so the buffer always ends with EndOfFile.
// The Lexer works on demand (TokenStream): the preprocessor pulls one token at a time and stops
// at the source's final `end.`, so nothing after it is ever lexed.
#include "lex/lex.hpp"

#include <charconv>

namespace roopc::lex {
namespace {

using diag::DiagId;

bool IsIdentStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool IsDigit(char c) { return c >= '0' && c <= '9'; }
bool IsIdentChar(char c) { return IsIdentStart(c) || IsDigit(c); }
bool IsHexDigit(char c) { return IsDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }
int HexValue(char c) {
  if (IsDigit(c))
    return c - '0';
  return (c | 0x20) - 'a' + 10;
}

std::string CharName(char c) {
  auto b = static_cast<unsigned char>(c);
  if (b > 32 && b < 127)
    return std::string("'") + c + "'";
  return "#" + std::to_string(b);
}

std::string Trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && static_cast<unsigned char>(s[b]) <= 32)
    ++b;
  while (e > b && static_cast<unsigned char>(s[e - 1]) <= 32)
    --e;
  return std::string(s.substr(b, e - b));
}

} // namespace

class Lexer {
public:
  Lexer(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
        TokenizedBuffer &out)
      : file_(file), text_(sources.Text(file)), diags_(diags), out_(out) {}

  void Run(bool append_eof);
  // Lexes the trivia before the next token and that token into the buffer; false at the end
  // of the file, where the trivia left wait for AddEndOfFile.
  bool Step();
  void AddEndOfFile();

private:
  SourceLoc Loc(std::size_t offset) const { return {file_, static_cast<std::uint32_t>(offset)}; }
  char At(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
  bool AtEnd() const { return pos_ >= text_.size(); }

  void SkipTrivia();
  void LexComment(std::size_t start, std::size_t content_begin, std::string_view closer,
                  Trivia::Style style);
  void LexToken();
  void LexNumber(Token &tok);
  void LexHex(Token &tok);
  void LexString(Token &tok);
  void Emit(Token tok, std::size_t end);

  FileId file_;
  std::string_view text_;
  diag::DiagnosticEngine &diags_;
  TokenizedBuffer &out_;
  std::size_t pos_ = 0;
  std::uint32_t trivia_begin_ = 0;
  bool space_before_ = false;
  bool line_break_since_token_ = true; // no token yet counts as a line break
  bool in_invalid_run_ = false;
};

void Lexer::Run(bool append_eof) {
  // Room for the most tokens the text can hold (one a byte): the buffer never moves. In the
  // parser's arena that is address space only; the pages it does not fill are never touched.
  out_.ReserveTokens(out_.tokens().size() + text_.size() + 2);
  while (Step()) {
  }
  if (append_eof)
    AddEndOfFile();
}

bool Lexer::Step() {
  while (true) {
    trivia_begin_ = static_cast<std::uint32_t>(out_.trivia().size());
    space_before_ = pos_ == 0;
    SkipTrivia();
    if (AtEnd())
      return false;
    const std::size_t before = out_.tokens().size();
    LexToken();
    if (out_.tokens().size() != before)
      return true;
    // a stray byte was reported and skipped: lex on
  }
}

void Lexer::AddEndOfFile() {
  Token eof;
  eof.kind = TokenKind::EndOfFile;
  eof.loc = Loc(text_.size());
  eof.trivia_begin = trivia_begin_;
  eof.trivia_end = static_cast<std::uint32_t>(out_.trivia().size());
  eof.space_before = true;
  out_.AddToken(eof);
}

void Lexer::SkipTrivia() {
  while (!AtEnd()) {
    char c = text_[pos_];
    if (static_cast<unsigned char>(c) <= ' ') {
      if (c == '\n' || c == '\r')
        line_break_since_token_ = true;
      ++pos_;
      space_before_ = true;
    } else if (c == '{') {
      LexComment(pos_, pos_ + 1, "}", Trivia::Style::Brace);
    } else if (c == '(' && At(pos_ + 1) == '*') {
      LexComment(pos_, pos_ + 2, "*)", Trivia::Style::ParenStar);
    } else {
      return;
    }
  }
}

void Lexer::LexComment(std::size_t start, std::size_t content_begin, std::string_view closer,
                       Trivia::Style style) {
  std::size_t close = text_.find(closer, content_begin);
  std::size_t content_end = close;
  if (close == std::string_view::npos) {
    diags_.Report(Loc(start), DiagId::unterminated_comment);
    content_end = text_.size();
    pos_ = text_.size();
  } else {
    pos_ = close + closer.size();
  }
  Trivia t;
  t.style = style;
  t.loc = Loc(start);
  t.same_line = !line_break_since_token_;
  t.length = static_cast<std::uint32_t>(pos_ - start);
  t.text = std::string(text_.substr(content_begin, content_end - content_begin));
  if (!t.text.empty() && t.text[0] == '$') {
    t.kind = Trivia::Kind::Directive;
    std::size_t i = 1;
    while (i < t.text.size() && IsIdentChar(t.text[i]))
      ++i;
    for (std::size_t k = 1; k < i; ++k) {
      char ch = t.text[k];
      t.directive_name += ch >= 'a' && ch <= 'z' ? static_cast<char>(ch - 'a' + 'A') : ch;
    }
    t.directive_argument = Trim(std::string_view(t.text).substr(i));
  }
  if (t.text.find_first_of("\r\n") != std::string::npos)
    line_break_since_token_ = true; // a comment after a multi-line one is on its own line
  out_.AddTrivia(std::move(t));
  space_before_ = true;
}

void Lexer::Emit(Token tok, std::size_t end) {
  tok.length = static_cast<std::uint32_t>(end - tok.loc.offset);
  tok.trivia_begin = trivia_begin_;
  tok.trivia_end = static_cast<std::uint32_t>(out_.trivia().size());
  tok.space_before = space_before_;
  out_.AddToken(tok);
  line_break_since_token_ = false;
  pos_ = end;
}

void Lexer::LexToken() {
  std::size_t start = pos_;
  char c = text_[pos_];
  Token tok;
  tok.loc = Loc(start);

  if (IsIdentStart(c)) {
    in_invalid_run_ = false;
    std::size_t end = start + 1;
    while (end < text_.size() && IsIdentChar(text_[end]))
      ++end;
    tok.kind = KeywordKind(text_.substr(start, end - start));
    Emit(tok, end);
    return;
  }
  if (IsDigit(c)) {
    in_invalid_run_ = false;
    LexNumber(tok);
    return;
  }
  if (c == '$') {
    in_invalid_run_ = false;
    LexHex(tok);
    return;
  }
  if (c == '\'' || c == '#') {
    in_invalid_run_ = false;
    LexString(tok);
    return;
  }

  std::size_t len = 1;
  char n = At(pos_ + 1);
  switch (c) {
  case '+':
    tok.kind = TokenKind::Plus;
    break;
  case '-':
    tok.kind = TokenKind::Minus;
    break;
  case '*':
    tok.kind = TokenKind::Star;
    break;
  case '/':
    tok.kind = TokenKind::Slash;
    break;
  case '=':
    tok.kind = TokenKind::Equal;
    break;
  case ';':
    tok.kind = TokenKind::Semicolon;
    break;
  case ',':
    tok.kind = TokenKind::Comma;
    break;
  case ')':
    tok.kind = TokenKind::RParen;
    break;
  case '[':
    tok.kind = TokenKind::LBracket;
    break;
  case ']':
    tok.kind = TokenKind::RBracket;
    break;
  case '^':
    tok.kind = TokenKind::Caret;
    break;
  case '@':
    tok.kind = TokenKind::At;
    break;
  case '<':
    if (n == '=') {
      tok.kind = TokenKind::LessEqual;
      len = 2;
    } else if (n == '>') {
      tok.kind = TokenKind::NotEqual;
      len = 2;
    } else {
      tok.kind = TokenKind::Less;
    }
    break;
  case '>':
    tok.kind = n == '=' ? TokenKind::GreaterEqual : TokenKind::Greater;
    len = n == '=' ? 2 : 1;
    break;
  case ':':
    tok.kind = n == '=' ? TokenKind::Assign : TokenKind::Colon;
    len = n == '=' ? 2 : 1;
    break;
  case '.':
    if (n == '.') {
      tok.kind = TokenKind::DotDot;
      len = 2;
    } else if (n == ')') {
      tok.kind = TokenKind::RBracket;
      len = 2;
    } else {
      tok.kind = TokenKind::Dot;
    }
    break;
  case '(':
    tok.kind = n == '.' ? TokenKind::LBracket : TokenKind::LParen;
    len = n == '.' ? 2 : 1;
    break;
  default:
    // A stray byte: report the first of a run once, then skip it (not a token).
    if (!in_invalid_run_)
      diags_.Report(Loc(start), DiagId::invalid_character, CharName(c));
    in_invalid_run_ = true;
    ++pos_;
    space_before_ = true;
    return;
  }
  in_invalid_run_ = false;
  Emit(tok, start + len);
}

void Lexer::LexNumber(Token &tok) {
  std::size_t start = pos_;
  std::size_t end = start;
  while (end < text_.size() && IsDigit(text_[end]))
    ++end;
  bool is_real = false;
  if (At(end) == '.' && IsDigit(At(end + 1))) {
    is_real = true;
    end += 1;
    while (end < text_.size() && IsDigit(text_[end]))
      ++end;
  }
  if (At(end) == 'e' || At(end) == 'E') {
    std::size_t e = end + 1;
    if (At(e) == '+' || At(e) == '-')
      ++e;
    if (IsDigit(At(e))) {
      is_real = true;
      while (e < text_.size() && IsDigit(text_[e]))
        ++e;
      end = e;
    } else if (is_real || At(end + 1) == '+' || At(end + 1) == '-') {
      diags_.Report(Loc(end), DiagId::exponent_missing_digits);
      end = e;
      is_real = true;
    }
  }
  std::string_view spelling = text_.substr(start, end - start);
  if (is_real) {
    double v = 0;
    std::string clean(spelling);
    // "1e" / "1e+" after an error: parse what is there.
    while (!clean.empty() && !IsDigit(clean.back()))
      clean.pop_back();
    std::from_chars(clean.data(), clean.data() + clean.size(), v);
    tok.kind = TokenKind::RealLiteral;
    tok.value = out_.AddReal(v);
  } else {
    std::uint64_t v = 0;
    auto [ptr, ec] = std::from_chars(spelling.data(), spelling.data() + spelling.size(), v);
    if (ec != std::errc() || ptr != spelling.data() + spelling.size()) {
      diags_.Report(Loc(start), DiagId::integer_too_large, spelling);
      v = 0;
    }
    tok.kind = TokenKind::IntLiteral;
    tok.value = out_.AddInt(v);
  }
  Emit(tok, end);
}

void Lexer::LexHex(Token &tok) {
  std::size_t start = pos_;
  std::size_t end = start + 1;
  std::uint64_t v = 0;
  bool overflow = false;
  while (end < text_.size() && IsHexDigit(text_[end])) {
    v = v * 16 + static_cast<std::uint64_t>(HexValue(text_[end]));
    if (v > 0xFFFFFFFFull)
      overflow = true;
    ++end;
  }
  if (end == start + 1) {
    diags_.Report(Loc(start), DiagId::hex_missing_digits);
  } else if (overflow) {
    diags_.Report(Loc(start), DiagId::integer_too_large, text_.substr(start, end - start));
    v = 0;
  }
  tok.kind = TokenKind::IntLiteral;
  tok.value = out_.AddInt(v);
  Emit(tok, end);
}

void Lexer::LexString(Token &tok) {
  std::size_t p = pos_;
  std::string value;
  while (p < text_.size()) {
    char c = text_[p];
    if (c == '\'') {
      std::size_t q = p + 1;
      bool closed = false;
      while (q < text_.size()) {
        char d = text_[q];
        if (d == '\'') {
          if (At(q + 1) == '\'') {
            value += '\'';
            q += 2;
            continue;
          }
          closed = true;
          ++q;
          break;
        }
        if (d == '\r' || d == '\n')
          break;
        value += d;
        ++q;
      }
      if (!closed) {
        diags_.Report(Loc(p), DiagId::unterminated_string);
        p = q;
        break;
      }
      p = q;
    } else if (c == '#') {
      std::size_t q = p + 1;
      std::uint64_t code = 0;
      bool any = false;
      if (At(q) == '$') {
        ++q;
        while (q < text_.size() && IsHexDigit(text_[q])) {
          code = std::min<std::uint64_t>(code * 16 + static_cast<std::uint64_t>(HexValue(text_[q])),
                                         1u << 20);
          any = true;
          ++q;
        }
      } else {
        while (q < text_.size() && IsDigit(text_[q])) {
          code = std::min<std::uint64_t>(code * 10 + static_cast<std::uint64_t>(text_[q] - '0'),
                                         1u << 20);
          any = true;
          ++q;
        }
      }
      if (!any) {
        diags_.Report(Loc(p), DiagId::char_code_missing_digits);
      } else if (code > 255) {
        diags_.Report(Loc(p), DiagId::char_code_out_of_range,
                      std::string(text_.substr(p + 1, q - p - 1)));
      } else {
        value += static_cast<char>(code);
      }
      p = q;
    } else {
      break;
    }
  }
  tok.kind = TokenKind::StringLiteral;
  tok.value = out_.AddString(std::move(value));
  Emit(tok, p);
}

TokenStream::TokenStream(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
                         std::pmr::memory_resource *memory)
    : buffer_(sources, memory), lexer_(std::make_unique<Lexer>(sources, file, diags, buffer_)) {
  // room for the most tokens the text can hold (one a byte): the buffer never moves
  buffer_.ReserveTokens(sources.Text(file).size() + 2);
}

TokenStream::~TokenStream() = default;

const Token &TokenStream::Next() {
  if (!done_ && !lexer_->Step()) {
    lexer_->AddEndOfFile();
    done_ = true;
  }
  return buffer_.tokens().back();
}

void LexInto(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
             TokenizedBuffer &out, bool append_eof) {
  Lexer lexer(sources, file, diags, out);
  lexer.Run(append_eof);
}

TokenizedBuffer Lex(const SourceManager &sources, FileId file, diag::DiagnosticEngine &diags,
                    std::pmr::memory_resource *memory) {
  TokenizedBuffer out(sources, memory);
  LexInto(sources, file, diags, out, true);
  return out;
}

} // namespace roopc::lex
