// The Dos unit over POSIX: dates, times, directory search, file attributes, environment.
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

std::string host(pas::StrArg s) {
  std::string r;
  for (int i = 0; i < s.size(); ++i)
    r.push_back(s[i] == '\\' ? '/' : static_cast<char>(s[i]));
  if (r.size() >= 2 && r[1] == ':' && std::isalpha(static_cast<unsigned char>(r[0])))
    r.erase(0, 2);
  return r;
}

template <int N> pas::String<N> to_pascal(const std::string &s) {
  return pas::String<N>(pas::StrArg(reinterpret_cast<const pas::Char *>(s.data()),
                                    static_cast<int>(s.size() > 255 ? 255 : s.size())));
}

/// Case-insensitive glob over one name part: * any run, ? any one character.
bool glob(const char *p, const char *n) {
  if (*p == '\0')
    return *n == '\0';
  if (*p == '*')
    return glob(p + 1, n) || (*n != '\0' && glob(p, n + 1));
  if (*n == '\0')
    return false;
  if (*p != '?' && std::toupper(static_cast<unsigned char>(*p)) !=
                       std::toupper(static_cast<unsigned char>(*n)))
    return false;
  return glob(p + 1, n + 1);
}

/// DOS matching: name and extension separately; "*.*" matches names without extension too.
bool dos_match(const std::string &pattern, const std::string &name) {
  auto pd = pattern.rfind('.');
  if (pd == std::string::npos)
    return glob(pattern.c_str(), name.c_str());
  auto nd = name.rfind('.');
  std::string pn = pattern.substr(0, pd), pe = pattern.substr(pd + 1);
  std::string nn = nd == std::string::npos || nd == 0 ? name : name.substr(0, nd);
  std::string ne = nd == std::string::npos || nd == 0 ? "" : name.substr(nd + 1);
  return glob(pn.c_str(), nn.c_str()) && glob(pe.c_str(), ne.c_str());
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
  pas::byte a = 0;
  if (S_ISDIR(st.st_mode))
    a |= Directory;
  else
    a |= Archive;
  // read-only: nobody may write it (the permission bits, not access(): root may write anything)
  if ((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0)
    a |= ReadOnly;
  std::string base = fs::path(path).filename().string();
  if (!base.empty() && base[0] == '.' && base != "." && base != "..")
    a |= Hidden;
  return remembered_attributes(path, a);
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
  std::string p = host(path);
  fs::path full(p.empty() ? "*.*" : p);
  std::string pattern = full.filename().string();
  fs::path dir = full.has_parent_path() ? full.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    DosError = 3;
    return;
  }
  std::vector<Found> found;
  std::vector<std::string> names = {".", ".."};
  for (const auto &e : fs::directory_iterator(dir, ec))
    names.push_back(e.path().filename().string());
  std::sort(names.begin() + 2, names.end());
  for (const auto &name : names) {
    if (!dos_match(pattern, name))
      continue;
    std::string entry = (dir / name).string();
    struct stat st{};
    if (stat(entry.c_str(), &st) != 0)
      continue;
    pas::byte a = attributes(entry, st);
    // Normal files always match; directories and hidden files only when asked for.
    if ((a & Directory) && !(attr & Directory))
      continue;
    if ((a & Hidden) && !(attr & Hidden))
      continue;
    if ((name == "." || name == "..") && dir == fs::path("/"))
      continue;
    // (a directory's size is 0 in DOS's directory entries)
    found.push_back({name, a, dos_time(st.st_mtime),
                     S_ISDIR(st.st_mode) ? 0
                                         : static_cast<pas::longint>(
                                               st.st_size > 0x7FFFFFFF ? 0x7FFFFFFF : st.st_size)});
  }
  if (found.empty()) {
    DosError = 18;
    return;
  }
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

PathStr FExpand(pas::StrArg path) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(host(path)), ec).lexically_normal();
  return to_pascal<79>(p.string());
}

PathStr FSearch(pas::StrArg path, pas::StrArg dirlist) {
  std::string name = host(path);
  std::error_code ec;
  if (fs::is_regular_file(name, ec))
    return to_pascal<79>(name);
  std::string list;
  for (int i = 0; i < dirlist.size(); ++i)
    list.push_back(static_cast<char>(dirlist[i]));
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(';', start);
    std::string d = host(pas::StrArg(reinterpret_cast<const pas::Char *>(list.data() + start),
                                     static_cast<int>((end == std::string::npos ? list.size() : end) - start)));
    if (!d.empty()) {
      std::string candidate = (fs::path(d) / name).string();
      if (fs::is_regular_file(candidate, ec))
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

pas::longint DiskFree(pas::byte) {
  struct statvfs v{};
  if (statvfs(".", &v) != 0)
    return -1; // TP: an invalid drive
  unsigned long long bytes = static_cast<unsigned long long>(v.f_bavail) * v.f_frsize;
  return static_cast<pas::longint>(std::min<unsigned long long>(bytes, 0x7FFFFFFF));
}

pas::longint DiskSize(pas::byte) {
  struct statvfs v{};
  if (statvfs(".", &v) != 0)
    return -1;
  unsigned long long bytes = static_cast<unsigned long long>(v.f_blocks) * v.f_frsize;
  return static_cast<pas::longint>(std::min<unsigned long long>(bytes, 0x7FFFFFFF));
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
void SwapVectors() {}
pas::word DosVersion() { return 5; }
void GetCBreak(bool &on) { on = dos_state().cbreak; }
void SetCBreak(bool on) { dos_state().cbreak = on; }
void GetVerify(bool &on) { on = dos_state().verify; }
void SetVerify(bool on) { dos_state().verify = on; }

} // namespace dos
