// DOS's int $21 services that legacy programs call most, on the host through the drive
// mapping (drives.hpp): console characters and strings, date and time, version 5.00, drives
// and directories, disk free space, file attributes and times, FindFirst/FindNext in the DTA,
// files by handle (create, open, read, write, seek, close, delete, rename), the PSP, program
// exit. Errors are DOS's: carry set and the error code in AX. A function not listed below
// stops the program with "int $21 function $xx is not emulated".
#include "drives.hpp"
#include "machine.hpp"

#include "../fileio.hpp"
#include "../state.hpp"

#include <roopl/rt/text.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <map>
#include <sys/stat.h>
#include <sys/time.h>
#include <unistd.h>
#include <vector>

namespace pas::pc {

namespace {

constexpr int kMaxHandles = 20; // DOS's FILES=20 per program

struct DosState {
  int fds[kMaxHandles];      // host descriptor per handle, -1 free
  std::uint16_t dta_seg = kPspSeg, dta_ofs = 0x80;
  std::map<std::uint32_t, std::vector<drives::Found>> searches;
  std::uint32_t next_search = 1;
  bool cbreak = true;
  DosState() {
    for (int &fd : fds)
      fd = -1;
    for (int i = 0; i < 3; ++i)
      fds[i] = i;
  }
};
DosState &dos() {
  static auto *s = new DosState{};
  return *s;
}

void ok(Regs &r) { r.flags = static_cast<std::uint16_t>(r.flags & ~kCarry); }
void error(Regs &r, int code) {
  r.flags = static_cast<std::uint16_t>(r.flags | kCarry);
  r.ax = static_cast<std::uint16_t>(code);
}

int errno_code() {
  switch (errno) {
  case ENOENT: return drives::kFileNotFound;
  case ENOTDIR: return drives::kPathNotFound;
  case EMFILE:
  case ENFILE: return 4;
  case EBADF: return 6;
  default: return drives::kAccessDenied;
  }
}

/// The ASCIIZ string at seg:ofs (at most `max` characters).
std::string asciiz(std::uint16_t seg, std::uint16_t ofs, Loc loc, std::size_t max = 128) {
  std::string s;
  for (std::size_t i = 0; i < max; ++i) {
    char c = *static_cast<const char *>(buffer(seg, static_cast<std::uint16_t>(ofs + i), 1, loc));
    if (!c)
      break;
    s += c;
  }
  return s;
}

/// Console output through the program's standard output (and Crt when it is used).
void console(const char *p, std::size_t n) {
  IOArg out(Output);
  detail::write_raw(out, p, n);
  detail::in_out_res() = 0;
}

std::uint8_t console_key(bool echo) {
  screen::render();
  std::uint16_t k = keyboard::read();
  auto ch = static_cast<std::uint8_t>(k & 0xFF);
  if (echo && ch) {
    char c = static_cast<char>(ch);
    console(&c, 1);
  }
  return ch;
}

int handle_fd(std::uint16_t h) {
  return h < kMaxHandles ? dos().fds[h] : -1;
}

int new_handle(int fd) {
  for (int h = 5; h < kMaxHandles; ++h)
    if (dos().fds[h] < 0) {
      dos().fds[h] = fd;
      return h;
    }
  return -1;
}

void fill_dta(const drives::Found &f, std::uint32_t id, Loc loc) {
  auto *d = static_cast<std::uint8_t *>(buffer(dos().dta_seg, dos().dta_ofs, 43, loc));
  std::memset(d, 0, 21);
  for (int i = 0; i < 4; ++i)
    d[i] = static_cast<std::uint8_t>(id >> (8 * i)); // the search's state, in the reserved part
  d[21] = f.attr;
  auto t = static_cast<std::uint32_t>(f.time);
  d[22] = static_cast<std::uint8_t>(t);
  d[23] = static_cast<std::uint8_t>(t >> 8);
  d[24] = static_cast<std::uint8_t>(t >> 16);
  d[25] = static_cast<std::uint8_t>(t >> 24);
  auto s = static_cast<std::uint32_t>(f.size);
  for (int i = 0; i < 4; ++i)
    d[26 + i] = static_cast<std::uint8_t>(s >> (8 * i));
  std::memset(d + 30, 0, 13);
  std::memcpy(d + 30, f.name.data(), f.name.size() < 12 ? f.name.size() : 12);
}

void find_next(Regs &r, Loc loc) {
  auto *d = static_cast<std::uint8_t *>(buffer(dos().dta_seg, dos().dta_ofs, 43, loc));
  std::uint32_t id = d[0] | d[1] << 8 | d[2] << 16 | static_cast<std::uint32_t>(d[3]) << 24;
  auto it = dos().searches.find(id);
  if (it == dos().searches.end() || it->second.empty()) {
    if (it != dos().searches.end())
      dos().searches.erase(it);
    error(r, drives::kNoMoreFiles);
    return;
  }
  drives::Found f = it->second.front();
  it->second.erase(it->second.begin());
  fill_dta(f, id, loc);
  ok(r);
}

} // namespace

void int21(Regs &r, Loc loc) {
  const std::uint8_t ah = hi(r.ax), al = lo(r.ax);
  DosState &st = dos();
  switch (ah) {
  case 0x01: // read a key with echo
    set_lo(r.ax, console_key(true));
    return;
  case 0x02: { // write the character DL
    char c = static_cast<char>(lo(r.dx));
    console(&c, 1);
    return;
  }
  case 0x06: // direct console: DL = FFh reads (ZF set when none), else writes DL
    if (lo(r.dx) == 0xFF) {
      if (keyboard::available()) {
        set_lo(r.ax, console_key(false));
        r.flags = static_cast<std::uint16_t>(r.flags & ~kZero);
      } else {
        set_lo(r.ax, 0);
        r.flags = static_cast<std::uint16_t>(r.flags | kZero);
      }
    } else {
      char c = static_cast<char>(lo(r.dx));
      console(&c, 1);
    }
    return;
  case 0x07:
  case 0x08: // read a key without echo
    set_lo(r.ax, console_key(false));
    return;
  case 0x09: { // write the '$'-terminated string at DS:DX
    std::string s;
    for (std::uint32_t i = 0; i < 65535; ++i) {
      char c = *static_cast<const char *>(buffer(r.ds, static_cast<std::uint16_t>(r.dx + i), 1, loc));
      if (c == '$')
        break;
      s += c;
    }
    console(s.data(), s.size());
    set_lo(r.ax, '$');
    return;
  }
  case 0x0B: // console input status
    set_lo(r.ax, keyboard::available() ? 0xFF : 0x00);
    return;
  case 0x0E: // select drive DL (0 = A:); AL = the number of drive letters
    drives::select_drive(lo(r.dx));
    set_lo(r.ax, 26);
    return;
  case 0x19: // the current drive
    set_lo(r.ax, static_cast<std::uint8_t>(drives::current_drive()));
    return;
  case 0x1A: // set the disk transfer area to DS:DX
    st.dta_seg = r.ds;
    st.dta_ofs = r.dx;
    return;
  case 0x25: // set vector AL to DS:DX
    set_vector(al, pointer_to(r.ds, r.dx), loc);
    return;
  case 0x2A: { // date: CX year, DH month, DL day, AL day of the week
    std::time_t now = std::time(nullptr);
    std::tm t{};
    localtime_r(&now, &t);
    r.cx = static_cast<std::uint16_t>(t.tm_year + 1900);
    r.dx = static_cast<std::uint16_t>((t.tm_mon + 1) << 8 | t.tm_mday);
    set_lo(r.ax, static_cast<std::uint8_t>(t.tm_wday));
    return;
  }
  case 0x2B: // set the date: checked, but the host's clock is not the program's to set
    set_lo(r.ax, r.cx >= 1980 && r.cx <= 2099 && hi(r.dx) >= 1 && hi(r.dx) <= 12 &&
                         lo(r.dx) >= 1 && lo(r.dx) <= 31
                     ? 0x00
                     : 0xFF);
    return;
  case 0x2C: { // time: CH hour, CL minute, DH second, DL hundredths
    timeval tv{};
    gettimeofday(&tv, nullptr);
    std::time_t now = tv.tv_sec;
    std::tm t{};
    localtime_r(&now, &t);
    r.cx = static_cast<std::uint16_t>(t.tm_hour << 8 | t.tm_min);
    r.dx = static_cast<std::uint16_t>(t.tm_sec << 8 | static_cast<int>(tv.tv_usec / 10000));
    return;
  }
  case 0x2D: // set the time: checked only (see $2B)
    set_lo(r.ax, hi(r.cx) < 24 && lo(r.cx) < 60 && hi(r.dx) < 60 && lo(r.dx) < 100 ? 0x00 : 0xFF);
    return;
  case 0x2F: // get the disk transfer area: ES:BX
    r.es = st.dta_seg;
    r.bx = st.dta_ofs;
    return;
  case 0x30: // DOS 5.00
    r.ax = 0x0005;
    r.bx = 0;
    r.cx = 0;
    return;
  case 0x33: // Ctrl-Break checking: AL = 0 get (DL), 1 set
    if (al == 0)
      set_lo(r.dx, st.cbreak ? 1 : 0);
    else if (al == 1)
      st.cbreak = lo(r.dx) != 0;
    else
      break;
    return;
  case 0x35: { // get vector AL: ES:BX
    void *p = nullptr;
    get_vector(al, p);
    std::uint32_t v = peek32(4u * al);
    r.es = static_cast<std::uint16_t>(v >> 16);
    r.bx = static_cast<std::uint16_t>(v);
    return;
  }
  case 0x36: { // free space of drive DL (0 = current): AX sectors per cluster, BX free
               // clusters, CX bytes per sector, DX clusters (a FAT16 disk of at most 2 GB)
    unsigned long long free = 0, total = 0;
    if (!drives::disk_space(lo(r.dx), free, total)) {
      r.ax = 0xFFFF;
      return;
    }
    const unsigned long long cluster = 64 * 512;
    auto clusters = [cluster](unsigned long long b) {
      unsigned long long c = b / cluster;
      return static_cast<std::uint16_t>(c > 0xFFFF ? 0xFFFF : c);
    };
    r.ax = 64;
    r.bx = clusters(free);
    r.cx = 512;
    r.dx = clusters(total);
    return;
  }
  case 0x39: // make, remove, change directory DS:DX
  case 0x3A:
  case 0x3B: {
    std::string name = asciiz(r.ds, r.dx, loc);
    if (ah == 0x3B) {
      int e = drives::change_dir(name);
      if (e == drives::kInvalidDrive)
        e = drives::kPathNotFound;
      if (e)
        error(r, e);
      else
        ok(r);
      return;
    }
    drives::Resolved p = drives::resolve(name);
    if (p.error) {
      error(r, p.error);
      return;
    }
    if (ah == 0x3A && p.host == drives::resolve(".").host) {
      error(r, drives::kCurrentDirectory);
      return;
    }
    int rc = ah == 0x39 ? ::mkdir(p.host.c_str(), 0777) : ::rmdir(p.host.c_str());
    if (rc != 0)
      error(r, errno == ENOENT ? drives::kPathNotFound : drives::kAccessDenied);
    else
      ok(r);
    return;
  }
  case 0x3C:   // create DS:DX
  case 0x3D: { // open DS:DX, AL access: 0 read, 1 write, 2 both
    drives::Resolved p = drives::resolve(asciiz(r.ds, r.dx, loc));
    if (p.error) {
      error(r, p.error);
      return;
    }
    int flags = ah == 0x3C ? O_RDWR | O_CREAT | O_TRUNC
                           : ((al & 3) == 0 ? O_RDONLY : (al & 3) == 1 ? O_WRONLY : O_RDWR);
    int fd = -1;
    if (p.device == drives::Resolved::Device::Con)
      fd = dup((flags & O_ACCMODE) == O_RDONLY ? 0 : 1);
    else
      fd = ::open(p.device == drives::Resolved::Device::Nul ? "/dev/null" : p.host.c_str(),
                  flags | O_CLOEXEC, 0666);
    if (fd < 0) {
      error(r, errno_code());
      return;
    }
    if (ah == 0x3C && (r.cx & 1))
      ::fchmod(fd, 0444);
    int h = new_handle(fd);
    if (h < 0) {
      ::close(fd);
      error(r, 4); // too many open files
      return;
    }
    r.ax = static_cast<std::uint16_t>(h);
    ok(r);
    return;
  }
  case 0x3E: { // close handle BX
    int fd = handle_fd(r.bx);
    if (fd < 0) {
      error(r, 6);
      return;
    }
    if (r.bx > 2)
      ::close(fd);
    st.fds[r.bx] = -1;
    ok(r);
    return;
  }
  case 0x3F: { // read CX bytes from handle BX into DS:DX
    int fd = handle_fd(r.bx);
    if (fd < 0) {
      error(r, 6);
      return;
    }
    void *buf = buffer(r.ds, r.dx, r.cx ? r.cx : 1, loc);
    if (fd == 0) {
      // standard input: through stdio, which Read and Readln share
      std::size_t n = r.cx ? std::fread(buf, 1, r.cx, stdin) : 0;
      r.ax = static_cast<std::uint16_t>(n);
      ok(r);
      return;
    }
    ssize_t n = ::read(fd, buf, r.cx);
    if (n < 0) {
      error(r, errno_code());
      return;
    }
    r.ax = static_cast<std::uint16_t>(n);
    ok(r);
    return;
  }
  case 0x40: { // write CX bytes from DS:DX to handle BX (CX = 0 truncates there)
    int fd = handle_fd(r.bx);
    if (fd < 0) {
      error(r, 6);
      return;
    }
    const void *buf = buffer(r.ds, r.dx, r.cx ? r.cx : 1, loc);
    if (fd == 1) {
      console(static_cast<const char *>(buf), r.cx);
      r.ax = r.cx;
      ok(r);
      return;
    }
    if (fd == 2)
      std::fflush(stderr);
    if (r.cx == 0) {
      off_t at = ::lseek(fd, 0, SEEK_CUR);
      if (at >= 0 && ::ftruncate(fd, at) == 0) {
        r.ax = 0;
        ok(r);
      } else {
        error(r, drives::kAccessDenied);
      }
      return;
    }
    ssize_t n = ::write(fd, buf, r.cx);
    if (n < 0) {
      error(r, errno_code());
      return;
    }
    r.ax = static_cast<std::uint16_t>(n);
    ok(r);
    return;
  }
  case 0x41: { // delete DS:DX
    drives::Resolved p = drives::resolve(asciiz(r.ds, r.dx, loc));
    if (p.error) {
      error(r, p.error);
      return;
    }
    if (::unlink(p.host.c_str()) != 0)
      error(r, errno_code());
    else
      ok(r);
    return;
  }
  case 0x42: { // move the pointer of handle BX by CX:DX from AL (0 start, 1 here, 2 end)
    int fd = handle_fd(r.bx);
    if (fd < 0 || al > 2) {
      error(r, fd < 0 ? 6 : 1);
      return;
    }
    auto offset = static_cast<std::int32_t>(static_cast<std::uint32_t>(r.cx) << 16 | r.dx);
    off_t at = ::lseek(fd, offset, al == 0 ? SEEK_SET : al == 1 ? SEEK_CUR : SEEK_END);
    if (at < 0) {
      error(r, 25); // seek error
      return;
    }
    r.dx = static_cast<std::uint16_t>(static_cast<std::uint32_t>(at) >> 16);
    r.ax = static_cast<std::uint16_t>(at);
    ok(r);
    return;
  }
  case 0x43: { // attributes of DS:DX: AL = 0 get (CX), 1 set
    drives::Resolved p = drives::resolve(asciiz(r.ds, r.dx, loc));
    struct stat s {};
    if (p.error || ::stat(p.host.c_str(), &s) != 0) {
      error(r, p.error ? p.error : errno_code());
      return;
    }
    if (al == 0) {
      r.cx = drives::attributes(p.host, s);
    } else if (al == 1) {
      mode_t m = s.st_mode & 07777;
      m = (r.cx & 1) ? (m & ~static_cast<mode_t>(0222)) : (m | S_IWUSR);
      if (::chmod(p.host.c_str(), m) != 0) {
        error(r, drives::kAccessDenied);
        return;
      }
    } else {
      break;
    }
    ok(r);
    return;
  }
  case 0x44: // IOCTL: AL = 0 device information of handle BX
    if (al == 0) {
      int fd = handle_fd(r.bx);
      if (fd < 0) {
        error(r, 6);
        return;
      }
      // a character device (the console: bit 7, and bits 0/1 for standard input/output) or
      // a file on drive C:
      if (isatty(fd))
        r.dx = static_cast<std::uint16_t>(0x80C0 | (fd == 0 ? 1 : 0) | (fd == 1 ? 2 : 0));
      else
        r.dx = 0x0002;
      ok(r);
      return;
    }
    break;
  case 0x47: { // the current directory of drive DL (0 = current) into DS:SI, 64 bytes, without
               // drive and leading backslash
    const int d = lo(r.dx);
    if (d != 0 && !drives::mapped(d - 1)) {
      error(r, drives::kInvalidDrive);
      return;
    }
    std::string dir = drives::get_dir(d);
    dir = dir.size() >= 3 && dir[1] == ':' ? dir.substr(3) : dir;
    auto *buf = static_cast<char *>(buffer(r.ds, r.si, 64, loc));
    std::memset(buf, 0, 64);
    std::memcpy(buf, dir.data(), dir.size() < 63 ? dir.size() : 63);
    r.ax = 0x0100;
    ok(r);
    return;
  }
  case 0x4C: // exit with return code AL
    Halt(al);
  case 0x4E: { // find first DS:DX with attributes CX, into the DTA
    std::vector<drives::Found> found;
    int e = drives::find(asciiz(r.ds, r.dx, loc), static_cast<std::uint8_t>(r.cx), found);
    if (e) {
      error(r, e == drives::kNoMoreFiles ? drives::kFileNotFound : e);
      return;
    }
    std::uint32_t id = st.next_search++;
    st.searches[id] = std::move(found);
    auto *d = static_cast<std::uint8_t *>(buffer(st.dta_seg, st.dta_ofs, 43, loc));
    for (int i = 0; i < 4; ++i)
      d[i] = static_cast<std::uint8_t>(id >> (8 * i));
    find_next(r, loc);
    return;
  }
  case 0x4F: // find next
    find_next(r, loc);
    return;
  case 0x56: { // rename DS:DX to ES:DI
    drives::Resolved from = drives::resolve(asciiz(r.ds, r.dx, loc));
    drives::Resolved to = drives::resolve(asciiz(r.es, r.di, loc));
    if (from.error || to.error) {
      error(r, drives::kPathNotFound);
      return;
    }
    if (to.exists) {
      error(r, drives::kAccessDenied);
      return;
    }
    if (std::rename(from.host.c_str(), to.host.c_str()) != 0)
      error(r, errno_code());
    else
      ok(r);
    return;
  }
  case 0x57: { // the time of handle BX: AL = 0 get (CX time, DX date), 1 set
    int fd = handle_fd(r.bx);
    struct stat s {};
    if (fd < 0 || ::fstat(fd, &s) != 0) {
      error(r, 6);
      return;
    }
    if (al == 0) {
      auto t = static_cast<std::uint32_t>(drives::dos_time(s.st_mtime));
      r.cx = static_cast<std::uint16_t>(t);
      r.dx = static_cast<std::uint16_t>(t >> 16);
    } else if (al == 1) {
      std::tm t{};
      t.tm_year = (r.dx >> 9) + 80;
      t.tm_mon = ((r.dx >> 5) & 15) - 1;
      t.tm_mday = r.dx & 31;
      t.tm_hour = r.cx >> 11;
      t.tm_min = (r.cx >> 5) & 63;
      t.tm_sec = (r.cx & 31) * 2;
      t.tm_isdst = -1;
      timespec ts[2] = {{std::mktime(&t), 0}, {std::mktime(&t), 0}};
      if (::futimens(fd, ts) != 0) {
        error(r, drives::kAccessDenied);
        return;
      }
    } else {
      break;
    }
    ok(r);
    return;
  }
  case 0x62: // the PSP's segment
    r.bx = PrefixSeg();
    return;
  default:
    break;
  }
  not_emulated(0x21, ah, loc);
}

} // namespace pas::pc
