// The BIOS services: int $10 (video), $16 (keyboard), $1A (clock), on the machine's screen,
// keyboard and clock. A function not listed in the switch statements stops the program with
// "int $10 function $xx is not emulated".
#include "machine.hpp"

#include <cstdio>
#include <ctime>

namespace pas::pc {

namespace {

std::uint8_t bcd(int v) { return static_cast<std::uint8_t>((v / 10) << 4 | (v % 10)); }

void write_cells(std::uint8_t ch, const std::uint8_t *attr, int count) {
  const int cols = screen::columns(), rows = screen::rows();
  int pos = screen::cursor_row() * cols + screen::cursor_col();
  std::uint8_t *c = screen::cells();
  for (int i = 0; i < count && pos < cols * rows; ++i, ++pos) {
    c[pos * 2] = ch;
    if (attr)
      c[pos * 2 + 1] = *attr;
  }
}

} // namespace

void int10(Regs &r, Loc loc) {
  screen::attach();
  std::uint8_t *m = memory();
  const std::uint8_t ah = hi(r.ax), al = lo(r.ax);
  switch (ah) {
  case 0x00: // set video mode
    if (!screen::set_mode(al & 0x7F)) {
      char what[128];
      std::snprintf(what, sizeof what,
                    "function $00 (set video mode) with mode $%02X is not emulated (the text "
                    "modes $00..$03 and $07 are)",
                    al & 0x7F);
      not_emulated(0x10, ah, loc, what);
    }
    break;
  case 0x01: // cursor shape: CH start line (bit 5: hidden), CL end line
    m[kBdaCursorShape] = lo(r.cx);
    m[kBdaCursorShape + 1] = hi(r.cx);
    break;
  case 0x02: // set the cursor of page BH to row DH, column DL
    m[kBdaCursorPos + 2 * (hi(r.bx) & 7)] = lo(r.dx);
    m[kBdaCursorPos + 2 * (hi(r.bx) & 7) + 1] = hi(r.dx);
    break;
  case 0x03: // get the cursor of page BH and the cursor shape
    r.dx = peek16(kBdaCursorPos + 2 * (hi(r.bx) & 7));
    r.cx = peek16(kBdaCursorShape);
    break;
  case 0x05: // select the active page: only page 0 is shown
    if (al != 0)
      not_emulated(0x10, ah, loc, "function $05 (select display page) is not emulated for pages other than 0");
    break;
  case 0x06: // scroll up AL lines (0: blank), BH the new lines' attribute
  case 0x07: // scroll down
    screen::scroll(lo(r.cx), hi(r.cx), lo(r.dx), hi(r.dx), ah == 0x06 ? al : -al, hi(r.bx));
    break;
  case 0x08: { // read the character and attribute at the cursor
    const int pos = screen::cursor_row() * screen::columns() + screen::cursor_col();
    r.ax = static_cast<std::uint16_t>(screen::cells()[pos * 2] | screen::cells()[pos * 2 + 1] << 8);
    break;
  }
  case 0x09: { // write AL with attribute BL, CX times, at the cursor (which stays)
    std::uint8_t a = lo(r.bx);
    write_cells(al, &a, r.cx);
    break;
  }
  case 0x0A: // the same, keeping the attributes
    write_cells(al, nullptr, r.cx);
    break;
  case 0x0E: // teletype output
    screen::teletype(al);
    break;
  case 0x0F: // video mode AL, columns AH, active page BH
    r.ax = static_cast<std::uint16_t>(screen::columns() << 8 | screen::mode());
    set_hi(r.bx, m[kBdaActivePage]);
    break;
  case 0x10:
    if (al == 0x03) { // BL = 0: bright backgrounds, 1: blinking
      m[0x465] = static_cast<std::uint8_t>(lo(r.bx) ? (m[0x465] | 0x20) : (m[0x465] & ~0x20));
      break;
    }
    not_emulated(0x10, ah, loc, "function $10 (palette) is not emulated but for AL = $03 (blink)");
  case 0x12:
    if (lo(r.bx) == 0x10) { // EGA information: colour, 256 KB
      r.bx = static_cast<std::uint16_t>(screen::mode() == 7 ? 0x0103 : 0x0003);
      r.cx = 0x0009;
      break;
    }
    not_emulated(0x10, ah, loc);
  case 0x13: { // write the string ES:BP, CX characters, at row DH column DL, attribute BL
    const bool with_attrs = (al & 2) != 0, move = (al & 1) != 0;
    const std::uint32_t n = r.cx * (with_attrs ? 2u : 1u);
    const auto *s = static_cast<const std::uint8_t *>(buffer(r.es, r.bp, n ? n : 1, loc));
    const int save_col = screen::cursor_col(), save_row = screen::cursor_row();
    screen::set_cursor(lo(r.dx), hi(r.dx));
    for (unsigned i = 0; i < r.cx; ++i) {
      std::uint8_t ch = s[with_attrs ? 2 * i : i];
      std::uint8_t a = with_attrs ? s[2 * i + 1] : lo(r.bx);
      if (ch == 7 || ch == 8 || ch == 10 || ch == 13) {
        screen::teletype(ch);
        continue;
      }
      write_cells(ch, &a, 1);
      int col = screen::cursor_col() + 1, row = screen::cursor_row();
      if (col >= screen::columns()) {
        col = 0;
        ++row;
      }
      if (row >= screen::rows()) {
        screen::scroll(0, 0, screen::columns() - 1, screen::rows() - 1, 1, a);
        row = screen::rows() - 1;
      }
      screen::set_cursor(col, row);
    }
    if (!move)
      screen::set_cursor(save_col, save_row);
    break;
  }
  case 0x1A:
    if (al == 0x00) { // display combination: a VGA with a colour (or mono) monitor
      set_lo(r.ax, 0x1A);
      r.bx = screen::mode() == 7 ? 0x0007 : 0x0008;
      break;
    }
    not_emulated(0x10, ah, loc);
  default:
    not_emulated(0x10, ah, loc);
  }
  screen::render();
}

void int16(Regs &r, Loc loc) {
  const std::uint8_t ah = hi(r.ax);
  switch (ah) {
  case 0x00:
  case 0x10:
    screen::render();
    r.ax = keyboard::read();
    break;
  case 0x01:
  case 0x11:
    screen::render();
    if (keyboard::available()) {
      r.ax = keyboard::peek();
      r.flags = static_cast<std::uint16_t>(r.flags & ~kZero);
    } else {
      r.flags = static_cast<std::uint16_t>(r.flags | kZero);
    }
    break;
  case 0x02:
    set_lo(r.ax, memory()[kBdaKbdFlags]);
    break;
  case 0x12:
    r.ax = static_cast<std::uint16_t>(memory()[kBdaKbdFlags] | memory()[kBdaKbdFlags2] << 8);
    break;
  default:
    not_emulated(0x16, ah, loc);
  }
}

void int1a(Regs &r, Loc loc) {
  const std::uint8_t ah = hi(r.ax);
  std::time_t now = std::time(nullptr);
  std::tm t{};
  localtime_r(&now, &t);
  switch (ah) {
  case 0x00: { // ticks since midnight in CX:DX, AL: midnight passed since the last read
    clock::refresh_bda();
    std::uint32_t ticks = peek32(kBdaTicks);
    r.cx = static_cast<std::uint16_t>(ticks >> 16);
    r.dx = static_cast<std::uint16_t>(ticks);
    set_lo(r.ax, memory()[kBdaMidnight]);
    memory()[kBdaMidnight] = 0;
    break;
  }
  case 0x02: // the real-time clock's time, BCD
    r.cx = static_cast<std::uint16_t>(bcd(t.tm_hour) << 8 | bcd(t.tm_min));
    r.dx = static_cast<std::uint16_t>(bcd(t.tm_sec) << 8 | (t.tm_isdst > 0 ? 1 : 0));
    r.flags = static_cast<std::uint16_t>(r.flags & ~kCarry);
    break;
  case 0x04: { // its date, BCD
    int year = t.tm_year + 1900;
    r.cx = static_cast<std::uint16_t>(bcd(year / 100) << 8 | bcd(year % 100));
    r.dx = static_cast<std::uint16_t>(bcd(t.tm_mon + 1) << 8 | bcd(t.tm_mday));
    r.flags = static_cast<std::uint16_t>(r.flags & ~kCarry);
    break;
  }
  default:
    not_emulated(0x1A, ah, loc);
  }
}

} // namespace pas::pc
