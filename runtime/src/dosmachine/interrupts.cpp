// The interrupt vectors and Intr: the table at 0000:0000 holds a segment:offset per vector.
// At the start each vector points into the ROM BIOS (F000:E000 + 4 * n, an IRET there), and
// a call through such a vector is the machine's own service (bios.cpp, dosint.cpp). SetIntVec
// stores the pair of a program's interrupt procedure (CSeg:ofs, segments.cpp); a call through
// it, from Intr, the timer or Ctrl-C, runs the procedure with the registers as its pseudo
// parameters. GetIntVec gives back what the table holds, so saving and restoring a vector
// round-trips. Hooking is accepted for the vectors something here raises ($08 and $1C: the
// timer; $1B and $23: Ctrl-C; $24: DOS's critical error, never raised since no disk asks to be
// retried) and for the user vectors $60..$67 and $F1..$FF, which only Intr calls; hooking any
// other (the keyboard's $09, DOS's $21...) stops the program: nothing here would call it.
#include "machine.hpp"

#include <roopl/rt/pcmem.hpp>

#include <cstdio>
#include <string>
#include <vector>

namespace pas::pc {

namespace {

std::uint32_t default_vector(std::uint8_t n) { return 0xF0000000u | (0xE000u + 4u * n); }

std::uint32_t ivt_get(std::uint8_t n) { return peek32(4u * n); }
void ivt_set(std::uint8_t n, std::uint32_t v) { poke32(4u * n, v); }

/// The interrupt procedures SetIntVec was given (their code addresses).
std::vector<void *> &procedures() {
  static auto *p = new std::vector<void *>();
  return *p;
}

bool is_procedure(void *p) {
  for (void *q : procedures())
    if (q == p)
      return true;
  return false;
}

bool hookable(std::uint8_t n) {
  return n == 0x08 || n == 0x1C || n == 0x1B || n == 0x23 || n == 0x24 ||
         (n >= 0x60 && n <= 0x67) || n >= 0xF1;
}

std::string hex(unsigned v, int digits) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "$%0*X", digits, v);
  return buf;
}

// TP's SwapVectors exchanges these with the values saved at the start.
constexpr std::uint8_t kSwapped[] = {0x00, 0x02, 0x1B, 0x21, 0x23, 0x24, 0x34, 0x35, 0x36,
                                     0x37, 0x38, 0x39, 0x3A, 0x3B, 0x3C, 0x3D, 0x3E, 0x3F, 0x75};
std::uint32_t saved[sizeof kSwapped];

} // namespace

void init_vectors() {
  std::uint8_t *m = memory();
  for (int n = 0; n < 256; ++n) {
    ivt_set(static_cast<std::uint8_t>(n), default_vector(static_cast<std::uint8_t>(n)));
    m[0xFE000 + 4 * n] = 0xCF; // IRET
  }
  for (std::size_t i = 0; i < sizeof kSwapped; ++i)
    saved[i] = default_vector(kSwapped[i]);
}

bool call_hooked(std::uint8_t no, Regs &r) {
  std::uint32_t v = ivt_get(no);
  if (v == default_vector(no))
    return false;
  void *p = native_of(static_cast<std::uint16_t>(v >> 16), static_cast<std::uint16_t>(v), 1);
  if (!p || !is_procedure(p))
    return false;
  InterruptFrame f{};
  f.Flags = r.flags;
  f.CS = kCodeSeg;
  f.AX = r.ax;
  f.BX = r.bx;
  f.CX = r.cx;
  f.DX = r.dx;
  f.SI = r.si;
  f.DI = r.di;
  f.DS = r.ds;
  f.ES = r.es;
  f.BP = r.bp;
  reinterpret_cast<void (*)(InterruptFrame &)>(p)(f);
  r.flags = f.Flags;
  r.ax = f.AX;
  r.bx = f.BX;
  r.cx = f.CX;
  r.dx = f.DX;
  r.si = f.SI;
  r.di = f.DI;
  r.ds = f.DS;
  r.es = f.ES;
  r.bp = f.BP;
  return true;
}

void not_emulated(std::uint8_t no, std::uint8_t ah, Loc loc, const char *what) {
  std::string where =
      loc.file && *loc.file ? std::string(loc.file) + ":" + std::to_string(loc.line) + ": " : "";
  std::string msg = where + "int " + hex(no, 2);
  msg += what ? std::string(" ") + what : " function " + hex(ah, 2) + " is not emulated";
  stop(1, msg);
}

void *buffer(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size, Loc loc) {
  std::uint32_t linear = seg * 16u + ofs;
  if (modelled(linear, size))
    return memory() + linear;
  if (void *p = native_of(seg, ofs, size))
    return p;
  RunError(216, loc);
}

void interrupt(std::uint8_t no, Regs &r, Loc loc) {
  std::uint32_t v = ivt_get(no);
  if (v != default_vector(no)) {
    if (call_hooked(no, r))
      return;
    not_emulated(no, hi(r.ax), loc,
                 ("points at " + hex(v >> 16, 4) + ":" + hex(v & 0xFFFF, 4) +
                  ", which is no interrupt procedure of the program")
                     .c_str());
  }
  safe_point();
  switch (no) {
  case 0x10:
    int10(r, loc);
    return;
  case 0x11:
    r.ax = peek16(kBdaEquipment);
    return;
  case 0x12:
    r.ax = peek16(kBdaMemoryKb);
    return;
  case 0x16:
    int16(r, loc);
    return;
  case 0x1A:
    int1a(r, loc);
    return;
  case 0x20:
    Halt(0);
  case 0x21:
    int21(r, loc);
    return;
  case 0x28:
    return; // DOS is idle: no resident program waits for it
  case 0x2F:
    if (lo(r.ax) == 0) {
      set_lo(r.ax, 0); // an installation check: nothing is installed
      return;
    }
    break;
  case 0x33:
    if (r.ax == 0) {
      r.bx = 0; // mouse reset: AX = 0, no mouse driver
      return;
    }
    break;
  default:
    break;
  }
  not_emulated(no, hi(r.ax), loc);
}

void get_vector(std::uint8_t no, void *&p) {
  std::uint32_t v = ivt_get(no);
  p = pointer_to(static_cast<std::uint16_t>(v >> 16), static_cast<std::uint16_t>(v));
}

void set_vector(std::uint8_t no, void *p, Loc loc) {
  std::uint32_t v = seg_ofs_of(p);
  if (v != default_vector(no)) {
    void *q = native_of(static_cast<std::uint16_t>(v >> 16), static_cast<std::uint16_t>(v), 1);
    bool code = q && (v >> 16) == kCodeSeg;
    if (!hookable(no))
      not_emulated(no, 0, loc,
                   "cannot be hooked here: nothing in this machine raises it (the hookable "
                   "vectors are $08, $1C, $1B, $23, $24, $60..$67 and $F1..$FF)");
    if (code && !is_procedure(q))
      procedures().push_back(q);
    if ((no == 0x08 || no == 0x1C) && code)
      clock_restart();
  }
  ivt_set(no, v);
}

void swap_vectors() {
  for (std::size_t i = 0; i < sizeof kSwapped; ++i) {
    std::uint32_t now = ivt_get(kSwapped[i]);
    ivt_set(kSwapped[i], saved[i]);
    saved[i] = now;
  }
}

void CallInterrupt(std::uint8_t no, RegisterFile &regs, Loc loc) { interrupt(no, regs, loc); }

} // namespace pas::pc
