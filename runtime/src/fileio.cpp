// The file layer: InOutRes, streams, TP's view of text characters, Pascal file names.
//
// Line ends: TP on DOS sees CR LF. Reading a text file here presents a bare LF as CR LF,
// so Read(c) at the end of a line gives #13 and then #10 as TP's did, and a CR LF file reads
// the same. Ctrl-Z (#26) ends a text file as in TP.
#include "fileio.hpp"
#include "dosmachine/drives.hpp"
#include "state.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace pas::detail {

int &in_out_res() { return system_state().in_out_res; }

void fail(int code) {
  if (in_out_res() == 0)
    in_out_res() = code;
}

std::FILE *stream(FileRec &f) {
  if (f.fp_)
    return f.fp_;
  if (f.std_ == FileRec::Std::In)
    return stdin;
  if (f.std_ == FileRec::Std::Out)
    return stdout;
  return nullptr;
}

/// The next character of a text file as TP would see it, without consuming it; EOF at the
/// end (or at a Ctrl-Z).
int peek(FileRec &f) {
  std::FILE *s = stream(f);
  int c = std::getc(s);
  if (c == EOF)
    return EOF;
  std::ungetc(c, s);
  if (c == CtrlZ)
    return EOF;
  if (c == '\n' && !f.last_cr_)
    return '\r';
  return c;
}

/// Consumes and returns the next character (see peek).
int next(FileRec &f) {
  std::FILE *s = stream(f);
  int c = std::getc(s);
  if (c == EOF)
    return EOF;
  if (c == CtrlZ) {
    std::ungetc(c, s);
    return EOF;
  }
  if (c == '\n' && !f.last_cr_) {
    std::ungetc(c, s); // the LF itself comes next
    f.last_cr_ = true;
    return '\r';
  }
  f.last_cr_ = c == '\r';
  return c;
}

bool blank(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

void write_raw(IOArg &f, const char *p, std::size_t n) {
  auto console = system_state().console_write;
  if (console && !f.f.fp_ && f.f.std_ == FileRec::Std::Out) {
    if (n && !console(p, n))
      fail(DiskWriteError);
    return;
  }
  std::FILE *s = stream(f.f);
  if (n && std::fwrite(p, 1, n, s) != n)
    fail(DiskWriteError);
}

int errno_code() {
  switch (errno) {
  case ENOENT:
    return FileNotFound;
  case ENOTDIR:
    return PathNotFound;
  case EACCES:
  case EPERM:
  case EISDIR:
    return AccessDenied;
  default:
    return AccessDenied;
  }
}

/// The host path for a Pascal file name: a DOS path on the mapped drives, or a host path
/// (dosmachine/drives.hpp).
std::string host_path(const char *name) { return pc::drives::resolve(name).host; }

void close_stream(FileRec &f) {
  if (f.fp_) {
    std::fclose(f.fp_);
    f.fp_ = nullptr;
  }
}

/// Opens f (assigned and not open, or reopened) with a C mode string.
void open(IOArg &a, const char *mode, FileRec::Mode m) {
  FileRec &f = a.f;
  if (in_out_res() != 0)
    return;
  if (f.mode_ != FileRec::Mode::Closed && f.std_ == FileRec::Std::None)
    close_stream(f); // TP closes a file that is reopened
  f.last_cr_ = false;
  if (f.name_[0] == '\0') {
    // An empty name is the standard input or output.
    f.std_ = m == FileRec::Mode::Input ? FileRec::Std::In : FileRec::Std::Out;
    f.mode_ = m;
    return;
  }
  pc::drives::Resolved where = pc::drives::resolve(f.name_);
  using Device = pc::drives::Resolved::Device;
  if (where.device == Device::Con && f.kind_ == FileRec::Kind::Text) {
    // CON: the console, as the standard input or output
    f.std_ = m == FileRec::Mode::Input ? FileRec::Std::In : FileRec::Std::Out;
    f.mode_ = m;
    return;
  }
  if (where.error != 0) {
    f.mode_ = FileRec::Mode::Closed;
    fail(where.error);
    return;
  }
  std::string path = where.host;
  if (where.device == Device::Con)
    path = m == FileRec::Mode::Input ? "/dev/stdin" : "/dev/stdout";
  if (where.device == Device::Prn) {
    // the printer: the Printer unit's file (ROOPL_PRINTER, else LST.TXT here)
    const char *printer = std::getenv("ROOPL_PRINTER");
    path = pc::drives::resolve(printer && *printer ? printer : "lst.txt").host;
  }
  f.std_ = FileRec::Std::None;
  std::FILE *fp = std::fopen(path.c_str(), mode);
  if (!fp) {
    f.mode_ = FileRec::Mode::Closed;
    fail(errno_code());
    return;
  }
  f.fp_ = fp;
  f.last_op_ = 0;
  f.mode_ = m;
}

/// A typed file's Read/Write move whole components; the emitter converts each argument to
/// the component type. Anything else is a translation bug: stop loudly rather than corrupt
/// the file (this holds whatever NDEBUG says).
void check_component(const FileRec &f, std::size_t n) {
  if (f.kind_ == FileRec::Kind::Typed && static_cast<long long>(n) != f.recsize_) {
    std::fprintf(stderr, "roopl runtime: a %zu-byte value for a file of %lld-byte components\n", n,
                 f.recsize_);
    std::abort();
  }
}

/// Typed and untyped files: stdio wants a seek when switching between reading and writing.
void switch_direction(FileRec &f, std::uint8_t op) {
  if (f.fp_ && f.last_op_ != 0 && f.last_op_ != op)
    std::fseek(f.fp_, 0, SEEK_CUR);
  f.last_op_ = op;
}

} // namespace pas::detail
