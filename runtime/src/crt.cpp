// The Crt unit on the DOS machine's text screen (dosmachine/screen.cpp): Write to Output puts
// characters with TextAttr into video memory at the cursor, inside the window, wrapping and
// scrolling as TP's Crt did; ClrScr, ClrEol, InsLine, DelLine, GotoXY work on the same cells
// and the BIOS cursor, so a program that reads $B800 sees what Crt wrote and Crt writes over
// what the program poked there. On a terminal the screen is drawn with escape sequences;
// otherwise the text alone goes to standard output (no escape sequences, the positions only
// tracked). Keys come from dosmachine/keyboard.cpp: #0 + the PC's scan code for cursor and
// function keys, #13 for Enter, #26 at the end of a redirected input.
#include "dosmachine/machine.hpp"
#include "input_wait.hpp"
#include "state.hpp"

#include <roopl/units/crt.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace crt {

pas::byte TextAttr = LightGray;
bool CheckBreak = true;
bool CheckEOF = false;
bool CheckSnow = false;
bool DirectVideo = true;
pas::word LastMode = CO80;
pas::word WindMin = 0;
pas::word WindMax = (24 << 8) | 79;

namespace {

namespace screen = pas::pc::screen;

struct Console {
  pas::byte norm_attr = LightGray;
  int pending_scan = -1; // the scan code ReadKey returns after #0
};

Console &console() {
  static Console c;
  return c;
}

// The window, 0-based and inclusive, from WindMin/WindMax (as TP's Crt keeps it).
int left() { return WindMin & 0xFF; }
int top() { return WindMin >> 8; }
int right() {
  int r = WindMax & 0xFF;
  return r < screen::columns() ? r : screen::columns() - 1;
}
int bottom() {
  int b = WindMax >> 8;
  return b < screen::rows() ? b : screen::rows() - 1;
}

/// One character through Crt: #7 beeps, #8 goes left, #13 to the window's left edge, #10
/// (Writeln's line end) to the start of the next line; anything else is put with TextAttr,
/// wrapping at the window's right edge. Below the window's bottom the window scrolls up.
void put(std::uint8_t ch) {
  int col = screen::cursor_col(), row = screen::cursor_row();
  switch (ch) {
  case 7:
    screen::bell();
    return;
  case 8:
    if (col > left())
      --col;
    break;
  case 13:
    col = left();
    break;
  case 10:
    col = left();
    ++row;
    break;
  default: {
    std::uint8_t *c = screen::cells() + (row * screen::columns() + col) * 2;
    c[0] = ch;
    c[1] = TextAttr;
    if (++col > right()) {
      col = left();
      ++row;
    }
  }
  }
  if (row > bottom()) {
    screen::scroll(left(), top(), right(), bottom(), 1, TextAttr);
    row = bottom();
  }
  screen::set_cursor(col, row);
}

bool console_write(const char *p, std::size_t n) {
  screen::raw_output(p, n);
  for (std::size_t i = 0; i < n; ++i)
    put(static_cast<std::uint8_t>(p[i]));
  pas::pc::safe_point();
  screen::render();
  return true;
}

void restore() { screen::restore_terminal(); }

/// Crt's initialization part: take over the standard output and the screen.
struct Init {
  Init() {
    pas::detail::system_state().console_write = console_write;
    screen::attach();
    std::atexit(restore);
  }
};
const Init init;

} // namespace

void ClrScr() {
  screen::scroll(left(), top(), right(), bottom(), 0, TextAttr);
  screen::set_cursor(left(), top());
  screen::render();
}

void ClrEol() {
  screen::scroll(screen::cursor_col(), screen::cursor_row(), right(), screen::cursor_row(), 0,
                 TextAttr);
  screen::render();
}

void InsLine() {
  screen::scroll(left(), screen::cursor_row(), right(), bottom(), -1, TextAttr);
  screen::render();
}

void DelLine() {
  screen::scroll(left(), screen::cursor_row(), right(), bottom(), 1, TextAttr);
  screen::render();
}

void GotoXY(pas::longint x, pas::longint y) {
  long ax = left() + x - 1, ay = top() + y - 1;
  if (x < 1 || y < 1 || ax > right() || ay > bottom())
    return; // TP ignores a position outside the window
  screen::set_cursor(static_cast<int>(ax), static_cast<int>(ay));
}

pas::byte WhereX() { return static_cast<pas::byte>(screen::cursor_col() - left() + 1); }
pas::byte WhereY() { return static_cast<pas::byte>(screen::cursor_row() - top() + 1); }

void Window(pas::longint x1, pas::longint y1, pas::longint x2, pas::longint y2) {
  if (x1 < 1 || y1 < 1 || x2 > screen::columns() || y2 > screen::rows() || x1 > x2 || y1 > y2)
    return; // TP ignores an invalid window
  WindMin = static_cast<pas::word>(((y1 - 1) << 8) | (x1 - 1));
  WindMax = static_cast<pas::word>(((y2 - 1) << 8) | (x2 - 1));
  screen::set_cursor(static_cast<int>(x1 - 1), static_cast<int>(y1 - 1));
}

void TextColor(pas::byte color) {
  TextAttr = static_cast<pas::byte>((TextAttr & 0x70) | (color & 0x8F));
}
void TextBackground(pas::byte color) {
  TextAttr = static_cast<pas::byte>((TextAttr & 0x8F) | ((color & 0x07) << 4));
}
void LowVideo() { TextAttr = static_cast<pas::byte>(TextAttr & ~0x08); }
void HighVideo() { TextAttr = static_cast<pas::byte>(TextAttr | 0x08); }
void NormVideo() { TextAttr = console().norm_attr; }

void TextMode(pas::integer mode) {
  if (!screen::set_mode(mode & 0x1FF))
    return; // a mode the machine does not have: TP's Crt would set the BIOS's closest
  LastMode = static_cast<pas::word>(mode);
  WindMin = 0;
  WindMax = static_cast<pas::word>(((screen::rows() - 1) << 8) | (screen::columns() - 1));
  NormVideo();
  screen::render();
}

bool KeyPressed() {
  if (console().pending_scan >= 0)
    return true;
  pas::pc::safe_point();
  screen::render();
  return pas::pc::keyboard::available();
}

pas::Char ReadKey() {
  Console &c = console();
  if (c.pending_scan >= 0) {
    int s = c.pending_scan;
    c.pending_scan = -1;
    return static_cast<pas::Char>(s);
  }
  pas::detail::notify_input_wait(); // Graph saves or shows the picture the user looks at
  pas::pc::safe_point();
  screen::render();
  std::uint16_t key = pas::pc::keyboard::read();
  auto ch = static_cast<std::uint8_t>(key & 0xFF);
  if (ch == 0 || (ch == 0xE0 && (key >> 8) != 0))
    c.pending_scan = key >> 8; // an extended key: #0 now, its scan code next
  return static_cast<pas::Char>(ch == 0xE0 ? 0 : ch);
}

void Delay(pas::word ms) {
  screen::render();
  std::fflush(stdout);
  // In slices of a timer tick, so that hooked timer procedures keep running.
  auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(ms);
  for (;;) {
    pas::pc::safe_point();
    auto now = std::chrono::steady_clock::now();
    if (now >= end)
      break;
    auto slice = std::chrono::milliseconds(55);
    std::this_thread::sleep_for(end - now < slice ? end - now : slice);
  }
}

void Sound(pas::word) {}
void NoSound() {}

void AssignCrt(pas::Text &f) { pas::Assign(f, ""); }

namespace detail {
void set_terminal(bool ansi) { screen::set_terminal(ansi); }
} // namespace detail

} // namespace crt
