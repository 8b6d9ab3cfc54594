// The text screen: video memory (B800h in the colour modes, B000h in mode 7) holds the
// characters and attributes, the BIOS data area the mode, the size and the cursor. Crt writes
// here, Mem and `absolute` variables read and write the same bytes, int $10 works on them.
//
// On a terminal the screen is shown with escape sequences: `render` compares video memory with
// what the terminal was last sent (a shadow copy) and sends the cells that differ (cursor
// position, SGR colours, the character as UTF-8 of its code page 437 glyph), then puts the
// terminal's cursor where the BIOS cursor is. The first render clears the terminal, as a DOS
// program taking the screen found it; full-width scrolls are sent as scrolls. When standard
// output is not a terminal nothing but the text itself reaches it (raw_output), so redirected
// output stays plain, and the screen is still kept for the program to read back.
#include "machine.hpp"

#include "../state.hpp"

#include <array>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

namespace pas::pc::screen {

namespace {

// Unicode code points of the glyphs of code page 437 (the PC's character ROM).
constexpr std::array<std::uint16_t, 32> kLowGlyphs = {
    0x0020, 0x263A, 0x263B, 0x2665, 0x2666, 0x2663, 0x2660, 0x2022, 0x25D8, 0x25CB, 0x25D9,
    0x2642, 0x2640, 0x266A, 0x266B, 0x263C, 0x25BA, 0x25C4, 0x2195, 0x203C, 0x00B6, 0x00A7,
    0x25AC, 0x21A8, 0x2191, 0x2193, 0x2192, 0x2190, 0x221F, 0x2194, 0x25B2, 0x25BC,
};
constexpr std::array<std::uint16_t, 128> kHighGlyphs = {
    0x00C7, 0x00FC, 0x00E9, 0x00E2, 0x00E4, 0x00E0, 0x00E5, 0x00E7, 0x00EA, 0x00EB, 0x00E8, 0x00EF,
    0x00EE, 0x00EC, 0x00C4, 0x00C5, 0x00C9, 0x00E6, 0x00C6, 0x00F4, 0x00F6, 0x00F2, 0x00FB, 0x00F9,
    0x00FF, 0x00D6, 0x00DC, 0x00A2, 0x00A3, 0x00A5, 0x20A7, 0x0192, 0x00E1, 0x00ED, 0x00F3, 0x00FA,
    0x00F1, 0x00D1, 0x00AA, 0x00BA, 0x00BF, 0x2310, 0x00AC, 0x00BD, 0x00BC, 0x00A1, 0x00AB, 0x00BB,
    0x2591, 0x2592, 0x2593, 0x2502, 0x2524, 0x2561, 0x2562, 0x2556, 0x2555, 0x2563, 0x2551, 0x2557,
    0x255D, 0x255C, 0x255B, 0x2510, 0x2514, 0x2534, 0x252C, 0x251C, 0x2500, 0x253C, 0x255E, 0x255F,
    0x255A, 0x2554, 0x2569, 0x2566, 0x2560, 0x2550, 0x256C, 0x2567, 0x2568, 0x2564, 0x2565, 0x2559,
    0x2558, 0x2552, 0x2553, 0x256B, 0x256A, 0x2518, 0x250C, 0x2588, 0x2584, 0x258C, 0x2590, 0x2580,
    0x03B1, 0x00DF, 0x0393, 0x03C0, 0x03A3, 0x03C3, 0x00B5, 0x03C4, 0x03A6, 0x0398, 0x03A9, 0x03B4,
    0x221E, 0x03C6, 0x03B5, 0x2229, 0x2261, 0x00B1, 0x2265, 0x2264, 0x2320, 0x2321, 0x00F7, 0x2248,
    0x00B0, 0x2219, 0x00B7, 0x221A, 0x207F, 0x00B2, 0x25A0, 0x00A0,
};

void append_utf8(std::string &out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

void append_glyph(std::string &out, std::uint8_t b) {
  if (b < 0x20)
    append_utf8(out, kLowGlyphs[b]);
  else if (b == 0x7F)
    append_utf8(out, 0x2302);
  else if (b < 0x80)
    out += static_cast<char>(b);
  else
    append_utf8(out, kHighGlyphs[b - 0x80]);
}

// TP's colour order (blue = 1, red = 4) to the terminal's (red = 1, blue = 4).
constexpr int kAnsiColour[8] = {0, 4, 2, 6, 1, 5, 3, 7};

/// What the terminal shows, as far as this process has drawn it.
struct Terminal {
  bool on = false;    // standard output is a terminal (or a test says so)
  bool known = false; // `on` was decided (isatty is asked once)
  bool taken = false; // the screen has been drawn on it
  int cols = 0, rows = 0;
  std::vector<std::uint8_t> shadow; // cells as last sent
  int row = -1, col = -1;           // its cursor, -1 unknown
  int attr = -1;                    // the SGR attribute in effect, -1 unknown
  bool cursor_hidden = false;
  bool attached = false; // console output goes through the screen
  std::string out;       // escape sequences and glyphs to send
};

Terminal &term() {
  static Terminal *t = new Terminal{}; // used by exit handlers: never destroyed
  if (!t->known) {
    t->known = true;
    t->on = isatty(1) != 0;
  }
  return *t;
}

std::uint32_t page_base() { return memory()[kBdaVideoMode] == 7 ? 0xB0000 : 0xB8000; }

bool blink_enabled() { return (memory()[0x465] & 0x20) != 0; }

void sgr(Terminal &t, std::uint8_t attr) {
  if (t.attr == attr)
    return;
  std::string &s = t.out;
  s += "\x1b[0";
  if (mode() == 7) {
    const int fg = attr & 7, bg = (attr >> 4) & 7;
    if (fg == 0 && bg == 7)
      s += ";7"; // reverse video
    else if (fg == 0 && bg == 0)
      s += ";8"; // invisible
    else if (fg == 1)
      s += ";4"; // underlined
    if (attr & 8)
      s += ";1";
    if (attr & 0x80)
      s += ";5";
  } else {
    const int fg = attr & 0x0F;
    int bg = (attr >> 4) & 0x07;
    s += fg >= 8 ? ";9" : ";3";
    s += static_cast<char>('0' + kAnsiColour[fg & 7]);
    if (!blink_enabled() && (attr & 0x80)) {
      s += ";10";
      s += static_cast<char>('0' + kAnsiColour[bg]);
    } else {
      s += ";4";
      s += static_cast<char>('0' + kAnsiColour[bg]);
      if (attr & 0x80)
        s += ";5";
    }
  }
  s += 'm';
  t.attr = attr;
}

void move_to(Terminal &t, int row, int col) {
  if (t.row == row && t.col == col)
    return;
  t.out += "\x1b[" + std::to_string(row + 1) + ";" + std::to_string(col + 1) + "H";
  t.row = row;
  t.col = col;
}

void send(Terminal &t) {
  if (t.out.empty())
    return;
  std::fwrite(t.out.data(), 1, t.out.size(), stdout);
  t.out.clear();
  std::fflush(stdout);
}

/// The first render, or one after a change of mode: clear the terminal in light grey on black
/// and take the whole screen as blank.
void take_over(Terminal &t) {
  t.taken = true;
  t.cols = columns();
  t.rows = rows();
  t.shadow.assign(static_cast<std::size_t>(t.cols * t.rows * 2), 0);
  for (std::size_t i = 0; i < t.shadow.size(); i += 2) {
    t.shadow[i] = ' ';
    t.shadow[i + 1] = 0x07;
  }
  t.attr = -1;
  sgr(t, 0x07);
  t.out += "\x1b[H\x1b[2J";
  t.row = t.col = 0;
}

bool console_write(const char *p, std::size_t n) {
  raw_output(p, n);
  for (std::size_t i = 0; i < n; ++i)
    teletype(static_cast<std::uint8_t>(p[i]));
  render();
  return true;
}

} // namespace

int columns() {
  int c = peek16(kBdaColumns);
  return c == 40 ? 40 : 80;
}
int rows() {
  int r = memory()[kBdaRows] + 1;
  return r == 43 || r == 50 ? r : 25;
}
int mode() { return memory()[kBdaVideoMode]; }

std::uint8_t *cells() { return memory() + page_base(); }

// The BIOS keeps any value there (int $10 function 2 takes one); the screen's edge bounds it.
int cursor_col() {
  int c = memory()[kBdaCursorPos];
  return c < columns() ? c : columns() - 1;
}
int cursor_row() {
  int r = memory()[kBdaCursorPos + 1];
  return r < rows() ? r : rows() - 1;
}
void set_cursor(int col, int row) {
  std::uint8_t *m = memory();
  m[kBdaCursorPos] = static_cast<std::uint8_t>(col);
  m[kBdaCursorPos + 1] = static_cast<std::uint8_t>(row);
}

bool set_mode(int mode) {
  const int base = mode & 0xFF;
  const bool font8x8 = (mode & 0x100) != 0;
  if (base != 0 && base != 1 && base != 2 && base != 3 && base != 7)
    return false;
  std::uint8_t *m = memory();
  m[kBdaVideoMode] = static_cast<std::uint8_t>(base);
  const int cols = base <= 1 ? 40 : 80;
  const int rows = font8x8 && base != 7 ? 50 : 25;
  poke16(kBdaColumns, static_cast<std::uint16_t>(cols));
  m[kBdaRows] = static_cast<std::uint8_t>(rows - 1);
  poke16(kBdaPageSize, static_cast<std::uint16_t>(cols * rows * 2 <= 4096 ? 4096 : 8192));
  poke16(kBdaCrtcPort, base == 7 ? 0x3B4 : 0x3D4);
  poke16(kBdaEquipment,
         static_cast<std::uint16_t>((peek16(kBdaEquipment) & ~0x30) | (base == 7 ? 0x30 : 0x20)));
  for (int p = 0; p < 8; ++p)
    poke16(kBdaCursorPos + 2 * p, 0);
  scroll(0, 0, cols - 1, rows - 1, 0, 0x07);
  Terminal &t = term();
  if (t.taken && (t.cols != cols || t.rows != rows))
    t.taken = false; // redrawn whole at the next render
  return true;
}

void scroll(int x1, int y1, int x2, int y2, int n, std::uint8_t attr) {
  const int cols = columns(), rws = rows();
  if (x2 >= cols)
    x2 = cols - 1;
  if (y2 >= rws)
    y2 = rws - 1;
  if (x1 < 0 || y1 < 0 || x1 > x2 || y1 > y2)
    return;
  const int height = y2 - y1 + 1, width = x2 - x1 + 1;
  const int lines = n < 0 ? -n : n;
  auto move_rows = [&](std::uint8_t *c) {
    if (lines == 0 || lines >= height) {
      for (int y = y1; y <= y2; ++y)
        for (int x = x1; x <= x2; ++x) {
          c[(y * cols + x) * 2] = ' ';
          c[(y * cols + x) * 2 + 1] = attr;
        }
      return;
    }
    const std::size_t bytes = static_cast<std::size_t>(width) * 2;
    if (n > 0) {
      for (int y = y1; y + lines <= y2; ++y)
        std::memmove(c + (y * cols + x1) * 2, c + ((y + lines) * cols + x1) * 2, bytes);
      for (int y = y2 - lines + 1; y <= y2; ++y)
        for (int x = x1; x <= x2; ++x) {
          c[(y * cols + x) * 2] = ' ';
          c[(y * cols + x) * 2 + 1] = attr;
        }
    } else {
      for (int y = y2; y - lines >= y1; --y)
        std::memmove(c + (y * cols + x1) * 2, c + ((y - lines) * cols + x1) * 2, bytes);
      for (int y = y1; y < y1 + lines; ++y)
        for (int x = x1; x <= x2; ++x) {
          c[(y * cols + x) * 2] = ' ';
          c[(y * cols + x) * 2 + 1] = attr;
        }
    }
  };
  move_rows(cells());
  // A full-width scroll goes to the terminal as a scroll of the same lines, so that it does
  // not have to redraw them; the shadow follows.
  Terminal &t = term();
  if (t.on && t.taken && n != 0 && lines < height && x1 == 0 && x2 == cols - 1 &&
      t.cols == cols && t.rows == rws) {
    sgr(t, attr);
    t.out += "\x1b[" + std::to_string(y1 + 1) + ";" + std::to_string(y2 + 1) + "r";
    if (n > 0) {
      // line feeds at the bottom margin scroll the region up
      t.out += "\x1b[" + std::to_string(y2 + 1) + ";1H";
      t.out.append(static_cast<std::size_t>(lines), '\n');
    } else {
      // reverse index (ESC M) at the top margin scrolls it down
      t.out += "\x1b[" + std::to_string(y1 + 1) + ";1H";
      for (int i = 0; i < lines; ++i)
        t.out += "\x1bM";
    }
    t.out += "\x1b[r"; // the whole screen again (this homes the cursor)
    t.row = t.col = 0;
    move_rows(t.shadow.data());
  }
}

void teletype(std::uint8_t ch) {
  const int cols = columns(), rws = rows();
  int col = cursor_col(), row = cursor_row();
  switch (ch) {
  case 7:
    bell();
    return;
  case 8:
    if (col > 0)
      --col;
    break;
  case 13:
    col = 0;
    break;
  case 10:
    // The runtime ends lines with a bare LF (Writeln), which DOS shows as CR LF.
    col = 0;
    ++row;
    break;
  default: {
    std::uint8_t *c = cells() + (row * cols + col) * 2;
    c[0] = ch; // the teletype keeps the cell's attribute
    if (++col >= cols) {
      col = 0;
      ++row;
    }
  }
  }
  if (row >= rws) {
    scroll(0, 0, cols - 1, rws - 1, 1, cells()[((rws - 1) * cols + cols - 1) * 2 + 1]);
    row = rws - 1;
  }
  set_cursor(col, row);
}

void attach() {
  Terminal &t = term();
  if (t.attached)
    return;
  t.attached = true;
  auto &st = detail::system_state();
  if (!st.console_write)
    st.console_write = console_write; // Crt, when it is used, has set its own
}

bool attached() { return term().attached; }

bool on_terminal() { return term().on; }

void set_terminal(bool on) {
  Terminal &t = term();
  t.on = on;
  t.taken = false;
  t.out.clear();
}

void raw_output(const char *p, std::size_t n) {
  if (!term().on && n)
    std::fwrite(p, 1, n, stdout);
}

void render() {
  Terminal &t = term();
  if (!t.on || !t.attached)
    return;
  const int cols = columns(), rws = rows();
  if (!t.taken || t.cols != cols || t.rows != rws)
    take_over(t);
  const std::uint8_t *c = cells();
  const std::size_t row_bytes = static_cast<std::size_t>(cols) * 2;
  for (int r = 0; r < rws; ++r) {
    const std::uint8_t *line = c + r * row_bytes;
    std::uint8_t *shadow = t.shadow.data() + r * row_bytes;
    if (std::memcmp(line, shadow, row_bytes) == 0)
      continue;
    for (int x = 0; x < cols; ++x) {
      if (line[2 * x] == shadow[2 * x] && line[2 * x + 1] == shadow[2 * x + 1])
        continue;
      move_to(t, r, x);
      sgr(t, line[2 * x + 1]);
      append_glyph(t.out, line[2 * x]);
      shadow[2 * x] = line[2 * x];
      shadow[2 * x + 1] = line[2 * x + 1];
      t.col = x + 1 < cols ? x + 1 : -1; // after the last column: a pending wrap
    }
  }
  // The cursor: where the BIOS has it, hidden when its start line has bit 5 set.
  const bool hidden = (memory()[kBdaCursorShape + 1] & 0x20) != 0;
  if (hidden != t.cursor_hidden) {
    t.out += hidden ? "\x1b[?25l" : "\x1b[?25h";
    t.cursor_hidden = hidden;
  }
  int cc = cursor_col(), cr = cursor_row();
  if (cc < cols && cr < rws)
    move_to(t, cr, cc);
  send(t);
}

void bell() {
  Terminal &t = term();
  if (t.on) {
    t.out += '\a';
    send(t);
  }
}

void restore_terminal() {
  Terminal &t = term();
  if (!t.on || !t.taken)
    return;
  render();
  // The shell's prompt comes on the line below the cursor, as DOS's did.
  t.out += "\x1b[0m";
  if (t.cursor_hidden)
    t.out += "\x1b[?25h";
  t.out += "\x1b[" + std::to_string(cursor_row() + 1) + ";1H\n";
  send(t);
  t.taken = false;
}

} // namespace pas::pc::screen
