// The PC under the program: System's Mem, MemW, MemL, Port, PortW, Seg, Ofs, Ptr, CSeg,
// DSeg, SSeg, SPtr and PrefixSeg, and `absolute Seg:Ofs` variables (docs/codegen.md,
// "The DOS machine").
//
// The runtime models the parts of the PC's real-mode memory that programs use (the interrupt
// vectors, the BIOS data area, the program's PSP and environment, the text screens at $B800
// and $B000, the ROM BIOS): `Mem[$B800:0]` is a byte of the screen Crt writes. Native
// variables have segment:offset pairs too (globals in the data segment DSeg, locals in the
// stack segment SSeg, heap blocks as TP's normalised pointers), so `Ptr(Seg(x), Ofs(x))` is
// `@x` and `Mem[Seg(x):Ofs(x)]` a byte of x. An address nothing is modelled at is run-time
// error 216 at the line. Port accesses reach no hardware (roopc warns): a write is kept for
// the next read of the port, except the video status ports, whose retrace bits toggle.
#pragma once

#include "loc.hpp"
#include "types.hpp"

#include <cstdint>

namespace pas {

namespace pc {
/// The native address of seg:ofs, `size` bytes of it; RunError(216, loc) when nothing is
/// modelled there.
void *access(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size, Loc loc);
/// Segment:offset of a native address: segment in the high word.
std::uint32_t seg_ofs_of(const void *p);
void *pointer_to(std::uint16_t seg, std::uint16_t ofs);
std::uint16_t stack_offset(const void *sp);
std::uint8_t port_in(std::uint16_t port);
void port_out(std::uint16_t port, std::uint8_t v);
std::uint16_t port_in16(std::uint16_t port);
void port_out16(std::uint16_t port, std::uint16_t v);

/// The registers of Dos's Registers and WinDos's TRegisters, in their order.
struct RegisterFile {
  std::uint16_t ax, bx, cx, dx, bp, si, di, ds, es, flags;
};
/// Intr(no, regs) of the Dos and WinDos units: the service the vector points at (an
/// interrupt procedure of the program, or the machine's BIOS and DOS services); a service that
/// is not emulated stops the program with a message naming the interrupt and AH.
void CallInterrupt(std::uint8_t no, RegisterFile &regs, Loc loc);
/// GetIntVec, SetIntVec (a vector nothing here raises cannot be hooked: the program stops
/// with a message), SwapVectors.
void get_vector(std::uint8_t no, void *&p);
void set_vector(std::uint8_t no, void *p, Loc loc);
void swap_vectors();
} // namespace pc

/// What an interrupt procedure gets: TP's pseudo-parameters Flags, CS, IP, AX, BX, CX, DX,
/// SI, DI, DS, ES, BP (`procedure P(Flags, CS, IP, AX, ..., BP: Word); interrupt;`), which it
/// may change to change the registers the interrupt returns.
struct InterruptFrame {
  word Flags, CS, IP, AX, BX, CX, DX, SI, DI, DS, ES, BP;
};

// Mem elements may sit at any address: their C++ types have alignment 1.
using UnalignedWord = word __attribute__((aligned(1)));
using UnalignedLongint = longint __attribute__((aligned(1)));

/// Mem[seg:ofs], MemW[seg:ofs], MemL[seg:ofs]: the byte, word, longint at seg:ofs.
inline byte &Mem(long long seg, long long ofs, Loc loc = Loc::current()) {
  return *static_cast<byte *>(
      pc::access(static_cast<std::uint16_t>(seg), static_cast<std::uint16_t>(ofs), 1, loc));
}
inline UnalignedWord &MemW(long long seg, long long ofs, Loc loc = Loc::current()) {
  return *static_cast<UnalignedWord *>(
      pc::access(static_cast<std::uint16_t>(seg), static_cast<std::uint16_t>(ofs), 2, loc));
}
inline UnalignedLongint &MemL(long long seg, long long ofs, Loc loc = Loc::current()) {
  return *static_cast<UnalignedLongint *>(
      pc::access(static_cast<std::uint16_t>(seg), static_cast<std::uint16_t>(ofs), 4, loc));
}

/// A variable declared `absolute Seg:Ofs`: each use is this call (the memory may be live,
/// as the BIOS tick count is).
template <class T> T &Absolute(long long seg, long long ofs, Loc loc = Loc::current()) {
  return *static_cast<T *>(pc::access(static_cast<std::uint16_t>(seg),
                                      static_cast<std::uint16_t>(ofs), sizeof(T), loc));
}

/// Port[p] and PortW[p]: a value to read or assign.
struct PortRef {
  std::uint16_t port;
  operator byte() const { return pc::port_in(port); }
  const PortRef &operator=(long long v) const {
    pc::port_out(port, static_cast<std::uint8_t>(v));
    return *this;
  }
};
struct PortWRef {
  std::uint16_t port;
  operator word() const { return pc::port_in16(port); }
  const PortWRef &operator=(long long v) const {
    pc::port_out16(port, static_cast<std::uint16_t>(v));
    return *this;
  }
};
inline PortRef Port(long long port) { return PortRef{static_cast<std::uint16_t>(port)}; }
inline PortWRef PortW(long long port) { return PortWRef{static_cast<std::uint16_t>(port)}; }

/// Seg(x), Ofs(x) of a variable's address; Ptr(seg, ofs) the pointer to seg:ofs (Ptr(0, 0) is
/// nil).
inline word Seg(const void *p) { return static_cast<word>(pc::seg_ofs_of(p) >> 16); }
inline word Ofs(const void *p) { return static_cast<word>(pc::seg_ofs_of(p) & 0xFFFF); }
inline void *Ptr(long long seg, long long ofs) {
  return pc::pointer_to(static_cast<std::uint16_t>(seg), static_cast<std::uint16_t>(ofs));
}

/// CSeg, DSeg, SSeg: the code, data and stack segments; SPtr the stack pointer's offset;
/// PrefixSeg (a System variable) the segment of the program segment prefix.
word CSeg();
word DSeg();
word SSeg();
inline word SPtr() {
  char here;
  return pc::stack_offset(&here);
}
word &PrefixSeg();

} // namespace pas
