// The PC's real-mode memory: one buffer for linear addresses 0 .. 10FFEFh, of which these
// regions are modelled (the rest is inaccessible: its pages are mapped with no access, and
// Mem or `absolute` there is run-time error 216):
//   00000-005FF  interrupt vectors, BIOS data area, DOS's communication area
//   06000-0DFFF  the program's environment block (segment 0600h, 32 KB as DOS's at most)
//   0F000-0F0FF  the program segment prefix (PrefixSeg = 0F00h)
//   B0000-B7FFF  the monochrome text screen;  B8000-BFFFF  the colour text screen
//   F0000-FFFFF  the ROM BIOS (its date and model byte)
// Native variables have segment:offset pairs of their own (segments.cpp); Mem on such a pair
// reaches the variable. The I/O ports are latches (Port/PortW).
#include "machine.hpp"

#include "../state.hpp"

#include <roopl/rt/pcmem.hpp>

#include <cstdlib>
#include <cstring>
#include <ctime>
#include <sys/mman.h>

extern char **environ;

namespace pas::pc {

namespace {

struct Region {
  std::uint32_t lo, hi; // [lo, hi)
  const char *name;
};
constexpr Region kRegions[] = {
    {0x00000, 0x00400, "the interrupt vector table"},
    {0x00400, 0x00500, "the BIOS data area"},
    {0x00500, 0x00600, "DOS's communication area"},
    {0x06000, 0x0E000, "the environment block"},
    {0x0F000, 0x0F100, "the program segment prefix"},
    {0xB0000, 0xB8000, "the monochrome text screen"},
    {0xB8000, 0xC0000, "the colour text screen"},
    {0xF0000, 0x100000, "the ROM BIOS"},
};

constexpr std::uint32_t kPage = 4096;

void init_bios_data(std::uint8_t *m) {
  poke16(kBdaEquipment, 0x0022); // a math coprocessor, 80x25 colour, no diskette drive
  poke16(kBdaMemoryKb, 640);
  m[kBdaKbdFlags] = 0x20; // NumLock on, as most BIOSes leave it
  poke16(kBdaKbdHead, 0x1E);
  poke16(kBdaKbdTail, 0x1E);
  poke16(0x480, 0x1E); // the keyboard buffer's start and end offsets
  poke16(0x482, 0x3E);
  m[kBdaVideoMode] = 3;
  poke16(kBdaColumns, 80);
  poke16(kBdaPageSize, 4096);
  poke16(kBdaPageStart, 0);
  poke16(kBdaCursorShape, 0x0607); // start line 6, end line 7
  m[kBdaActivePage] = 0;
  poke16(kBdaCrtcPort, 0x3D4);
  m[0x465] = 0x29; // CRT mode select register
  m[0x466] = 0x30; // palette
  m[kBdaRows] = 24;
  poke16(0x485, 16); // character height
  m[0x487] = 0x60;   // EGA/VGA: 256 KB, cursor emulation
  m[0x488] = 0x09;
  m[0x489] = 0x11; // VGA: 400 lines
  // The ROM BIOS: its release date and the model byte of an AT.
  std::memcpy(m + 0xFFFF5, "01/10/92", 8);
  m[0xFFFFE] = 0xFC;
}

std::uint8_t *create() {
  void *p = mmap(nullptr, kMemorySize, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) {
    // Without the guard pages: a plain zeroed buffer still keeps every access inside it.
    p = std::calloc(1, kMemorySize);
    if (!p)
      std::abort();
  } else {
    auto *m = static_cast<std::uint8_t *>(p);
    for (const Region &r : kRegions) {
      std::uint32_t lo = r.lo / kPage * kPage, hi = (r.hi + kPage - 1) / kPage * kPage;
      mprotect(m + lo, hi - lo, PROT_READ | PROT_WRITE);
    }
  }
  auto *m = static_cast<std::uint8_t *>(p);
  // Both text screens start blank (light grey on black).
  for (std::uint32_t a = 0xB0000; a < 0xC0000; a += 2) {
    m[a] = ' ';
    m[a + 1] = 0x07;
  }
  return m;
}

/// The I/O ports: what was written last, per port.
struct Ports {
  std::uint8_t latch[65536] = {};
  unsigned status_reads = 0;
};
Ports &ports() {
  static Ports *p = new Ports{}; // never destroyed: ports may be read during exit
  return *p;
}

} // namespace

namespace {
bool created = false;
} // namespace

bool memory_exists() { return created; }

std::uint8_t *memory() {
  static std::uint8_t *m = [] {
    std::uint8_t *b = create();
    return b;
  }();
  if (!created) {
    created = true; // before the calls below, which use memory()
    init_bios_data(m);
    init_vectors();
    const auto &st = detail::system_state();
    fill_program_areas(st.argc, st.argv);
  }
  return m;
}

bool modelled(std::uint32_t linear, std::uint32_t size) {
  for (const Region &r : kRegions)
    if (linear >= r.lo && linear < r.hi)
      return size <= r.hi - linear ||
             // the two text screens and the vectors-BIOS-DOS areas are contiguous
             modelled(r.hi, size - (r.hi - linear));
  return false;
}

const char *region_name(std::uint32_t linear) {
  for (const Region &r : kRegions)
    if (linear >= r.lo && linear < r.hi)
      return r.name;
  return "memory the machine does not model";
}

std::uint16_t peek16(std::uint32_t a) {
  const std::uint8_t *m = memory();
  return static_cast<std::uint16_t>(m[a] | m[a + 1] << 8);
}
std::uint32_t peek32(std::uint32_t a) {
  return peek16(a) | static_cast<std::uint32_t>(peek16(a + 2)) << 16;
}
void poke16(std::uint32_t a, std::uint16_t v) {
  std::uint8_t *m = memory();
  m[a] = static_cast<std::uint8_t>(v);
  m[a + 1] = static_cast<std::uint8_t>(v >> 8);
}
void poke32(std::uint32_t a, std::uint32_t v) {
  poke16(a, static_cast<std::uint16_t>(v));
  poke16(a + 2, static_cast<std::uint16_t>(v >> 16));
}

void fill_program_areas(int argc, char **argv) {
  std::uint8_t *m = memory();
  // The environment block: VAR=VALUE strings, an empty one, a word 1 and the program's path.
  std::uint32_t env = kEnvSeg * 16u, end = env + 0x8000;
  std::uint32_t at = env;
  for (char **e = environ; e && *e; ++e) {
    std::size_t n = std::strlen(*e);
    if (at + n + 1 >= end - 80)
      break; // DOS's environment was at most 32 KB: the rest is left out
    std::memcpy(m + at, *e, n + 1);
    at += static_cast<std::uint32_t>(n + 1);
  }
  m[at++] = 0;
  poke16(at, 1);
  at += 2;
  const char *path = argc > 0 && argv && argv[0] ? argv[0] : "";
  std::size_t n = std::strlen(path);
  if (n > end - at - 1)
    n = end - at - 1;
  std::memcpy(m + at, path, n);
  m[at + n] = 0;
  // The PSP: int 20h at 0, the top of memory at 2, the environment's segment at 2Ch, the
  // command tail (length, the arguments separated by blanks, CR) at 80h.
  std::uint32_t psp = kPspSeg * 16u;
  m[psp] = 0xCD;
  m[psp + 1] = 0x20;
  poke16(psp + 2, 0xA000);
  poke16(psp + 0x2C, kEnvSeg);
  std::string tail;
  for (int i = 1; i < argc; ++i) {
    tail += ' ';
    tail += argv[i];
  }
  if (tail.size() > 126)
    tail.resize(126);
  m[psp + 0x80] = static_cast<std::uint8_t>(tail.size());
  std::memcpy(m + psp + 0x81, tail.data(), tail.size());
  m[psp + 0x81 + tail.size()] = 0x0D;
}

void *access(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size, Loc loc) {
  std::uint32_t linear = seg * 16u + ofs;
  if (modelled(linear, size)) {
    if (linear < 0x500 && linear + size > kBdaKbdFlags)
      clock::refresh_bda();
    if (linear >= 0xB0000 && linear < 0xC0000)
      screen::attach();
    return memory() + linear;
  }
  if (void *p = native_of(seg, ofs, size))
    return p;
  RunError(216, loc);
}

void *pointer_to(std::uint16_t seg, std::uint16_t ofs) {
  if (seg == 0 && ofs == 0)
    return nullptr;
  if (void *p = native_of(seg, ofs, 1))
    return p;
  std::uint32_t linear = seg * 16u + ofs;
  if (linear >= 0xB0000 && linear < 0xC0000)
    screen::attach(); // the program will write the screen through this pointer
  if (linear >= kBdaKbdFlags && linear < 0x500)
    clock::refresh_bda();
  return memory() + linear; // an address nothing is modelled at faults when it is used
}

std::uint8_t port_in(std::uint16_t port) {
  Ports &p = ports();
  switch (port) {
  case 0x3DA: // the colour and monochrome status registers: retrace bits 0 and 3 toggle,
  case 0x3BA: // so the usual wait-for-retrace loops end
    return (p.status_reads++ & 1) ? 0x09 : 0x00;
  case 0x40: { // the timer's counter 0 counts down 65536 times per tick
    std::timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    long long counts = (t.tv_nsec / 838) & 0xFFFF; // 1.193182 MHz
    return static_cast<std::uint8_t>(0xFFFF - counts);
  }
  default:
    return p.latch[port];
  }
}

void port_out(std::uint16_t port, std::uint8_t v) { ports().latch[port] = v; }

std::uint16_t port_in16(std::uint16_t port) {
  return static_cast<std::uint16_t>(port_in(port) |
                                    port_in(static_cast<std::uint16_t>(port + 1)) << 8);
}
void port_out16(std::uint16_t port, std::uint16_t v) {
  port_out(port, static_cast<std::uint8_t>(v));
  port_out(static_cast<std::uint16_t>(port + 1), static_cast<std::uint8_t>(v >> 8));
}

} // namespace pas::pc
