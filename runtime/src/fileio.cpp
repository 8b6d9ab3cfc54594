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

Array<Char, 0, 79> &view_name(FileRec &f) {
  return f.kind_ == FileRec::Kind::Text ? f.tp_.text.Name : f.tp_.file.Name;
}
const Array<Char, 0, 79> &view_name(const FileRec &f) {
  return f.kind_ == FileRec::Kind::Text ? f.tp_.text.Name : f.tp_.file.Name;
}

void set_view_name(FileRec &f, const char *name) {
  Array<Char, 0, 79> &v = view_name(f);
  std::size_t n = std::strlen(name);
  if (n > 79)
    n = 79;
  for (std::size_t i = 0; i < 80; ++i)
    v.e[i] = i < n ? static_cast<Char>(name[i]) : Char(0);
}

std::string file_name(const FileRec &f) {
  const Array<Char, 0, 79> &v = view_name(f);
  std::string view;
  for (int i = 0; i < 80 && v.e[i] != 0; ++i)
    view.push_back(static_cast<char>(v.e[i]));
  const std::size_t n = std::strlen(f.name_);
  // the view holds the first 79 characters of the assigned name unless the program wrote it
  if (view.size() == (n > 79 ? 79 : n) && std::strncmp(view.c_str(), f.name_, view.size()) == 0)
    return f.name_;
  return view;
}

long long record_size(const FileRec &f) {
  if (f.kind_ == FileRec::Kind::Untyped && f.tp_.file.RecSize != 0)
    return f.tp_.file.RecSize;
  return f.recsize_ > 0 ? f.recsize_ : 1;
}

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
  if (!f.assigned()) {
    fail(FileNotAssigned); // TP: Reset/Rewrite/Append of a file never assigned
    return;
  }
  close_stream(f); // TP closes a file that is reopened
  f.last_cr_ = false;
  const std::string name = file_name(f);
  if (f.kind_ != FileRec::Kind::Text && f.recsize_ <= 0xFFFF)
    f.tp_.file.RecSize = static_cast<word>(record_size(f));
  if (name.empty()) {
    // An empty name is the standard input or output.
    f.std_ = m == FileRec::Mode::Input ? FileRec::Std::In : FileRec::Std::Out;
    f.tp_.file.Handle = f.std_ == FileRec::Std::In ? 0 : 1;
    f.set_mode(m);
    return;
  }
  pc::drives::Resolved where = pc::drives::resolve(name);
  using Device = pc::drives::Resolved::Device;
  if (where.device == Device::Con && f.kind_ == FileRec::Kind::Text) {
    // CON: the console, as the standard input or output
    f.std_ = m == FileRec::Mode::Input ? FileRec::Std::In : FileRec::Std::Out;
    f.tp_.file.Handle = f.std_ == FileRec::Std::In ? 0 : 1;
    f.set_mode(m);
    return;
  }
  if (where.error != 0) {
    f.set_mode(FileRec::Mode::Closed);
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
    f.set_mode(FileRec::Mode::Closed);
    fail(errno_code());
    return;
  }
  f.fp_ = fp;
  f.last_op_ = 0;
  f.tp_.file.Handle = static_cast<word>(fileno(fp));
  f.set_mode(m);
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
