// Drives and DOS paths: see drives.hpp for the rules. How a DOS path becomes a host path:
// the drive letter (or the current drive) names a root folder; the path's parts are taken
// from the drive's current directory (unless the path starts with '\'), `.` is dropped and
// `..` removes the last part (at the root it removes nothing: `C:\..\..` is `C:\`); then each
// part is looked up in the host folder, as spelled and then by DOS name, case ignored. So the
// host path is always the root followed by names found in it (or one new name to create):
// no DOS path reaches outside the folders the drives map.
#include "drives.hpp"

#include "../state.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <dirent.h>
#include <sys/statvfs.h>
#include <unistd.h>

namespace pas::pc::drives {

namespace {

struct Drive {
  std::string root;              // canonical host folder, "" when not mapped
  std::vector<std::string> cwd;  // the current directory: DOS names of its parts
};

struct Drives {
  bool ready = false;
  std::array<Drive, 26> drive;
  int current = 2;      // C:
  std::string host_cwd; // set when the program changed to a host (Unix) folder
};

std::string canonical(const std::string &p) {
  char buf[PATH_MAX];
  if (realpath(p.c_str(), buf))
    return buf;
  return "";
}

bool is_dir(const std::string &p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

std::string upper(std::string_view s) {
  std::string r(s);
  for (char &c : r)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::toupper(static_cast<unsigned char>(a[i])) != std::toupper(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

/// The parts of `rel` (a host path below `root`), as DOS names.
std::vector<std::string> dos_parts(const std::string &root, const std::string &rel);

Drives &drives() {
  static Drives *d = new Drives{}; // used during exit: never destroyed
  if (d->ready)
    return *d;
  d->ready = true;
  char buf[PATH_MAX];
  std::string start = getcwd(buf, sizeof buf) ? canonical(buf) : std::string("/");
  for (int i = 0; i < 26; ++i) {
    std::string var = std::string("ROOPL_DRIVE_") + static_cast<char>('A' + i);
    const char *v = std::getenv(var.c_str());
    if (!v || !*v)
      continue;
    std::string c = canonical(v);
    if (c.empty() || !is_dir(c)) {
      std::fprintf(stderr, "roopl: %s=%s is no folder; drive %c: is not mapped\n", var.c_str(), v,
                   'A' + i);
      continue;
    }
    d->drive[static_cast<std::size_t>(i)].root = c;
  }
  if (d->drive[2].root.empty())
    d->drive[2].root = start; // C: is the folder the program started in
  // The current drive and directory: the drive whose folder holds the starting folder (C:
  // first), at that place.
  d->current = 2;
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < 26; ++i) {
      Drive &dr = d->drive[static_cast<std::size_t>(i)];
      if (dr.root.empty() || (pass == 0 && i != 2))
        continue;
      const std::string &r = dr.root;
      if (start == r || (start.size() > r.size() && start.compare(0, r.size(), r) == 0 &&
                         (r == "/" || start[r.size()] == '/'))) {
        dr.cwd = dos_parts(r, start.substr(r.size()));
        d->current = i;
        pass = 2;
        break;
      }
    }
  return *d;
}

// ---- DOS names --------------------------------------------------------------------------

bool dos_char(unsigned char c) {
  if (c >= 128 || std::isalnum(c))
    return true;
  static const char extra[] = "!#$%&'()-@^_`{}~";
  for (const char *p = extra; *p; ++p)
    if (*p == static_cast<char>(c))
      return true;
  return false;
}

/// The host name as a DOS name if it is one (8.3, DOS's characters), upper case; else "".
std::string clean_name(const std::string &host) {
  if (host.empty() || host[0] == '.')
    return "";
  auto dot = host.find('.');
  std::string base = host.substr(0, dot), ext = dot == std::string::npos ? "" : host.substr(dot + 1);
  if (base.empty() || base.size() > 8 || ext.size() > 3 || ext.find('.') != std::string::npos ||
      (dot != std::string::npos && ext.empty()))
    return "";
  for (char c : base + ext)
    if (!dos_char(static_cast<unsigned char>(c)))
      return "";
  return upper(host);
}

std::string strip(const std::string &s) {
  std::string r;
  for (char c : s)
    if (dos_char(static_cast<unsigned char>(c)))
      r += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return r;
}

/// Short names for host names that are no DOS names: the first six characters of the name,
/// ~N and the first three of the last extension, N counting up until the name is free.
void assign_aliases(std::vector<Entry> &entries, std::size_t first) {
  auto taken = [&](const std::string &n) {
    for (const Entry &e : entries)
      if (e.dos == n)
        return true;
    return false;
  };
  for (std::size_t i = first; i < entries.size(); ++i) {
    Entry &e = entries[i];
    if (!e.dos.empty())
      continue;
    std::string name = e.host;
    while (!name.empty() && name[0] == '.')
      name.erase(0, 1);
    auto dot = name.rfind('.');
    std::string base = strip(dot == std::string::npos ? name : name.substr(0, dot));
    std::string ext = dot == std::string::npos ? "" : strip(name.substr(dot + 1)).substr(0, 3);
    if (base.empty()) {
      base = ext.empty() ? "FILE" : ext;
      ext.clear();
    }
    base = base.substr(0, 6);
    for (int n = 1; n < 1000000; ++n) {
      std::string tail = "~" + std::to_string(n);
      std::string b = base.substr(0, 8 - tail.size()) + tail;
      std::string full = ext.empty() ? b : b + "." + ext;
      if (!taken(full)) {
        e.dos = full;
        break;
      }
    }
  }
}

std::vector<std::string> dos_parts(const std::string &root, const std::string &rel) {
  std::vector<std::string> parts;
  std::string dir = root;
  std::size_t i = 0;
  while (i < rel.size()) {
    while (i < rel.size() && rel[i] == '/')
      ++i;
    std::size_t j = rel.find('/', i);
    if (j == std::string::npos)
      j = rel.size();
    if (j > i) {
      std::string host = rel.substr(i, j - i);
      std::string dos = upper(host);
      for (const Entry &e : list(dir, false))
        if (e.host == host) {
          dos = e.dos;
          break;
        }
      parts.push_back(dos);
      dir += (dir == "/" ? "" : "/") + host;
    }
    i = j;
  }
  return parts;
}

/// The host entry of `dir` that a DOS program means by `part`: as spelled if it exists, else
/// the first whose DOS name or host name is `part` without regard to case.
bool find_entry(const std::string &dir, const std::string &part, std::string &host,
                std::string &dos) {
  std::string direct = dir + (dir == "/" ? "" : "/") + part;
  struct stat st {};
  if (::lstat(direct.c_str(), &st) == 0) {
    host = part;
    dos = upper(part);
    std::string clean = clean_name(part);
    if (clean.empty()) {
      for (const Entry &e : list(dir, false))
        if (e.host == part) {
          dos = e.dos;
          break;
        }
    }
    return true;
  }
  std::vector<Entry> entries = list(dir, false);
  for (const Entry &e : entries)
    if (same_name(e.dos, part) || same_name(e.host, part)) {
      host = e.host;
      dos = e.dos;
      return true;
    }
  return false;
}

Resolved::Device device_of(const std::string &last) {
  std::string base = upper(last.substr(0, last.find('.')));
  if (base == "NUL")
    return Resolved::Device::Nul;
  if (base == "CON")
    return Resolved::Device::Con;
  if (base == "PRN" || base == "LPT1" || base == "LPT2" || base == "LPT3")
    return Resolved::Device::Prn;
  return Resolved::Device::None;
}

/// A host (Unix) path: as spelled if it exists, else each part looked up as DOS would.
std::string host_lookup(const std::string &path) {
  struct stat st {};
  if (path.empty() || ::lstat(path.c_str(), &st) == 0)
    return path;
  std::string out;
  std::size_t i = 0;
  if (path[0] == '/') {
    out = "/";
    i = 1;
  }
  while (i <= path.size()) {
    std::size_t j = path.find('/', i);
    if (j == std::string::npos)
      j = path.size();
    std::string part = path.substr(i, j - i);
    if (!part.empty()) {
      std::string dir = out.empty() ? "." : out;
      std::string host, dos;
      if (part == "." || part == ".." || !find_entry(dir, part, host, dos))
        host = part;
      out += (out.empty() || out == "/" ? "" : "/") + host;
    }
    if (j == path.size())
      break;
    i = j + 1;
  }
  return out;
}

} // namespace

std::vector<Entry> list(const std::string &host_dir, bool dots) {
  std::vector<Entry> entries;
  DIR *d = opendir(host_dir.c_str());
  if (!d)
    return entries;
  std::vector<std::string> names;
  while (dirent *e = readdir(d)) {
    std::string n = e->d_name;
    if (n != "." && n != "..")
      names.push_back(n);
  }
  closedir(d);
  std::sort(names.begin(), names.end());
  if (dots)
    for (const char *n : {".", ".."}) {
      Entry e{n, n, {}};
      ::stat((host_dir + "/" + n).c_str(), &e.st);
      entries.push_back(e);
    }
  const std::size_t first = entries.size();
  for (const std::string &n : names) {
    Entry e{"", n, {}};
    if (::stat((host_dir + (host_dir == "/" ? "" : "/") + n).c_str(), &e.st) != 0)
      continue; // a dangling link
    entries.push_back(e);
  }
  // Clean names first, the first of equal ones (case ignored) keeps it, then the aliases.
  for (std::size_t i = first; i < entries.size(); ++i) {
    std::string c = clean_name(entries[i].host);
    bool dup = false;
    for (std::size_t k = first; k < i && !dup; ++k)
      dup = entries[k].dos == c;
    entries[i].dos = dup ? "" : c;
  }
  assign_aliases(entries, first);
  return entries;
}

std::uint8_t attributes(const std::string &host_path, const struct stat &st) {
  std::uint8_t a = 0;
  if (S_ISDIR(st.st_mode))
    a |= 0x10;
  else
    a |= 0x20;
  if ((st.st_mode & S_IWUSR) == 0)
    a |= 0x01; // DOS's read-only flag is the owner's missing write permission
  auto slash = host_path.rfind('/');
  std::string base = slash == std::string::npos ? host_path : host_path.substr(slash + 1);
  if (!base.empty() && base[0] == '.' && base != "." && base != "..")
    a |= 0x02;
  return a;
}

bool matches(std::string_view pattern, std::string_view name) {
  auto fcb = [](std::string_view s, bool wild, char out[11]) {
    std::fill(out, out + 11, ' ');
    std::size_t dot = s == "." || s == ".." ? std::string_view::npos : s.rfind('.');
    std::string_view base = s.substr(0, dot), ext = dot == std::string_view::npos ? "" : s.substr(dot + 1);
    auto fill = [wild](std::string_view part, char *dst, std::size_t n) {
      for (std::size_t i = 0; i < n && i < part.size(); ++i) {
        if (wild && part[i] == '*') {
          std::fill(dst + i, dst + n, '?');
          return;
        }
        dst[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(part[i])));
      }
    };
    fill(base, out, 8);
    fill(ext, out + 8, 3);
  };
  char p[11], n[11];
  fcb(pattern, true, p);
  fcb(name, false, n);
  for (int i = 0; i < 11; ++i)
    if (p[i] != '?' && p[i] != n[i])
      return false;
  return true;
}

std::int32_t dos_time(long long when) {
  std::time_t t = static_cast<std::time_t>(when);
  std::tm tm{};
  localtime_r(&t, &tm);
  int year = tm.tm_year + 1900 < 1980 ? 1980 : tm.tm_year + 1900;
  std::uint32_t date = (static_cast<std::uint32_t>(year - 1980) & 0x7F) << 9 |
                       static_cast<std::uint32_t>(tm.tm_mon + 1) << 5 |
                       static_cast<std::uint32_t>(tm.tm_mday);
  std::uint32_t time = static_cast<std::uint32_t>(tm.tm_hour) << 11 |
                       static_cast<std::uint32_t>(tm.tm_min) << 5 |
                       static_cast<std::uint32_t>(tm.tm_sec / 2);
  return static_cast<std::int32_t>(date << 16 | time);
}

Resolved resolve(std::string_view name) {
  Resolved r;
  std::string s(name);
  while (!s.empty() && s.back() == ' ')
    s.pop_back();
  const bool drive_given =
      s.size() >= 2 && s[1] == ':' && std::isalpha(static_cast<unsigned char>(s[0]));
  Drives &ds = drives();
  if (!drive_given && !s.empty() && s[0] == '/' && s.find('\\') == std::string::npos) {
    r.host = host_lookup(s); // a host path
    r.exists = ::access(r.host.c_str(), F_OK) == 0;
    return r;
  }
  if (!drive_given && !ds.host_cwd.empty()) {
    // The program changed to a host folder: a relative name is relative to it.
    std::string rel = s;
    for (char &c : rel)
      if (c == '\\')
        c = '/';
    r.host = host_lookup(rel.empty() ? "." : rel);
    r.exists = ::access(r.host.c_str(), F_OK) == 0;
    return r;
  }
  int d = drive_given ? std::toupper(static_cast<unsigned char>(s[0])) - 'A' : ds.current;
  std::string rest = drive_given ? s.substr(2) : s;
  r.drive = d;
  const Drive &dr = ds.drive[static_cast<std::size_t>(d)];
  if (dr.root.empty()) {
    r.error = kPathNotFound;
    r.dos = std::string(1, static_cast<char>('A' + d)) + ":\\";
    return r;
  }
  for (char &c : rest)
    if (c == '/')
      c = '\\'; // DOS takes both
  std::vector<std::string> parts;
  if (rest.empty() || rest[0] != '\\')
    parts = dr.cwd;
  std::size_t i = 0;
  while (i <= rest.size()) {
    std::size_t j = rest.find('\\', i);
    if (j == std::string::npos)
      j = rest.size();
    std::string part = rest.substr(i, j - i);
    if (part == "..") {
      if (!parts.empty())
        parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    if (j == rest.size())
      break;
    i = j + 1;
  }
  if (!parts.empty()) {
    Resolved::Device dev = device_of(parts.back());
    if (dev != Resolved::Device::None && parts.back().find('.') == std::string::npos) {
      r.device = dev;
      r.host = dev == Resolved::Device::Nul ? "/dev/null" : "";
      r.exists = true;
      r.dos = upper(parts.back());
      return r;
    }
  }
  std::string host = dr.root;
  std::string dos = std::string(1, static_cast<char>('A' + d)) + ":";
  r.exists = true;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    std::string h, n;
    if (find_entry(host, parts[k], h, n)) {
      host += (host == "/" ? "" : "/") + h;
      dos += "\\" + n;
      if (k + 1 < parts.size() && !is_dir(host)) {
        r.error = kPathNotFound;
        return r;
      }
      continue;
    }
    if (k + 1 < parts.size()) {
      r.error = kPathNotFound; // a folder of the path is missing
      return r;
    }
    host += (host == "/" ? "" : "/") + parts[k]; // a new name, as spelled
    dos += "\\" + upper(parts[k]);
    r.exists = false;
  }
  if (parts.empty())
    dos += "\\";
  r.host = host;
  r.dos = dos;
  return r;
}

int current_drive() { return drives().current; }

void reset_for_tests() { drives() = Drives{}; }

bool mapped(int drive) {
  return drive >= 0 && drive < 26 && !drives().drive[static_cast<std::size_t>(drive)].root.empty();
}

std::string root(int drive) {
  return mapped(drive) ? drives().drive[static_cast<std::size_t>(drive)].root : std::string();
}

std::string get_dir(int drive) {
  Drives &ds = drives();
  if (drive == 0 && !ds.host_cwd.empty())
    return ds.host_cwd;
  int d = drive == 0 ? ds.current : drive - 1;
  if (d < 0 || d >= 26)
    d = ds.current;
  std::string s = std::string(1, static_cast<char>('A' + d)) + ":\\";
  const Drive &dr = ds.drive[static_cast<std::size_t>(d)];
  for (std::size_t i = 0; i < dr.cwd.size(); ++i)
    s += (i ? "\\" : "") + dr.cwd[i];
  return s;
}

bool select_drive(int drive) {
  if (!mapped(drive))
    return false;
  Drives &ds = drives();
  ds.current = drive;
  ds.host_cwd.clear();
  Resolved r = resolve(get_dir(drive + 1));
  if (r.error == 0)
    (void)!::chdir(r.host.c_str());
  return true;
}

int change_dir(std::string_view path) {
  Drives &ds = drives();
  std::string s(path);
  const bool drive_given =
      s.size() >= 2 && s[1] == ':' && std::isalpha(static_cast<unsigned char>(s[0]));
  if (drive_given && !mapped(std::toupper(static_cast<unsigned char>(s[0])) - 'A'))
    return kInvalidDrive;
  Resolved r = resolve(s);
  if (r.error != 0)
    return r.error;
  if (!r.exists || !is_dir(r.host))
    return kPathNotFound;
  if (r.drive < 0) {
    // A host folder: inside a drive's folder it is that drive's directory; elsewhere the
    // program leaves the drives (GetDir gives the host path).
    std::string c = canonical(r.host);
    for (int i = 0; i < 26; ++i) {
      const std::string &rt = ds.drive[static_cast<std::size_t>(i)].root;
      if (rt.empty())
        continue;
      if (c == rt || (c.size() > rt.size() && c.compare(0, rt.size(), rt) == 0 &&
                      (rt == "/" || c[rt.size()] == '/'))) {
        ds.drive[static_cast<std::size_t>(i)].cwd = dos_parts(rt, c.substr(rt.size()));
        ds.current = i;
        ds.host_cwd.clear();
        return ::chdir(c.c_str()) == 0 ? 0 : kPathNotFound;
      }
    }
    if (::chdir(c.c_str()) != 0)
      return kPathNotFound;
    ds.host_cwd = c;
    return 0;
  }
  Drive &dr = ds.drive[static_cast<std::size_t>(r.drive)];
  dr.cwd.clear();
  // r.dos is "X:\A\B": its parts are the new directory (DOS names)
  std::size_t i = 3;
  while (i < r.dos.size()) {
    std::size_t j = r.dos.find('\\', i);
    if (j == std::string::npos)
      j = r.dos.size();
    if (j > i)
      dr.cwd.push_back(r.dos.substr(i, j - i));
    i = j + 1;
  }
  // TP's ChDir with a drive letter also makes that drive current.
  if (drive_given || r.drive == ds.current) {
    ds.current = r.drive;
    ds.host_cwd.clear();
    (void)!::chdir(r.host.c_str());
  }
  return 0;
}

std::string expand(std::string_view path) {
  Resolved r = resolve(path);
  if (r.drive < 0) {
    // a host path: absolute, without . and ..
    std::string p = r.host[0] == '/' ? r.host : get_dir(0) + "/" + r.host;
    std::vector<std::string> parts;
    std::size_t i = 0;
    while (i <= p.size()) {
      std::size_t j = p.find('/', i);
      if (j == std::string::npos)
        j = p.size();
      std::string part = p.substr(i, j - i);
      if (part == "..") {
        if (!parts.empty())
          parts.pop_back();
      } else if (!part.empty() && part != ".") {
        parts.push_back(part);
      }
      i = j + 1;
    }
    std::string out;
    for (const std::string &part : parts)
      out += "/" + part;
    return out.empty() ? "/" : out;
  }
  if (r.error != 0) {
    // A missing folder: expand the text alone, as TP's FExpand does without the disk.
    return r.dos.empty() ? upper(path) : r.dos;
  }
  return r.dos;
}

int find(std::string_view pattern, std::uint8_t attr, std::vector<Found> &out) {
  std::string p(pattern);
  auto cut = p.find_last_of("\\/:");
  std::string dir = cut == std::string::npos ? "" : p.substr(0, cut + 1);
  std::string mask = cut == std::string::npos ? p : p.substr(cut + 1);
  if (mask.empty())
    mask = "*.*";
  Resolved r = resolve(dir.empty() ? "." : dir);
  if (r.error != 0 || !r.exists || !is_dir(r.host))
    return kPathNotFound;
  const bool at_root = r.drive >= 0 ? r.dos.size() == 3 : r.host == "/";
  for (const Entry &e : list(r.host, !at_root)) {
    if (!matches(mask, e.dos))
      continue;
    std::string path = r.host + (r.host == "/" ? "" : "/") + e.host;
    std::uint8_t a = e.dos == "." || e.dos == ".." ? 0x10 : attributes(path, e.st);
    // Normal files always match; directories and hidden files only when asked for.
    if ((a & 0x10) && !(attr & 0x10))
      continue;
    if ((a & 0x02) && !(attr & 0x02))
      continue;
    long long size = S_ISDIR(e.st.st_mode) ? 0 : static_cast<long long>(e.st.st_size);
    out.push_back({e.dos, a, dos_time(e.st.st_mtime),
                   static_cast<std::int32_t>(size > 0x7FFFFFFF ? 0x7FFFFFFF : size)});
  }
  return out.empty() ? kNoMoreFiles : 0;
}

bool disk_space(int drive, unsigned long long &free, unsigned long long &total) {
  int d = drive == 0 ? current_drive() : drive - 1;
  if (!mapped(d))
    return false;
  struct statvfs v {};
  if (statvfs(root(d).c_str(), &v) != 0)
    return false;
  free = static_cast<unsigned long long>(v.f_bavail) * v.f_frsize;
  total = static_cast<unsigned long long>(v.f_blocks) * v.f_frsize;
  return true;
}

} // namespace pas::pc::drives
