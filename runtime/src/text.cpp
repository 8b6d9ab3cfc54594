// Write and Read on text and typed files, and the standard files Input and Output.
//
// Error handling follows TP's InOutRes: an operation that fails records its error code;
// while a code is pending, I/O operations do nothing; under {$I+} (IOArg::check) the code is
// raised as a run-time error at the caller's line, under {$I-} it waits for IOResult.
// Writeln writes a bare LF.
#include "dosmachine/machine.hpp"
#include "fileio.hpp"
#include "input_wait.hpp"
#include "realfmt.hpp"
#include "state.hpp"

#include <roopl/rt/strings.hpp>
#include <roopl/rt/text.hpp>

#include <cstdio>
#include <string>

namespace pas {

Text Input(FileRec::Std::In);
Text Output(FileRec::Std::Out);

namespace detail {

namespace {

/// Skips blanks and line ends, then collects a number's characters (up to a blank, a line
/// end or the end of the file).
std::string read_token(FileRec &f) {
  while (blank(peek(f)))
    next(f);
  std::string tok;
  for (int c = peek(f); c != EOF && !blank(c); c = peek(f))
    tok.push_back(static_cast<char>(next(f)));
  return tok;
}

/// A read of the standard input at its end: counted, so that a program that keeps asking an
/// input that cannot deliver is stopped (dosmachine/keyboard.cpp).
void note_read(IOArg &f) {
  if (f.f.std_ == FileRec::Std::In && !f.f.fp_ && peek(f.f) == EOF)
    pc::keyboard::read_at_end(f.loc);
}

/// Left padding: `width - len` blanks when the width is larger than the text.
void write_padding(IOArg &f, long long width, long long len) {
  if (width <= len)
    return;
  long long n = width - len;
  static const char blanks[] = "                                ";
  while (n > 0 && in_out_res() == 0) {
    std::size_t k = n > 32 ? 32 : static_cast<std::size_t>(n);
    write_raw(f, blanks, k);
    n -= static_cast<long long>(k);
  }
}

} // namespace

void flush_all_output() {
  std::fflush(nullptr);
}

bool begin_io(IOArg &a, bool out) {
  if (in_out_res() != 0)
    return false;
  FileRec &f = a.f;
  if (f.mode() == FileRec::Mode::Closed) {
    fail(FileNotOpen);
    return false;
  }
  if (f.kind_ == FileRec::Kind::Text) {
    if (out && f.mode() != FileRec::Mode::Output) {
      fail(NotOpenForOutput);
      return false;
    }
    if (!out && f.mode() != FileRec::Mode::Input) {
      fail(NotOpenForInput);
      return false;
    }
    if (!out && f.std_ == FileRec::Std::In) {
      std::fflush(stdout); // a prompt written before Readln shows, as on TP's console
      notify_input_wait(); // Graph saves or shows the picture the user looks at
    }
  }
  return true;
}

void end_io(IOArg &a) {
  int code = in_out_res();
  if (a.check && code != 0) {
    in_out_res() = 0;
    RunError(code, a.loc);
  }
}

void put_chars(IOArg &f, StrArg s, long long width) {
  write_padding(f, width, s.size());
  char buf[256]; // a char array may hold more than a string's 255 characters
  for (int done = 0; done < s.size();) {
    int n = s.size() - done < 256 ? s.size() - done : 256;
    for (int i = 0; i < n; ++i)
      buf[i] = static_cast<char>(s[done + i]);
    write_raw(f, buf, static_cast<std::size_t>(n));
    done += n;
  }
}

void put_int(IOArg &f, long long v, long long width) {
  std::string s = std::to_string(v);
  write_padding(f, width, static_cast<long long>(s.size()));
  write_raw(f, s.data(), s.size());
}

void put_real(IOArg &f, double v, long long width, long long decimals) {
  std::string s = format_real48(v, width, decimals);
  write_raw(f, s.data(), s.size());
}

void put_ext(IOArg &f, long double v, long long width, long long decimals) {
  std::string s = format_real87(v, width, decimals);
  write_raw(f, s.data(), s.size());
}

void put_eol(IOArg &f) { write_raw(f, "\n", 1); }

void put_bytes(IOArg &a, const void *p, std::size_t n) {
  FileRec &f = a.f;
  if (f.mode() == FileRec::Mode::Input) {
    fail(NotOpenForOutput);
    return;
  }
  switch_direction(f, 2);
  check_component(f, n);
  if (std::fwrite(p, 1, n, stream(f)) != n)
    fail(DiskWriteError);
}

void bad_text_argument(IOArg &f) {
  fail(f.f.mode() == FileRec::Mode::Input ? NotOpenForOutput : NotOpenForInput);
}

Char get_char(IOArg &f) {
  if (in_out_res() != 0)
    return 0;
  note_read(f);
  int c = next(f.f);
  return c == EOF ? static_cast<Char>(CtrlZ) : static_cast<Char>(c);
}

long long get_int(IOArg &f) {
  if (in_out_res() != 0)
    return 0;
  note_read(f);
  std::string tok = read_token(f.f);
  if (tok.empty())
    return 0; // at the end of the file TP reads 0 without an error
  long long v = 0;
  integer code = val_int(StrArg(reinterpret_cast<const Char *>(tok.data()),
                                static_cast<int>(tok.size())),
                         v, -(1ll << 31), (1ll << 31) - 1);
  if (code != 0) {
    fail(InvalidNumericFormat);
    return 0;
  }
  return v;
}

long double get_real(IOArg &f) {
  if (in_out_res() != 0)
    return 0;
  note_read(f);
  std::string tok = read_token(f.f);
  if (tok.empty())
    return 0;
  long double v = 0;
  integer code = val_real(StrArg(reinterpret_cast<const Char *>(tok.data()),
                                 static_cast<int>(tok.size())),
                          v);
  if (code != 0) {
    fail(InvalidNumericFormat);
    return 0;
  }
  return v;
}

int get_str(IOArg &f, Char *dst, int max) {
  if (in_out_res() != 0)
    return 0;
  int n = 0;
  for (int c = peek(f.f); n < max && c != EOF && c != '\r' && c != '\n'; c = peek(f.f))
    dst[n++] = static_cast<Char>(next(f.f));
  return n;
}

void get_eol(IOArg &f) {
  if (in_out_res() != 0)
    return;
  note_read(f);
  for (int c = next(f.f); c != EOF && c != '\n'; c = next(f.f)) {
  }
}

void get_bytes(IOArg &a, void *p, std::size_t n) {
  FileRec &f = a.f;
  if (f.mode() == FileRec::Mode::Output) {
    fail(NotOpenForInput);
    return;
  }
  switch_direction(f, 1);
  check_component(f, n);
  if (std::fread(p, 1, n, stream(f)) != n)
    fail(DiskReadError);
}

} // namespace detail

} // namespace pas
