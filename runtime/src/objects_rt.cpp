// The C++ side of the Objects unit (runtime/units/objects.pas; docs/codegen.md, "The Objects
// unit"): the VMT identity words of object types and the calls of registered Load/Store
// code (rt/objects.hpp), TDosStream's DOS file handles, and raw memory helpers.
#include "fileio.hpp"

#include <roopl/rt/objects.hpp>
#include <roopl/rt/string.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <typeindex>
#include <vector>

namespace pas {

namespace {

struct VmtEntry {
  std::type_index type;
  void *(*make)();
  void (*free)(void *);
};

// Word N is entry N - 1 (0 stays free: TStreamRec's "no type").
std::vector<VmtEntry> &VmtTable() {
  static std::vector<VmtEntry> table;
  return table;
}

const VmtEntry *VmtEntryOf(std::uint16_t vmt) {
  const auto &t = VmtTable();
  return vmt >= 1 && vmt <= t.size() ? &t[vmt - 1u] : nullptr;
}

} // namespace

namespace detail {

std::uint16_t vmt_word(const std::type_info &type, void *(*make)(), void (*free)(void *)) {
  auto &t = VmtTable();
  const std::type_index key(type);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i].type == key) {
      if (!t[i].make && make) {
        t[i].make = make;
        t[i].free = free;
      }
      return static_cast<std::uint16_t>(i + 1);
    }
  t.push_back(VmtEntry{key, make, free});
  return static_cast<std::uint16_t>(t.size());
}

} // namespace detail

void *NewObjectOfVmt(std::uint16_t Vmt) {
  const VmtEntry *e = VmtEntryOf(Vmt);
  return e && e->make ? e->make() : nullptr;
}

void FreeObjectOfVmt(std::uint16_t Vmt, void *Obj) {
  const VmtEntry *e = VmtEntryOf(Vmt);
  if (e && e->free && Obj)
    e->free(Obj);
}

bool CallConstructorCode(void *Code, void *Obj, void *Arg) {
  return static_cast<const MethodCode *>(Code)->call(Obj, Arg);
}

void CallMethodCode(void *Code, void *Obj, void *Arg) {
  static_cast<const MethodCode *>(Code)->call(Obj, Arg);
}

} // namespace pas

namespace objects::rt {

using pas::integer;
using pas::longint;
using pas::word;

namespace {

constexpr integer kInvalidHandle = 6;  // DOS: invalid handle
constexpr integer kInvalidAccess = 12; // DOS: invalid access code
constexpr integer kInvalidFunction = 1;

std::string CName(const pas::string &s) {
  return std::string(reinterpret_cast<const char *>(s.chars()),
                     static_cast<std::size_t>(s.length()));
}

integer DosCode() {
  if (errno == EBADF)
    return kInvalidHandle;
  if (errno == EMFILE || errno == ENFILE)
    return 4; // too many open files
  return static_cast<integer>(pas::detail::errno_code());
}

} // namespace

// Mode as TP's TDosStream passes it to DOS: AH = $3C creates (truncates) a file for reading
// and writing, AH = $3D opens one with the access in AL (0 read, 1 write, 2 both).
integer DosOpen(const pas::string &Name, word Mode, word &Handle) {
  int flags = 0;
  switch (Mode >> 8) {
  case 0x3C:
    flags = O_RDWR | O_CREAT | O_TRUNC;
    break;
  case 0x3D:
    switch (Mode & 3) {
    case 0:
      flags = O_RDONLY;
      break;
    case 1:
      flags = O_WRONLY;
      break;
    case 2:
      flags = O_RDWR;
      break;
    default:
      return kInvalidAccess;
    }
    break;
  default:
    return kInvalidFunction;
  }
  const std::string path = pas::detail::host_path(CName(Name).c_str());
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == ENOENT) {
      // DOS tells a missing folder (3, path not found) from a missing file (2)
      const std::size_t slash = path.find_last_of('/');
      struct stat dir {};
      if (slash != std::string::npos && slash > 0 &&
          (::stat(path.substr(0, slash).c_str(), &dir) != 0 || !S_ISDIR(dir.st_mode)))
        return 3;
    }
    return DosCode();
  }
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return 5; // access denied, as DOS answers for a directory
  }
  Handle = static_cast<word>(fd);
  return 0;
}

integer DosClose(word Handle) { return ::close(Handle) == 0 ? 0 : DosCode(); }

integer DosRead(word Handle, void *Buf, word Count, word &Done) {
  Done = 0;
  auto *p = static_cast<char *>(Buf);
  while (Done < Count) {
    const ssize_t n = ::read(Handle, p + Done, Count - Done);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return DosCode();
    }
    if (n == 0)
      break;
    Done = static_cast<word>(Done + n);
  }
  return 0;
}

integer DosWrite(word Handle, void *Buf, word Count, word &Done) {
  Done = 0;
  const auto *p = static_cast<const char *>(Buf);
  while (Done < Count) {
    const ssize_t n = ::write(Handle, p + Done, Count - Done);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      return DosCode();
    }
    if (n == 0)
      break;
    Done = static_cast<word>(Done + n);
  }
  return 0;
}

integer DosSeek(word Handle, longint Pos) {
  return ::lseek(Handle, Pos, SEEK_SET) < 0 ? DosCode() : 0;
}

integer DosTell(word Handle, longint &Pos) {
  const off_t at = ::lseek(Handle, 0, SEEK_CUR);
  if (at < 0)
    return DosCode();
  Pos = static_cast<longint>(at);
  return 0;
}

integer DosFileSize(word Handle, longint &Size) {
  struct stat st {};
  if (::fstat(Handle, &st) != 0)
    return DosCode();
  Size = static_cast<longint>(st.st_size);
  return 0;
}

integer DosTruncate(word Handle) {
  const off_t at = ::lseek(Handle, 0, SEEK_CUR);
  if (at < 0 || ::ftruncate(Handle, at) != 0)
    return DosCode();
  return 0;
}

void MoveBytes(void *Src, void *Dst, longint N) {
  if (N > 0)
    std::memmove(Dst, Src, static_cast<std::size_t>(N));
}

void *Offset(void *P, longint N) { return static_cast<char *>(P) + N; }

word CStrLen(pas::Char *P) {
  if (!P)
    return 0;
  std::size_t n = 0;
  while (P[n] != 0)
    ++n;
  return static_cast<word>(n);
}

// StrComp: the difference of the first characters that differ (0 when equal); nil is ''.
integer CStrComp(pas::Char *A, pas::Char *B) {
  static pas::Char empty = 0;
  const pas::Char *a = A ? A : &empty;
  const pas::Char *b = B ? B : &empty;
  while (*a && *a == *b) {
    ++a;
    ++b;
  }
  return static_cast<integer>(static_cast<int>(*a) - static_cast<int>(*b));
}

} // namespace objects::rt
