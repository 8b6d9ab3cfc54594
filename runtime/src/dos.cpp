// The Dos unit over POSIX: dates, times, directory search, file attributes, environment.
// File names go through the DOS machine's drives (dosmachine/drives.hpp).
#include "dosmachine/drives.hpp"

#include <roopl/rt/pcmem.hpp>
#include <roopl/units/dos.hpp>

#include "fileio.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char **environ;

namespace dos {

pas::integer DosError = 0;

namespace {

namespace fs = std::filesystem;

std::string text(pas::StrArg s) {
  std::string r;
  for (int i = 0; i < s.size(); ++i)
    r.push_back(static_cast<char>(s[i]));
  return r;
}

/// The host path of a DOS file name (drives.hpp).
std::string host(pas::StrArg s) { return pas::pc::drives::resolve(text(s)).host; }

template <int N> pas::String<N> to_pascal(const std::string &s) {
  return pas::String<N>(pas::StrArg(reinterpret_cast<const pas::Char *>(s.data()),
                                    static_cast<int>(s.size() > 255 ? 255 : s.size())));
}

pas::longint pack(const std::tm &t) {
  DateTime d{static_cast<pas::word>(t.tm_year + 1900), static_cast<pas::word>(t.tm_mon + 1),
             static_cast<pas::word>(t.tm_mday), static_cast<pas::word>(t.tm_hour),
             static_cast<pas::word>(t.tm_min), static_cast<pas::word>(t.tm_sec)};
  pas::longint p = 0;
  PackTime(d, p);
  return p;
}

pas::longint dos_time(std::time_t when) {
  std::tm t{};
  localtime_r(&when, &t);
  return pack(t);
}

struct DosState;
DosState &dos_state();
pas::byte remembered_attributes(const std::string &path, pas::byte derived);

pas::byte attributes(const std::string &path, const struct stat &st) {
  // the same as FindFirst's, with what SetFAttr gave it that the host cannot keep
  return remembered_attributes(path, pas::pc::drives::attributes(path, st));
}

struct Found {
  std::string name;
  pas::byte attr;
  pas::longint time;
  pas::longint size;
};

/// The Dos unit's own state (TP keeps it in the unit's variables): searches in progress,
/// keyed by the id FindFirst stores in SearchRec.Fill, the Ctrl-Break and verify flags,
/// and the last Exec's exit code.
struct DosState {
  std::map<std::uint32_t, std::vector<Found>> open;
  // Hidden, SysFile and Archive as SetFAttr set them, by canonical host path (the host
  // cannot keep them; ReadOnly is the host's write permission).
  std::map<std::string, pas::byte> set_attr;
  std::uint32_t next_id = 1;
  bool cbreak = true;
  bool verify = false;
  int last_exit = 0;
};
DosState &dos_state() {
  static DosState s;
  return s;
}

std::uint32_t search_id(const SearchRec &s) {
  std::uint32_t id = 0;
  for (int i = 0; i < 4; ++i)
    id |= static_cast<std::uint32_t>(s.Fill[1 + i]) << (8 * i);
  return id;
}

void deliver(SearchRec &s) {
  auto &all = dos_state().open;
  auto it = all.find(search_id(s));
  if (it == all.end() || it->second.empty()) {
    if (it != all.end())
      all.erase(it);
    DosError = 18; // no more files
    return;
  }
  Found f = it->second.front();
  it->second.erase(it->second.begin());
  s.Attr = f.attr;
  s.Time = f.time;
  s.Size = f.size;
  s.Name = to_pascal<12>(f.name);
  DosError = 0;
}

// ---- FileRec-based routines (GetFAttr, SetFAttr, GetFTime, SetFTime) --------------------

std::string canonical(const std::string &path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? path : p.string();
}

pas::byte remembered_attributes(const std::string &path, pas::byte derived) {
  const auto &table = dos_state().set_attr;
  if (table.empty())
    return derived;
  auto it = table.find(canonical(path));
  if (it == table.end())
    return derived;
  constexpr pas::byte kept = Hidden | SysFile | Archive;
  return static_cast<pas::byte>((derived & ~kept) | (it->second & kept));
}

/// The file variable behind an untyped `var F` of GetFAttr & co.
pas::FileRec &file_of(pas::Untyped f) { return *static_cast<pas::FileRec *>(f.p); }

/// The host path of a file variable's name; DOS's error for a name that is not there.
int locate(const pas::FileRec &f, std::string &path, struct stat &st) {
  path = pas::detail::host_path(pas::detail::file_name(f).c_str());
  if (path.empty())
    return 3; // DOS: an empty name is no path
  if (stat(path.c_str(), &st) == 0)
    return 0;
  if (errno != ENOENT)
    return errno == ENOTDIR ? 3 : 5;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() || fs::is_directory(parent, ec) ? 2 : 3;
}

} // namespace

void GetDate(pas::word &year, pas::word &month, pas::word &day, pas::word &day_of_week) {
  std::time_t now = std::time(nullptr);
  std::tm t{};
  localtime_r(&now, &t);
  year = static_cast<pas::word>(t.tm_year + 1900);
  month = static_cast<pas::word>(t.tm_mon + 1);
  day = static_cast<pas::word>(t.tm_mday);
  day_of_week = static_cast<pas::word>(t.tm_wday);
}

void GetTime(pas::word &hour, pas::word &minute, pas::word &second, pas::word &sec100) {
  timeval tv{};
  gettimeofday(&tv, nullptr);
  std::time_t now = tv.tv_sec;
  std::tm t{};
  localtime_r(&now, &t);
  hour = static_cast<pas::word>(t.tm_hour);
  minute = static_cast<pas::word>(t.tm_min);
  second = static_cast<pas::word>(t.tm_sec);
  sec100 = static_cast<pas::word>(tv.tv_usec / 10000);
}

void SetDate(pas::word, pas::word, pas::word) {}
void SetTime(pas::word, pas::word, pas::word, pas::word) {}

void PackTime(const DateTime &t, pas::longint &packed) {
  std::uint32_t date = (static_cast<std::uint32_t>(t.Year - 1980) & 0x7F) << 9 |
                       (t.Month & 0x0Fu) << 5 | (t.Day & 0x1Fu);
  std::uint32_t time = (t.Hour & 0x1Fu) << 11 | (t.Min & 0x3Fu) << 5 | ((t.Sec / 2u) & 0x1Fu);
  packed = static_cast<pas::longint>(date << 16 | time);
}

void UnpackTime(pas::longint packed, DateTime &t) {
  auto p = static_cast<std::uint32_t>(packed);
  std::uint32_t date = p >> 16, time = p & 0xFFFF;
  t.Year = static_cast<pas::word>((date >> 9) + 1980);
  t.Month = static_cast<pas::word>((date >> 5) & 0x0F);
  t.Day = static_cast<pas::word>(date & 0x1F);
  t.Hour = static_cast<pas::word>(time >> 11);
  t.Min = static_cast<pas::word>((time >> 5) & 0x3F);
  t.Sec = static_cast<pas::word>((time & 0x1F) * 2);
}

void GetFTime(pas::Untyped F, pas::longint &Time) {
  pas::FileRec &f = file_of(F);
  std::FILE *fp = f.mode() == pas::FileRec::Mode::Closed ? nullptr : pas::detail::stream(f);
  struct stat st{};
  if (!fp || fstat(fileno(fp), &st) != 0) {
    DosError = 6; // invalid handle: TP asks DOS for the time of the open file
    return;
  }
  Time = dos_time(st.st_mtime);
  DosError = 0;
}

void SetFTime(pas::Untyped F, pas::longint Time) {
  pas::FileRec &f = file_of(F);
  std::FILE *fp = f.mode() == pas::FileRec::Mode::Closed ? nullptr : pas::detail::stream(f);
  if (!fp) {
    DosError = 6;
    return;
  }
  DateTime d{};
  UnpackTime(Time, d);
  std::tm t{};
  t.tm_year = d.Year - 1900;
  t.tm_mon = d.Month - 1;
  t.tm_mday = d.Day;
  t.tm_hour = d.Hour;
  t.tm_min = d.Min;
  t.tm_sec = d.Sec;
  t.tm_isdst = -1;
  const std::time_t when = std::mktime(&t);
  // what was written so far reaches the file first, so closing it does not change the time
  std::fflush(fp);
  const struct timespec times[2] = {{when, 0}, {when, 0}};
  DosError = futimens(fileno(fp), times) == 0 ? 0 : 5;
}

void GetFAttr(pas::Untyped F, pas::word &Attr) {
  std::string path;
  struct stat st{};
  DosError = static_cast<pas::integer>(locate(file_of(F), path, st));
  if (DosError == 0)
    Attr = attributes(path, st);
}

void SetFAttr(pas::Untyped F, pas::word Attr) {
  std::string path;
  struct stat st{};
  DosError = static_cast<pas::integer>(locate(file_of(F), path, st));
  if (DosError != 0)
    return;
  // DOS refuses to make a file a directory or a volume label, and to change a directory's
  // attributes (other than ReadOnly/Hidden/System/Archive, which it ignores there)
  if ((Attr & (Directory | VolumeID)) != 0) {
    DosError = 5;
    return;
  }
  mode_t m = st.st_mode & 07777;
  m = (Attr & ReadOnly) ? (m & ~static_cast<mode_t>(0222)) : (m | S_IWUSR);
  if (chmod(path.c_str(), m) != 0) {
    DosError = 5;
    return;
  }
  dos_state().set_attr[canonical(path)] = static_cast<pas::byte>(Attr & (Hidden | SysFile | Archive));
}

void FindFirst(pas::StrArg path, pas::word attr, SearchRec &s) {
  std::vector<pas::pc::drives::Found> entries;
  int e = pas::pc::drives::find(text(path), static_cast<std::uint8_t>(attr), entries);
  if (e != 0) {
    DosError = static_cast<pas::integer>(e);
    return;
  }
  std::vector<Found> found;
  for (const auto &f : entries)
    found.push_back({f.name, f.attr, f.time, f.size});
  auto &all = dos_state();
  std::uint32_t id = all.next_id++;
  all.open[id] = std::move(found);
  for (int i = 0; i < 21; ++i)
    s.Fill[1 + i] = i < 4 ? static_cast<pas::byte>(id >> (8 * i)) : 0;
  deliver(s);
}

void FindNext(SearchRec &s) { deliver(s); }

void FindClose(SearchRec &s) { dos_state().open.erase(search_id(s)); }

void FSplit(pas::StrArg path, DirStr &dir, NameStr &name, ExtStr &ext) {
  std::string p;
  for (int i = 0; i < path.size(); ++i)
    p.push_back(static_cast<char>(path[i]));
  auto slash = p.find_last_of("/\\:");
  std::string d = slash == std::string::npos ? "" : p.substr(0, slash + 1);
  std::string rest = slash == std::string::npos ? p : p.substr(slash + 1);
  auto dot = rest.rfind('.');
  std::string n = dot == std::string::npos ? rest : rest.substr(0, dot);
  std::string e = dot == std::string::npos ? "" : rest.substr(dot);
  dir = to_pascal<67>(d);
  name = to_pascal<8>(n);
  ext = to_pascal<4>(e);
}

PathStr FExpand(pas::StrArg path) { return to_pascal<79>(pas::pc::drives::expand(text(path))); }

PathStr FSearch(pas::StrArg path, pas::StrArg dirlist) {
  // The current directory first, then each folder of the list; the result is spelled as the
  // program spelled it (folder, separator, name), as TP's FSearch gives it.
  std::string name = text(path);
  std::error_code ec;
  if (fs::is_regular_file(pas::pc::drives::resolve(name).host, ec))
    return to_pascal<79>(name);
  std::string list = text(dirlist);
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(';', start);
    std::string d = list.substr(start, (end == std::string::npos ? list.size() : end) - start);
    if (!d.empty()) {
      const bool host_dir = d[0] == '/' && d.find('\\') == std::string::npos;
      const char sep = host_dir ? '/' : '\\';
      std::string candidate = d.back() == sep || d.back() == ':' ? d + name : d + sep + name;
      if (fs::is_regular_file(pas::pc::drives::resolve(candidate).host, ec))
        return to_pascal<79>(candidate);
    }
    if (end == std::string::npos)
      break;
    start = end + 1;
  }
  return PathStr{""};
}

pas::string GetEnv(pas::StrArg name) {
  std::string n;
  for (int i = 0; i < name.size(); ++i)
    n.push_back(static_cast<char>(name[i]));
  const char *v = std::getenv(n.c_str());
  return to_pascal<255>(v ? v : "");
}

pas::integer EnvCount() {
  int n = 0;
  for (char **e = environ; e && *e; ++e)
    ++n;
  return static_cast<pas::integer>(n);
}

pas::string EnvStr(pas::integer index) {
  if (index < 1 || index > EnvCount())
    return pas::string{""};
  return to_pascal<255>(environ[index - 1]);
}

pas::longint DiskFree(pas::byte drive) {
  unsigned long long free = 0, total = 0;
  if (!pas::pc::drives::disk_space(drive, free, total))
    return -1; // TP: an invalid drive
  return static_cast<pas::longint>(std::min<unsigned long long>(free, 0x7FFFFFFF));
}

pas::longint DiskSize(pas::byte drive) {
  unsigned long long free = 0, total = 0;
  if (!pas::pc::drives::disk_space(drive, free, total))
    return -1;
  return static_cast<pas::longint>(std::min<unsigned long long>(total, 0x7FFFFFFF));
}

void Exec(pas::StrArg path, pas::StrArg cmdline) {
  std::string cmd = host(path);
  if (cmdline.size() > 0) {
    cmd += ' ';
    for (int i = 0; i < cmdline.size(); ++i)
      cmd.push_back(static_cast<char>(cmdline[i]));
  }
  std::fflush(nullptr);
  int rc = std::system(cmd.c_str());
  if (rc == -1) {
    DosError = 8; // not enough memory
    return;
  }
  int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : 255;
  dos_state().last_exit = code;
  DosError = code == 127 ? 2 : 0;
}

pas::word DosExitCode() { return static_cast<pas::word>(dos_state().last_exit & 0xFF); }
void SwapVectors() { pas::pc::swap_vectors(); }
pas::word DosVersion() { return 5; }
void GetCBreak(bool &on) { on = dos_state().cbreak; }
void SetCBreak(bool on) { dos_state().cbreak = on; }
void GetVerify(bool &on) { on = dos_state().verify; }
void SetVerify(bool on) { dos_state().verify = on; }

} // namespace dos
