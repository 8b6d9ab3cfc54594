// Files and Write/Read: pas::Text (`text`), pas::File<T> (`file of T`), pas::UntypedFile
// (`file`), the standard files pas::Input and pas::Output, and TP's I/O procedures.
//
// Every I/O routine takes its file as a pas::IOArg, which captures the caller's source line
// (for the run-time error) and whether I/O checking is on: a plain file means {$I+} (an error
// is raised as TP's run-time error), pas::NoIOCheck(f) means {$I-} (the error code is kept
// for IOResult, and I/O does nothing until IOResult is read), exactly as TP's InOutRes works.
// Write formats by the argument's C++ type: integers, bool (TRUE/FALSE), Char and char,
// strings, `real` (double) in TP's 6-byte-real format, `extended`/`single` (long double,
// float) in TP's 8087 format; pas::Fmt(x, w) and pas::Fmt(x, w, d) add widths.
#pragma once

#include "array.hpp"
#include "loc.hpp"
#include "packed.hpp"
#include "string.hpp"
#include "types.hpp"
#include "untyped.hpp"

#include <cstdio>
#include <type_traits>

namespace pas {

/// TP's file modes, the Mode field of FileRec and TextRec (the Dos unit's fmClosed..fmInOut).
inline constexpr word fmClosed = 0xD7B0, fmInput = 0xD7B1, fmOutput = 0xD7B2, fmInOut = 0xD7B3;

/// TP's FileRec (Dos unit): what a typed or untyped file variable shows a program that
/// typecasts it, `FileRec(F).Mode`, `.RecSize`, `.Name`. The runtime keeps the fields true:
/// Mode is the file's state (the runtime reads it back, so a program may set it too), Handle
/// the host descriptor (0 and 1 for the standard files), RecSize the record size (an untyped
/// file's is read back by BlockRead/Seek), Name the assigned name (a name rewritten here is
/// the one the next Reset/Rewrite/Erase/Rename uses).
struct FileRecView {
  word Handle;
  word Mode;
  word RecSize;
  Array<byte, 1, 26> Private;
  Array<byte, 1, 16> UserData;
  Array<Char, 0, 79> Name;
};
/// TP's TextBuf and TextRec (Dos unit): how a text file looks to `TextRec(T)`. BufSize and
/// BufPtr are TP's defaults (128, the record's own Buffer) or what SetTextBuf gave; the data
/// goes through the host's stdio buffers, so BufPos/BufEnd stay 0 and the Func pointers nil
/// (text file device drivers are not supported).
using TextBuf = Array<Char, 0, 127>;
struct TextRecView {
  word Handle;
  word Mode;
  word BufSize;
  word Private;
  word BufPos;
  word BufEnd;
  TextBuf *BufPtr;
  void *OpenFunc;
  void *InOutFunc;
  void *FlushFunc;
  void *CloseFunc;
  Array<byte, 1, 16> UserData;
  Array<Char, 0, 79> Name;
  TextBuf Buffer;
};

/// What every file variable holds: TP's FileRec/TextRec view first (so that the typecasts
/// FileRec(F) and TextRec(T) see it at the variable's address), then what C++ needs.
class FileRec {
public:
  enum class Kind : std::uint8_t { Text, Typed, Untyped };
  enum class Mode : std::uint8_t { Closed, Input, Output, InOut };
  enum class Std : std::uint8_t { None, In, Out };

  union View {
    FileRecView file; // typed and untyped files
    TextRecView text; // text files (Handle and Mode are common to both)
  };

  constexpr explicit FileRec(Kind k, long long recsize = 1, Std s = Std::None)
      : tp_(initial_view(k, s, recsize)), kind_(k), std_(s), recsize_(recsize) {}
  FileRec(const FileRec &) = delete;
  FileRec &operator=(const FileRec &) = delete;

  /// The file's state, read from TP's Mode field: anything but fmInput..fmInOut is closed.
  constexpr Mode mode() const {
    switch (tp_.file.Mode) {
    case fmInput:
      return Mode::Input;
    case fmOutput:
      return Mode::Output;
    case fmInOut:
      return Mode::InOut;
    default:
      return Mode::Closed;
    }
  }
  constexpr void set_mode(Mode m) { tp_.file.Mode = static_cast<word>(fmClosed + static_cast<word>(m)); }
  /// Assign has been called: Mode is one of fmClosed..fmInOut (TP's run-time error 102 else).
  constexpr bool assigned() const { return tp_.file.Mode >= fmClosed && tp_.file.Mode <= fmInOut; }

  View tp_;    // must stay the first member (see above)
  Kind kind_;
  Std std_;
  bool last_cr_ = false;   // the previous character read was a CR (see text.cpp)
  std::uint8_t last_op_ = 0; // typed files: 1 after a read, 2 after a write (stdio needs a
                             // seek between the two)
  long long recsize_;      // a typed file's component size (an untyped file's is RecSize)
  std::FILE *fp_ = nullptr;
  char name_[256] = {}; // the Assign'ed name (TP kept 79 characters; host paths are longer)

private:
  // Zero, as TP's global file variables are before Assign (Mode 0: not assigned), except for
  // Input and Output, which are open from the start (their text view is completed by Init).
  static constexpr View initial_view(Kind k, Std s, long long recsize) {
    View v{};
    if (s != Std::None) {
      v.file.Handle = s == Std::In ? 0 : 1;
      v.file.Mode = s == Std::In ? fmInput : fmOutput;
    }
    if (k != Kind::Text)
      v.file.RecSize = static_cast<word>(recsize);
    return v;
  }
};

struct Text : FileRec {
  constexpr Text() : FileRec(Kind::Text) {}
  constexpr explicit Text(Std s) : FileRec(Kind::Text, 1, s) {}
};
template <class T> struct File : FileRec {
  static_assert(std::is_trivially_copyable_v<T>, "file components are stored byte for byte");
  constexpr File() : FileRec(Kind::Typed, sizeof(T)) {}
};
struct UntypedFile : FileRec {
  constexpr UntypedFile() : FileRec(Kind::Untyped, 128) {}
};

/// The standard text files (TP's System.Input and System.Output).
extern Text Input;
extern Text Output;

/// A file under {$I-}: errors go to IOResult instead of stopping the program.
struct Unchecked {
  FileRec &f;
};
constexpr Unchecked NoIOCheck(FileRec &f) { return Unchecked{f}; }

/// The file argument of every I/O routine (see the top of this file).
struct IOArg {
  FileRec &f;
  Loc loc;
  bool check;
  constexpr IOArg(FileRec &file, Loc l = Loc::current()) : f(file), loc(l), check(true) {}
  constexpr IOArg(Unchecked u, Loc l = Loc::current()) : f(u.f), loc(l), check(false) {}
};

/// `x:w` and `x:w:d` in Write.
template <class T> struct Formatted {
  T value;
  long long width;
  long long decimals;
};
// (a variable's storage type, Packed or Real48, is formatted as its value)
template <class T> constexpr Formatted<ValueType<T>> Fmt(const T &x, long long width) {
  return Formatted<ValueType<T>>{Value(x), width, detail::NoDecimals};
}
template <class T>
constexpr Formatted<ValueType<T>> Fmt(const T &x, long long width, long long decimals) {
  return Formatted<ValueType<T>>{Value(x), width, decimals};
}
/// A string literal with a width: `'ab':4`.
template <std::size_t M> constexpr Formatted<StrArg> Fmt(const char (&s)[M], long long width) {
  return Formatted<StrArg>{StrArg(s), width, detail::NoDecimals};
}

namespace detail {

/// Starts an operation needing the file open (for output: `out`); false when an error is
/// pending or was just recorded, in which case the operation is skipped.
bool begin_io(IOArg &f, bool out);
/// Ends an operation: with checking on, a recorded error becomes the run-time error.
void end_io(IOArg &f);

void put_chars(IOArg &f, StrArg s, long long width);
void put_int(IOArg &f, long long v, long long width);
void put_real(IOArg &f, double v, long long width, long long decimals);
void put_ext(IOArg &f, long double v, long long width, long long decimals);
void put_eol(IOArg &f);
void put_bytes(IOArg &f, const void *p, std::size_t n);

Char get_char(IOArg &f);
long long get_int(IOArg &f);
long double get_real(IOArg &f);
int get_str(IOArg &f, Char *dst, int max);
void get_eol(IOArg &f);
void get_bytes(IOArg &f, void *p, std::size_t n);
/// A record written to or read from a text file (sema rejects it; kept as I/O error 105/104).
void bad_text_argument(IOArg &f);

template <class T> struct IsString : std::false_type {};
template <int N> struct IsString<String<N>> : std::true_type {};
template <class T> struct IsCharArray : std::false_type {};
template <long long Lo, long long Hi> struct IsCharArray<Array<Char, Lo, Hi>> : std::true_type {};
/// A zero-based character array: Read/Readln fill it as a null-terminated string ({$X+}).
template <class T> struct IsZeroCharArray : std::false_type {};
template <long long Hi> struct IsZeroCharArray<Array<Char, 0, Hi>> : std::true_type {};

/// Whether Write/Read on a text file take a T (else it is a typed-file component).
template <class D>
inline constexpr bool TextWritable =
    std::is_arithmetic_v<D> || IsStorage<D> || IsString<D>::value || IsCharArray<D>::value ||
    std::is_same_v<D, StrArg> ||
    (std::is_array_v<D> && std::is_same_v<std::remove_extent_t<D>, char>);
template <class D>
inline constexpr bool TextReadable =
    (std::is_arithmetic_v<D> && !std::is_same_v<D, bool>) || IsStorage<D> || IsString<D>::value ||
    IsZeroCharArray<D>::value;

template <class T> void put(IOArg &f, const T &x, long long width, long long decimals) {
  using D = std::remove_cvref_t<T>;
  if constexpr (IsStorage<D>)
    put(f, Value(x), width, decimals);
  else if constexpr (std::is_same_v<D, StrArg>)
    put_chars(f, x, width);
  else if constexpr (std::is_same_v<D, bool>)
    put_chars(f, x ? StrArg("TRUE") : StrArg("FALSE"), width);
  else if constexpr (std::is_same_v<D, Char> || std::is_same_v<D, char>)
    put_chars(f, StrArg(x), width);
  else if constexpr (std::is_same_v<D, comp>) // TP's comp is a real type: 8087 format
    put_ext(f, static_cast<long double>(x), width, decimals);
  else if constexpr (std::is_integral_v<D>)
    put_int(f, static_cast<long long>(x), width);
  else if constexpr (std::is_same_v<D, double>)
    put_real(f, x, width, decimals);
  else if constexpr (std::is_floating_point_v<D>)
    put_ext(f, x, width, decimals);
  else if constexpr (IsString<D>::value)
    put_chars(f, StrArg(x), width);
  else if constexpr (std::is_array_v<D> && std::is_same_v<std::remove_extent_t<D>, char>)
    put_chars(f, StrArg(x), width);
  else if constexpr (IsCharArray<D>::value)
    put_chars(f, StrArg(x.e, static_cast<int>(D::count)), width);
  else
    static_assert(TextWritable<D>, "TP cannot Write a value of this type to a text file");
}
template <class T> void put_arg(IOArg &f, const T &x) {
  if constexpr (requires { typename T::storage_type; }) {
    // a real held as a value goes to a typed file as its 6-byte bytes
    if (f.f.kind_ != FileRec::Kind::Text) {
      const typename T::storage_type s = x;
      put_bytes(f, &s, sizeof s);
      return;
    }
  }
  if (f.f.kind_ != FileRec::Kind::Text) {
    put_bytes(f, &x, sizeof x);
    return;
  }
  if constexpr (TextWritable<std::remove_cvref_t<T>>)
    put(f, x, NoWidth, NoDecimals);
  else
    bad_text_argument(f);
}
template <class T> void put_arg(IOArg &f, const Formatted<T> &x) {
  put(f, x.value, x.width, x.decimals);
}

template <class T> void get_arg(IOArg &f, T &x) {
  using D = std::remove_cvref_t<T>;
  if constexpr (requires { typename D::storage_type; }) {
    if (f.f.kind_ != FileRec::Kind::Text) {
      typename D::storage_type s{};
      get_bytes(f, &s, sizeof s);
      x = s;
      return;
    }
  }
  if (f.f.kind_ != FileRec::Kind::Text) {
    get_bytes(f, &x, sizeof x);
    return;
  }
  if constexpr (!TextReadable<D>) {
    bad_text_argument(f);
  } else if constexpr (IsStorage<D>) {
    ValueType<D> v{};
    get_arg(f, v);
    x = v;
  } else if constexpr (std::is_same_v<D, Char> || std::is_same_v<D, char>) {
    x = static_cast<D>(get_char(f));
  } else if constexpr (std::is_integral_v<D> && !std::is_same_v<D, bool>) {
    x = static_cast<D>(get_int(f));
  } else if constexpr (std::is_floating_point_v<D>) {
    x = static_cast<D>(get_real(f));
  } else if constexpr (IsString<D>::value) {
    x.s[0] = static_cast<Char>(get_str(f, x.s + 1, D::capacity()));
  } else if constexpr (IsZeroCharArray<D>::value) {
    x.e[get_str(f, x.e, static_cast<int>(D::count - 1))] = 0; // at most High(x) characters, #0
  } else {
    static_assert(TextReadable<D>, "TP cannot Read a variable of this type from a text file");
  }
}
} // namespace detail

/// Write(f, a, b, ...): Write(pas::Output, x, pas::Fmt(y, 5)).
template <class... A> void Write(IOArg f, const A &...a) {
  if (!detail::begin_io(f, true))
    return detail::end_io(f);
  (detail::put_arg(f, a), ...);
  detail::end_io(f);
}
/// Writeln(f, a, b, ...): Write, then a line end.
template <class... A> void Writeln(IOArg f, const A &...a) {
  if (!detail::begin_io(f, true))
    return detail::end_io(f);
  (detail::put_arg(f, a), ...);
  detail::put_eol(f);
  detail::end_io(f);
}
/// Read(f, x, y, ...).
template <class... A> void Read(IOArg f, A &...a) {
  if (!detail::begin_io(f, false))
    return detail::end_io(f);
  (detail::get_arg(f, a), ...);
  detail::end_io(f);
}
/// Readln(f, x, y, ...): Read, then skip to the start of the next line.
template <class... A> void Readln(IOArg f, A &...a) {
  if (!detail::begin_io(f, false))
    return detail::end_io(f);
  (detail::get_arg(f, a), ...);
  detail::get_eol(f);
  detail::end_io(f);
}

/// Assign(f, name): an empty name is the standard input/output.
void Assign(FileRec &f, StrArg name);
void Reset(IOArg f);
void Rewrite(IOArg f);
/// Reset/Rewrite of an untyped file with its record size.
void Reset(IOArg f, long long recsize);
void Rewrite(IOArg f, long long recsize);
void Append(IOArg f);
void Close(IOArg f);
void Flush(IOArg f);
void Erase(IOArg f);
void Rename(IOArg f, StrArg newname);

bool Eof(IOArg f);
bool Eoln(IOArg f);
bool SeekEof(IOArg f);
bool SeekEoln(IOArg f);
/// Eof, Eoln, SeekEof and SeekEoln without a file mean Input.
bool Eof(Loc loc = Loc::current());
bool Eoln(Loc loc = Loc::current());
bool SeekEof(Loc loc = Loc::current());
bool SeekEoln(Loc loc = Loc::current());

/// Typed and untyped files: positions count records from 0.
void Seek(IOArg f, long long n);
longint FilePos(IOArg f);
longint FileSize(IOArg f);
void Truncate(IOArg f);
void BlockRead(IOArg f, void *buf, long long count, long long *result = nullptr);
void BlockWrite(IOArg f, const void *buf, long long count, long long *result = nullptr);
template <class B, class R>
  requires std::is_integral_v<ValueType<R>>
void BlockRead(IOArg f, B &buf, long long count, R &result) {
  long long r = 0;
  BlockRead(f, address_of(buf), count, &r);
  result = static_cast<ValueType<R>>(r);
}
template <class B>
  requires(!std::is_pointer_v<B>)
void BlockRead(IOArg f, B &buf, long long count) {
  BlockRead(f, address_of(buf), count, nullptr);
}
template <class B, class R>
  requires std::is_integral_v<ValueType<R>>
void BlockWrite(IOArg f, const B &buf, long long count, R &result) {
  long long r = 0;
  BlockWrite(f, static_cast<const void *>(address_of(buf)), count, &r);
  result = static_cast<ValueType<R>>(r);
}
template <class B>
  requires(!std::is_pointer_v<B>)
void BlockWrite(IOArg f, const B &buf, long long count) {
  BlockWrite(f, static_cast<const void *>(address_of(buf)), count, nullptr);
}

/// The buffer P^ of an untyped pointer (pas::UntypedAt(P), a value).
template <class R>
  requires std::is_integral_v<R>
void BlockRead(IOArg f, Untyped buf, long long count, R &result) {
  long long r = 0;
  BlockRead(f, buf.p, count, &r);
  result = static_cast<R>(r);
}
inline void BlockRead(IOArg f, Untyped buf, long long count) {
  BlockRead(f, buf.p, count, nullptr);
}
template <class R>
  requires std::is_integral_v<R>
void BlockWrite(IOArg f, Untyped buf, long long count, R &result) {
  long long r = 0;
  BlockWrite(f, static_cast<const void *>(buf.p), count, &r);
  result = static_cast<R>(r);
}
inline void BlockWrite(IOArg f, Untyped buf, long long count) {
  BlockWrite(f, static_cast<const void *>(buf.p), count, nullptr);
}

/// SetTextBuf(f, buf[, size]): TP's text buffer. The data goes through stdio's buffers here,
/// so only TextRec's view changes (BufPtr, BufSize), as a program reading them expects.
template <class B> void SetTextBuf(FileRec &f, B &buf, long long size = sizeof(B)) {
  f.tp_.text.BufPtr = static_cast<TextBuf *>(address_of(buf));
  f.tp_.text.BufSize = static_cast<word>(size);
}
// SetTextBuf(F, P^, Size): a buffer of as many bytes as Size says (none given: BufSize stays)
inline void SetTextBuf(FileRec &f, Untyped buf, long long size = 0) {
  f.tp_.text.BufPtr = static_cast<TextBuf *>(buf.p);
  if (size > 0)
    f.tp_.text.BufSize = static_cast<word>(size);
}

/// IOResult: the code of the last I/O error under {$I-}, 0 if none; reading it clears it.
integer IOResult();

} // namespace pas
