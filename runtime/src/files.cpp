// The file procedures: Assign, Reset, Rewrite, Append, Close, Flush, Erase, Rename, Eof,
// Eoln, SeekEof, SeekEoln, Seek, FilePos, FileSize, Truncate, BlockRead, BlockWrite, IOResult.
#include "fileio.hpp"
#include "state.hpp"

#include <roopl/rt/text.hpp>

#include <cstdio>
#include <filesystem>
#include <string>

namespace pas {

using detail::fail;

void Assign(FileRec &f, StrArg name) {
  detail::close_stream(f); // TP forbids Assign on an open file; here it does not leak it
  int n = name.size() > 255 ? 255 : name.size();
  for (int i = 0; i < n; ++i)
    f.name_[i] = static_cast<char>(name[i]);
  f.name_[n] = '\0';
  f.std_ = FileRec::Std::None;
  f.last_cr_ = false;
  // TP's view as Assign leaves it: closed, the name, a text file's own 128-byte buffer
  f.tp_ = FileRec::View{};
  f.set_mode(FileRec::Mode::Closed);
  if (f.kind_ == FileRec::Kind::Text) {
    f.tp_.text.BufSize = 128;
    f.tp_.text.BufPtr = &f.tp_.text.Buffer;
  }
  detail::set_view_name(f, f.name_);
}

namespace {
// Reset/Rewrite: an untyped file gets its record size (the one given, else TP's 128).
void set_record_size(IOArg &f, long long recsize) {
  if (f.f.kind_ != FileRec::Kind::Untyped || detail::in_out_res() != 0 || !f.f.assigned())
    return;
  f.f.recsize_ = recsize > 0 ? recsize : 1;
  f.f.tp_.file.RecSize = static_cast<word>(f.f.recsize_);
}
} // namespace

void Reset(IOArg f, long long recsize) {
  set_record_size(f, recsize);
  if (f.f.kind_ == FileRec::Kind::Text)
    detail::open(f, "rb", FileRec::Mode::Input);
  else if (detail::system_state().file_mode == 0)
    detail::open(f, "rb", FileRec::Mode::Input);
  else
    detail::open(f, "r+b", FileRec::Mode::InOut);
  detail::end_io(f);
}

void Rewrite(IOArg f, long long recsize) {
  set_record_size(f, recsize);
  if (f.f.kind_ == FileRec::Kind::Text)
    detail::open(f, "wb", FileRec::Mode::Output);
  else
    detail::open(f, "w+b", FileRec::Mode::InOut);
  detail::end_io(f);
}

void Reset(IOArg f) { Reset(f, 128); }
void Rewrite(IOArg f) { Rewrite(f, 128); }

void Append(IOArg f) {
  // TP appends to an existing file only: a missing one is error 2, not a new file.
  std::error_code ec;
  if (detail::in_out_res() == 0 && f.f.assigned() && !detail::file_name(f.f).empty() &&
      !std::filesystem::exists(detail::host_path(detail::file_name(f.f).c_str()), ec))
    fail(detail::FileNotFound);
  detail::open(f, "ab", FileRec::Mode::Output);
  detail::end_io(f);
}

void Close(IOArg f) {
  if (detail::in_out_res() == 0) {
    if (f.f.mode() == FileRec::Mode::Closed) {
      fail(detail::FileNotOpen);
    } else {
      if (f.f.std_ != FileRec::Std::None)
        std::fflush(detail::stream(f.f));
      detail::close_stream(f.f);
      f.f.set_mode(FileRec::Mode::Closed);
    }
  }
  detail::end_io(f);
}

void Flush(IOArg f) {
  if (detail::begin_io(f, true))
    std::fflush(detail::stream(f.f));
  detail::end_io(f);
}

void Erase(IOArg f) {
  if (detail::in_out_res() == 0) {
    if (!f.f.assigned())
      fail(detail::FileNotAssigned);
    else if (f.f.mode() != FileRec::Mode::Closed)
      fail(detail::AccessDenied);
    else if (std::remove(detail::host_path(detail::file_name(f.f).c_str()).c_str()) != 0)
      fail(detail::errno_code());
  }
  detail::end_io(f);
}

void Rename(IOArg f, StrArg newname) {
  if (detail::in_out_res() == 0) {
    std::string to;
    for (int i = 0; i < newname.size(); ++i)
      to.push_back(static_cast<char>(newname[i]));
    if (!f.f.assigned())
      fail(detail::FileNotAssigned);
    else if (f.f.mode() != FileRec::Mode::Closed)
      fail(detail::AccessDenied);
    else if (std::rename(detail::host_path(detail::file_name(f.f).c_str()).c_str(), to.c_str()) != 0)
      fail(detail::errno_code());
    else
      Assign(f.f, newname);
  }
  detail::end_io(f);
}

bool Eof(IOArg f) {
  bool r = true;
  if (detail::in_out_res() == 0) {
    if (f.f.mode() == FileRec::Mode::Closed) {
      fail(detail::FileNotOpen);
    } else if (f.f.kind_ == FileRec::Kind::Text) {
      r = f.f.mode() != FileRec::Mode::Input || detail::peek(f.f) == EOF;
    } else {
      r = FilePos(NoIOCheck(f.f)) >= FileSize(NoIOCheck(f.f));
    }
  }
  detail::end_io(f);
  return r;
}

bool Eoln(IOArg f) {
  bool r = true;
  if (detail::begin_io(f, false)) {
    int c = detail::peek(f.f);
    r = c == EOF || c == '\r' || c == '\n';
  }
  detail::end_io(f);
  return r;
}

bool SeekEof(IOArg f) {
  bool r = true;
  if (detail::begin_io(f, false)) {
    while (detail::blank(detail::peek(f.f)))
      detail::next(f.f);
    r = detail::peek(f.f) == EOF;
  }
  detail::end_io(f);
  return r;
}

bool SeekEoln(IOArg f) {
  bool r = true;
  if (detail::begin_io(f, false)) {
    int c = detail::peek(f.f);
    while (c == ' ' || c == '\t') {
      detail::next(f.f);
      c = detail::peek(f.f);
    }
    r = c == EOF || c == '\r' || c == '\n';
  }
  detail::end_io(f);
  return r;
}

bool Eof(Loc loc) { return Eof(IOArg(Input, loc)); }
bool Eoln(Loc loc) { return Eoln(IOArg(Input, loc)); }
bool SeekEof(Loc loc) { return SeekEof(IOArg(Input, loc)); }
bool SeekEoln(Loc loc) { return SeekEoln(IOArg(Input, loc)); }

namespace {
bool begin_record_io(IOArg &f) {
  if (detail::in_out_res() != 0)
    return false;
  if (f.f.mode() == FileRec::Mode::Closed) {
    fail(detail::FileNotOpen);
    return false;
  }
  if (f.f.kind_ == FileRec::Kind::Text || !f.f.fp_) {
    fail(detail::FileNotOpen); // TP: Seek/FilePos/FileSize on a text file is a compile error
    return false;
  }
  return true;
}
} // namespace

void Seek(IOArg f, long long n) {
  if (begin_record_io(f)) {
    f.f.last_op_ = 0;
    if (std::fseek(f.f.fp_, static_cast<long>(n * detail::record_size(f.f)), SEEK_SET) != 0)
      fail(detail::DiskReadError);
  }
  detail::end_io(f);
}

longint FilePos(IOArg f) {
  long long pos = 0;
  if (begin_record_io(f))
    pos = std::ftell(f.f.fp_) / detail::record_size(f.f);
  detail::end_io(f);
  return static_cast<longint>(pos);
}

longint FileSize(IOArg f) {
  long long size = 0;
  if (begin_record_io(f)) {
    long here = std::ftell(f.f.fp_);
    std::fseek(f.f.fp_, 0, SEEK_END);
    size = std::ftell(f.f.fp_) / detail::record_size(f.f);
    std::fseek(f.f.fp_, here, SEEK_SET);
  }
  detail::end_io(f);
  return static_cast<longint>(size);
}

void Truncate(IOArg f) {
  if (begin_record_io(f)) {
    std::fflush(f.f.fp_);
    std::error_code ec;
    std::filesystem::resize_file(detail::host_path(detail::file_name(f.f).c_str()),
                                 static_cast<std::uintmax_t>(std::ftell(f.f.fp_)), ec);
    if (ec)
      fail(detail::DiskWriteError);
  }
  detail::end_io(f);
}

void BlockRead(IOArg f, void *buf, long long count, long long *result) {
  long long got = 0;
  if (begin_record_io(f) && count > 0) {
    std::size_t rec = static_cast<std::size_t>(detail::record_size(f.f));
    detail::switch_direction(f.f, 1);
    got = static_cast<long long>(std::fread(buf, rec, static_cast<std::size_t>(count), f.f.fp_));
    if (got < count && !result)
      fail(detail::DiskReadError);
  }
  if (result)
    *result = got;
  detail::end_io(f);
}

void BlockWrite(IOArg f, const void *buf, long long count, long long *result) {
  long long put = 0;
  if (begin_record_io(f) && count > 0) {
    std::size_t rec = static_cast<std::size_t>(detail::record_size(f.f));
    detail::switch_direction(f.f, 2);
    put = static_cast<long long>(std::fwrite(buf, rec, static_cast<std::size_t>(count), f.f.fp_));
    if (put < count && !result)
      fail(detail::DiskWriteError);
  }
  if (result)
    *result = put;
  detail::end_io(f);
}

integer IOResult() {
  int r = detail::in_out_res();
  detail::in_out_res() = 0;
  return static_cast<integer>(r);
}

} // namespace pas
