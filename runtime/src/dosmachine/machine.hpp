// The DOS machine a Turbo Pascal program expects (internal header of runtime/src/dosmachine):
// the PC's real-mode memory (interrupt vectors, BIOS data area, the program's PSP and
// environment, the text screens, the ROM BIOS), the mapping between native addresses and
// segment:offset pairs, the text screen Crt and video memory share and its terminal, the
// BIOS clock and keyboard, the interrupt vectors, the drives. runtime/README.md, "The DOS
// machine", describes what is emulated; docs/dos.md is the users' side.
#pragma once

#include <roopl/rt/loc.hpp>
#include <roopl/rt/pcmem.hpp>
#include <roopl/rt/types.hpp>

#include <cstddef>
#include <cstdint>
#include <string>

namespace pas::pc {

// ---- memory.cpp: the real-mode memory ------------------------------------------------------

/// The modelled PC memory: linear addresses 0 .. kMemorySize-1 (1 MB and the 64 KB the
/// segment:offset form reaches above it) in one buffer. Only the regions of kRegions are
/// modelled; the rest is inaccessible (error 216, a fault through a raw pointer).
inline constexpr std::uint32_t kMemorySize = 0x110000;

// Segments the machine uses.
inline constexpr std::uint16_t kBiosDataSeg = 0x0040;
inline constexpr std::uint16_t kEnvSeg = 0x0600;    // the program's environment block (32 KB)
inline constexpr std::uint16_t kPspSeg = 0x0F00;    // PrefixSeg: the program segment prefix
inline constexpr std::uint16_t kCodeSeg = 0x0F10;   // CSeg: code addresses (see segments.cpp)
inline constexpr std::uint16_t kMonoSeg = 0xB000;
inline constexpr std::uint16_t kColourSeg = 0xB800;
inline constexpr std::uint16_t kRomSeg = 0xF000;

/// Base of the buffer (created on first use; never null).
std::uint8_t *memory();
bool memory_exists();
/// Whether [linear, linear + size) lies in one modelled region.
bool modelled(std::uint32_t linear, std::uint32_t size);
/// What the region at `linear` is, for messages ("the text screen", "not modelled").
const char *region_name(std::uint32_t linear);

/// Little-endian access to the buffer.
std::uint16_t peek16(std::uint32_t linear);
std::uint32_t peek32(std::uint32_t linear);
void poke16(std::uint32_t linear, std::uint16_t v);
void poke32(std::uint32_t linear, std::uint32_t v);

// BIOS data area offsets (segment $40).
inline constexpr std::uint32_t kBdaEquipment = 0x410;
inline constexpr std::uint32_t kBdaMemoryKb = 0x413;
inline constexpr std::uint32_t kBdaKbdFlags = 0x417;
inline constexpr std::uint32_t kBdaKbdFlags2 = 0x418;
inline constexpr std::uint32_t kBdaKbdHead = 0x41A;
inline constexpr std::uint32_t kBdaKbdTail = 0x41C;
inline constexpr std::uint32_t kBdaKbdBuffer = 0x41E; // 16 words, to 0x43E
inline constexpr std::uint32_t kBdaVideoMode = 0x449;
inline constexpr std::uint32_t kBdaColumns = 0x44A;
inline constexpr std::uint32_t kBdaPageSize = 0x44C;
inline constexpr std::uint32_t kBdaPageStart = 0x44E;
inline constexpr std::uint32_t kBdaCursorPos = 0x450; // 8 pages: column, row bytes
inline constexpr std::uint32_t kBdaCursorShape = 0x460; // end line, start line
inline constexpr std::uint32_t kBdaActivePage = 0x462;
inline constexpr std::uint32_t kBdaCrtcPort = 0x463;
inline constexpr std::uint32_t kBdaTicks = 0x46C;
inline constexpr std::uint32_t kBdaMidnight = 0x470;
inline constexpr std::uint32_t kBdaRows = 0x484; // rows - 1

/// The PSP's command tail and the environment block are filled from argv and environ.
void fill_program_areas(int argc, char **argv);


// ---- segments.cpp: native addresses as segment:offset ------------------------------------

/// Records the program's data area and stack top (called by pas::Init).
void init_segments(void *stack_top);
/// The native address of seg:ofs (the modelled memory or the program's own), or null.
void *native_of(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size);
std::uint16_t data_segment();
std::uint16_t stack_segment();

// ---- screen.cpp: the text screen ---------------------------------------------------------

namespace screen {
int columns();
int rows();
/// The cells of the displayed page: rows() * columns() pairs of character, attribute.
std::uint8_t *cells();
/// The cursor (0-based), in the BIOS data area.
int cursor_col();
int cursor_row();
void set_cursor(int col, int row);
/// Sets a video mode (2, 3, 7 and their Font8x8 variants): clears the screen.
bool set_mode(int mode);
int mode();
/// Scrolls the rectangle (0-based, inclusive) up (n > 0) or down (n < 0) by |n| lines, or
/// blanks it (n = 0 or |n| >= its height), the new lines filled with blanks of `attr`.
void scroll(int x1, int y1, int x2, int y2, int n, std::uint8_t attr);
/// A character at the cursor with the BIOS teletype's rules (bell, backspace, CR, LF, wrap at
/// the right edge, scroll of the whole screen at the bottom): DOS's console output.
void teletype(std::uint8_t ch);
/// Makes the screen the destination of console output: standard output goes through the
/// screen (teletype) unless Crt has taken it; called on the first video memory access.
void attach();
bool attached();
/// Stdout is a terminal: the screen is shown on it with escape sequences.
bool on_terminal();
void set_terminal(bool on);
/// Brings the terminal up to date with the screen (a safe point; cheap when nothing changed).
void render();
/// A bell through the terminal.
void bell();
/// Writes bytes to standard output as they are (the text of a redirected output).
void raw_output(const char *p, std::size_t n);
/// Leaves the terminal in a usable state (cursor below the screen's text, colours reset).
void restore_terminal();
} // namespace screen

// ---- keyboard.cpp ------------------------------------------------------------------------

namespace keyboard {
/// A key is waiting (at the end of a redirected input: true, see read).
bool available();
/// The next key as the BIOS gives it: scan code in the high byte, character in the low byte
/// (an extended key has character 0). At the end of a redirected input: #26 (Ctrl-Z).
std::uint16_t read();
/// The next key without removing it (0 when none).
std::uint16_t peek();
/// Counts reads at the end of a redirected standard input and stops a program that keeps
/// asking (see keyboard.cpp).
void read_at_end(Loc loc);
} // namespace keyboard

// ---- clock.cpp: ticks, safe points, the timer and Ctrl-Break -------------------------------

namespace clock {
/// BIOS ticks since midnight (18.2 per second), from the host's local time.
std::uint32_t ticks();
/// Copies the tick count into the BIOS data area.
void refresh_bda();
} // namespace clock

/// A safe point: the timer's interrupt procedures run for each tick that passed, a pending
/// Ctrl-C reaches $1B/$23, and the screen is brought to the terminal when a tick passed.
void safe_point();
/// Installs the SIGINT handler (Ctrl-C becomes int $1B/$23 at the next safe point).
void init_break();

// ---- interrupts.cpp ------------------------------------------------------------------------

using Regs = RegisterFile;
inline std::uint8_t lo(std::uint16_t w) { return static_cast<std::uint8_t>(w & 0xFF); }
inline std::uint8_t hi(std::uint16_t w) { return static_cast<std::uint8_t>(w >> 8); }
inline void set_lo(std::uint16_t &w, std::uint8_t v) { w = static_cast<std::uint16_t>((w & 0xFF00) | v); }
inline void set_hi(std::uint16_t &w, std::uint8_t v) {
  w = static_cast<std::uint16_t>((w & 0x00FF) | (v << 8));
}
inline constexpr std::uint16_t kCarry = 0x0001, kZero = 0x0040;

/// Intr(no, regs): the service the vector points at, a hooked interrupt procedure or the
/// emulated BIOS/DOS service; anything else stops the program with a message naming it.
void interrupt(std::uint8_t no, Regs &r, Loc loc);
/// Runs the interrupt procedure hooked on `no`, if one is; false when the vector is the
/// machine's own.
bool call_hooked(std::uint8_t no, Regs &r);
/// Stops the program: "int $21 function $4B is not emulated" and exit status 1 (after the
/// usual flush of every output file).
[[noreturn]] void not_emulated(std::uint8_t no, std::uint8_t ah, Loc loc, const char *what = nullptr);
/// The vectors' initial values in the interrupt table.
void init_vectors();
/// The timer was hooked: its ticks count from now.
void clock_restart();

/// The services (bios.cpp: $10 $11 $12 $16 $1A; dosint.cpp: $20 $21).
void int10(Regs &r, Loc loc);
void int16(Regs &r, Loc loc);
void int1a(Regs &r, Loc loc);
void int21(Regs &r, Loc loc);

/// The native address of seg:ofs for a service's buffer of `size` bytes; stops the program
/// with error 216 when there is none.
void *buffer(std::uint16_t seg, std::uint16_t ofs, std::uint32_t size, Loc loc);

// ---- guard.cpp ---------------------------------------------------------------------------

/// Stack limit, fault handlers (SIGSEGV/SIGBUS/SIGFPE), SIGPIPE, the new handler.
void init_guard(void *stack_top);
/// The program's main source file, for the errors whose line is not known.
void set_program_file(const char *file);
Loc program_loc();

/// Stops the program with an exit status and a message on standard error (not a TP run-time
/// error): flushes and closes the output files first.
[[noreturn]] void stop(int status, const std::string &message);

} // namespace pas::pc
