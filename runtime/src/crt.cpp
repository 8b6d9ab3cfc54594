// The Crt unit: console output with colours and cursor tracking, keyboard input.
#include "input_wait.hpp"
#include "state.hpp"

#include <roopl/units/crt.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <poll.h>
#include <string>
#include <termios.h>
#include <thread>
#include <unistd.h>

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

constexpr int ScreenCols = 80;
constexpr int ScreenRows = 25;

/// The console as Crt sees it: the window, the cursor (absolute, 1-based) and the colours
/// last sent to the terminal.
struct Console {
  bool ansi = false;
  int x1 = 1, y1 = 1, x2 = ScreenCols, y2 = ScreenRows;
  int col = 1, row = 1;
  int sent_attr = -1; // the attribute the terminal shows; -1: never set
  pas::byte norm_attr = LightGray;
  bool raw = false;
  termios saved{};
  int pending_scan = -1; // the scan code ReadKey returns after #0
};

Console &console() {
  static Console c;
  return c;
}

void put(const std::string &s) { std::fwrite(s.data(), 1, s.size(), stdout); }

// TP's colour order (blue = 1, red = 4) to ANSI's (red = 1, blue = 4).
constexpr int ansi_colour[8] = {0, 4, 2, 6, 1, 5, 3, 7};

void sync_attr() {
  Console &c = console();
  if (!c.ansi || c.sent_attr == TextAttr)
    return;
  int fg = TextAttr & 0x0F, bg = (TextAttr >> 4) & 0x07;
  std::string s = "\x1b[0";
  s += fg >= 8 ? ";9" : ";3";
  s += static_cast<char>('0' + ansi_colour[fg & 7]);
  s += ";4";
  s += static_cast<char>('0' + ansi_colour[bg]);
  if (TextAttr & Blink)
    s += ";5";
  s += 'm';
  put(s);
  c.sent_attr = TextAttr;
}

void move_cursor() {
  Console &c = console();
  if (c.ansi)
    put("\x1b[" + std::to_string(c.row) + ";" + std::to_string(c.col) + "H");
}

void line_feed() {
  Console &c = console();
  if (c.row < c.y2)
    ++c.row; // at the window's bottom the terminal scrolls
}

/// Cursor tracking for the characters written.
void track(const char *p, std::size_t n) {
  Console &c = console();
  for (std::size_t i = 0; i < n; ++i) {
    switch (p[i]) {
    case '\n':
      c.col = c.x1;
      line_feed();
      break;
    case '\r':
      c.col = c.x1;
      break;
    case '\b':
      if (c.col > c.x1)
        --c.col;
      break;
    case '\a':
      break;
    default:
      if (++c.col > c.x2) {
        c.col = c.x1;
        line_feed();
      }
    }
  }
}

bool console_write(const char *p, std::size_t n) {
  sync_attr();
  bool ok = std::fwrite(p, 1, n, stdout) == n;
  track(p, n);
  return ok;
}

void restore_terminal() {
  Console &c = console();
  if (c.raw) {
    tcsetattr(0, TCSANOW, &c.saved);
    c.raw = false;
  }
  if (c.ansi && c.sent_attr >= 0) {
    std::fflush(stdout);
    std::fputs("\x1b[0m", stdout);
    std::fflush(stdout);
  }
}

/// Crt's initialization part: take over the standard output.
struct Init {
  Init() {
    pas::detail::system_state().console_write = console_write;
    console().ansi = isatty(1) != 0;
    std::atexit(restore_terminal);
  }
};
const Init init;

void window_vars() {
  Console &c = console();
  WindMin = static_cast<pas::word>(((c.y1 - 1) << 8) | (c.x1 - 1));
  WindMax = static_cast<pas::word>(((c.y2 - 1) << 8) | (c.x2 - 1));
}

/// Keyboard: non-canonical, no echo, while Crt reads keys (a terminal only).
bool keyboard_raw(int vmin) {
  Console &c = console();
  if (!isatty(0))
    return false;
  std::fflush(stdout);
  if (!c.raw) {
    if (tcgetattr(0, &c.saved) != 0)
      return false;
    c.raw = true;
  }
  termios t = c.saved;
  t.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  t.c_cc[VMIN] = static_cast<cc_t>(vmin);
  t.c_cc[VTIME] = 0;
  tcsetattr(0, TCSANOW, &t);
  return true;
}

void keyboard_cooked() {
  Console &c = console();
  if (c.raw) {
    tcsetattr(0, TCSANOW, &c.saved);
    c.raw = false;
  }
}

int read_byte(int timeout_ms) {
  pollfd p{0, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0)
    return -1;
  unsigned char b;
  return ::read(0, &b, 1) == 1 ? b : -1;
}

/// TP's scan code for an ANSI key sequence after ESC, or -1 (a plain ESC).
int scan_code() {
  int b = read_byte(30);
  if (b != '[' && b != 'O')
    return -1;
  int k = read_byte(30);
  switch (k) {
  case 'A': return 72; // up
  case 'B': return 80; // down
  case 'C': return 77; // right
  case 'D': return 75; // left
  case 'H': return 71; // home
  case 'F': return 79; // end
  case 'P': return 59; // F1..F4
  case 'Q': return 60;
  case 'R': return 61;
  case 'S': return 62;
  default: break;
  }
  // ESC [ n ~
  int n = 0;
  while (k >= '0' && k <= '9') {
    n = n * 10 + (k - '0');
    k = read_byte(30);
  }
  switch (n) {
  case 1: return 71;
  case 2: return 82; // insert
  case 3: return 83; // delete
  case 4: return 79;
  case 5: return 73; // page up
  case 6: return 81; // page down
  case 15: return 63; // F5
  case 17: return 64;
  case 18: return 65;
  case 19: return 66;
  case 20: return 67;
  case 21: return 68; // F10
  default: return -1;
  }
}

} // namespace

void ClrScr() {
  Console &c = console();
  std::fflush(stdout);
  if (c.ansi) {
    sync_attr();
    if (c.x1 == 1 && c.x2 == ScreenCols && c.y1 == 1 && c.y2 == ScreenRows) {
      put("\x1b[2J");
    } else {
      std::string blank(static_cast<std::size_t>(c.x2 - c.x1 + 1), ' ');
      for (int r = c.y1; r <= c.y2; ++r)
        put("\x1b[" + std::to_string(r) + ";" + std::to_string(c.x1) + "H" + blank);
    }
  }
  c.col = c.x1;
  c.row = c.y1;
  move_cursor();
}

void ClrEol() {
  if (console().ansi) {
    sync_attr();
    put("\x1b[K");
  }
}

void InsLine() {
  if (console().ansi) {
    sync_attr();
    put("\x1b[L");
  }
}

void DelLine() {
  if (console().ansi) {
    sync_attr();
    put("\x1b[M");
  }
}

void GotoXY(pas::longint x, pas::longint y) {
  Console &c = console();
  int ax = c.x1 + static_cast<int>(x) - 1, ay = c.y1 + static_cast<int>(y) - 1;
  if (x < 1 || y < 1 || ax > c.x2 || ay > c.y2)
    return; // TP ignores a position outside the window
  c.col = ax;
  c.row = ay;
  move_cursor();
}

pas::byte WhereX() { return static_cast<pas::byte>(console().col - console().x1 + 1); }
pas::byte WhereY() { return static_cast<pas::byte>(console().row - console().y1 + 1); }

void Window(pas::longint x1, pas::longint y1, pas::longint x2, pas::longint y2) {
  if (x1 < 1 || y1 < 1 || x2 > ScreenCols || y2 > ScreenRows || x1 > x2 || y1 > y2)
    return; // TP ignores an invalid window
  Console &c = console();
  c.x1 = static_cast<int>(x1);
  c.y1 = static_cast<int>(y1);
  c.x2 = static_cast<int>(x2);
  c.y2 = static_cast<int>(y2);
  window_vars();
  c.col = c.x1;
  c.row = c.y1;
  move_cursor();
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
  LastMode = static_cast<pas::word>(mode);
  Window(1, 1, ScreenCols, ScreenRows);
  NormVideo();
}

bool KeyPressed() {
  Console &c = console();
  if (c.pending_scan >= 0)
    return true;
  if (keyboard_raw(0)) {
    pollfd p{0, POLLIN, 0};
    bool ready = poll(&p, 1, 0) > 0;
    keyboard_cooked();
    return ready;
  }
  // Not a terminal: a key is "pressed" while input remains.
  int ch = std::getc(stdin);
  if (ch == EOF)
    return false;
  std::ungetc(ch, stdin);
  return true;
}

pas::Char ReadKey() {
  Console &c = console();
  if (c.pending_scan >= 0) {
    int s = c.pending_scan;
    c.pending_scan = -1;
    return static_cast<pas::Char>(s);
  }
  pas::detail::notify_input_wait(); // Graph saves or shows the picture the user looks at
  if (keyboard_raw(1)) {
    int b = read_byte(-1);
    if (b == 0x1b) {
      int s = scan_code();
      if (s >= 0) {
        c.pending_scan = s;
        b = 0;
      }
    } else if (b == '\n') {
      b = '\r'; // Enter is #13 in TP
    } else if (b == 0x7f) {
      b = 8; // Backspace
    }
    keyboard_cooked();
    return static_cast<pas::Char>(b < 0 ? 26 : b);
  }
  std::fflush(stdout);
  int ch = std::getc(stdin);
  if (ch == '\n')
    ch = '\r';
  return static_cast<pas::Char>(ch == EOF ? 26 : ch);
}

void Delay(pas::word ms) {
  std::fflush(stdout);
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

void Sound(pas::word) {}
void NoSound() {}

void AssignCrt(pas::Text &f) {
  pas::Assign(f, "");
}

namespace detail {
void set_terminal(bool ansi) { console().ansi = ansi; }
} // namespace detail

} // namespace crt
