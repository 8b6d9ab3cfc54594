// The Dos unit's part on the DOS machine: Intr, MsDos, GetIntVec, SetIntVec, Keep (the rest of
// the unit is runtime/src/dos.cpp). WinDos's Intr and MsDos (TRegisters has the same words in
// the same order) call pas::pc::CallInterrupt the same way.
#include "machine.hpp"

#include "../state.hpp"

#include <roopl/units/dos.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace dos {

static_assert(sizeof(Registers) == sizeof(pas::pc::RegisterFile),
              "Registers holds the ten words of pas::pc::RegisterFile");

void Intr(pas::byte IntNo, Registers &Regs, pas::Loc loc) {
  pas::pc::RegisterFile r;
  std::memcpy(&r, &Regs, sizeof r);
  pas::pc::CallInterrupt(IntNo, r, loc);
  std::memcpy(&Regs, &r, sizeof r);
}

void MsDos(Registers &Regs, pas::Loc loc) { Intr(0x21, Regs, loc); }

void GetIntVec(pas::byte IntNo, void *&Vector) { pas::pc::get_vector(IntNo, Vector); }

void SetIntVec(pas::byte IntNo, void *Vector, pas::Loc loc) {
  pas::pc::set_vector(IntNo, Vector, loc);
}

// TP's Keep ends through DOS's "terminate and stay resident" without the exit procedures
// (they would undo what the resident program installed): here the output is flushed and the
// program ends with the exit code.
void Keep(pas::word ExitCode) {
  pas::detail::flush_all_output();
  std::fprintf(stderr, "roopl: Keep(%u): under DOS the program would stay resident; here it ends\n",
               static_cast<unsigned>(ExitCode));
  std::exit(ExitCode & 0xFF);
}

} // namespace dos
