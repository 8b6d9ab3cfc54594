// The keyboard as the BIOS gives it (int $16, Crt's KeyPressed and ReadKey): a key is a scan
// code and a character. On a terminal the keys are read raw (no echo, no line editing) while
// the program asks for one, and the terminal's escape sequences for cursor and function keys
// become the PC's extended keys (character 0 and the key's scan code). From a redirected
// standard input each byte is a key (LF is Enter). At the end of a redirected input a key is
// always "pressed" and it is Ctrl-Z (#26), so loops that wait for a key end; a program that
// keeps reading there (100 times in a row) is stopped with a message: it can never get the
// key it waits for.
#include "machine.hpp"

#include <cstdio>
#include <poll.h>
#include <string>
#include <termios.h>
#include <unistd.h>

namespace pas::pc::keyboard {

namespace {

struct Keyboard {
  bool raw = false;
  termios saved{};
  int ahead = -1; // a key read while peeking, -1 none
  int reads_at_end = 0;
};
Keyboard &kbd() {
  static Keyboard *k = new Keyboard{};
  return *k;
}

/// The US keyboard's scan codes for the ASCII characters (0: none).
std::uint8_t scan_of(std::uint8_t ch) {
  static const char *const rows[] = {"1234567890-=", "qwertyuiop[]", "asdfghjkl;'`", "\\zxcvbnm,./"};
  static const char *const shifted[] = {"!@#$%^&*()_+", "QWERTYUIOP{}", "ASDFGHJKL:\"~", "|ZXCVBNM<>?"};
  static const std::uint8_t first[] = {0x02, 0x10, 0x1E, 0x2B};
  switch (ch) {
  case 27: return 0x01;
  case 8: return 0x0E;
  case 9: return 0x0F;
  case 13: return 0x1C;
  case ' ': return 0x39;
  default: break;
  }
  if (ch >= 1 && ch <= 26) // Ctrl-A .. Ctrl-Z: the letter's key
    return scan_of(static_cast<std::uint8_t>('a' + ch - 1));
  for (int r = 0; r < 4; ++r)
    for (int i = 0; rows[r][i]; ++i)
      if (rows[r][i] == ch || shifted[r][i] == ch)
        return static_cast<std::uint8_t>(first[r] + i);
  return 0;
}

bool terminal_input() { return isatty(0) != 0; }

bool make_raw(int vmin) {
  Keyboard &k = kbd();
  if (!terminal_input())
    return false;
  if (!k.raw) {
    if (tcgetattr(0, &k.saved) != 0)
      return false;
    k.raw = true;
  }
  termios t = k.saved;
  t.c_lflag &= static_cast<tcflag_t>(~(ICANON | ECHO));
  t.c_cc[VMIN] = static_cast<cc_t>(vmin);
  t.c_cc[VTIME] = 0;
  tcsetattr(0, TCSANOW, &t);
  return true;
}

void make_cooked() {
  Keyboard &k = kbd();
  if (k.raw) {
    tcsetattr(0, TCSANOW, &k.saved);
    k.raw = false;
  }
}

int read_byte(int timeout_ms) {
  pollfd p{0, POLLIN, 0};
  if (poll(&p, 1, timeout_ms) <= 0)
    return -1;
  unsigned char b;
  return ::read(0, &b, 1) == 1 ? b : -1;
}

/// The PC's scan code for a terminal's key sequence after ESC, or -1 (a plain ESC).
int escape_key() {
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
  int n = 0; // ESC [ n ~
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
  case 11: return 59;
  case 12: return 60;
  case 13: return 61;
  case 14: return 62;
  case 15: return 63; // F5
  case 17: return 64;
  case 18: return 65;
  case 19: return 66;
  case 20: return 67;
  case 21: return 68; // F10
  case 23: return 133; // F11
  case 24: return 134; // F12
  default: return -1;
  }
}

std::uint16_t key_of_byte(int b) {
  if (b == '\n')
    b = 13; // Enter
  else if (b == 0x7F)
    b = 8; // Backspace
  auto ch = static_cast<std::uint8_t>(b);
  return static_cast<std::uint16_t>(scan_of(ch) << 8 | ch);
}

/// One key from the terminal, waiting for it; the timer keeps running meanwhile.
std::uint16_t terminal_key() {
  make_raw(0);
  int b = -1;
  while (b < 0) {
    safe_point();
    b = read_byte(55);
  }
  std::uint16_t key;
  if (b == 0x1b) {
    int s = escape_key();
    key = s >= 0 ? static_cast<std::uint16_t>(s << 8) : key_of_byte(b);
  } else {
    key = key_of_byte(b);
  }
  make_cooked();
  return key;
}

constexpr std::uint16_t kCtrlZ = 0x2C1A;

} // namespace

bool available() {
  Keyboard &k = kbd();
  if (k.ahead >= 0)
    return true;
  if (make_raw(0)) {
    pollfd p{0, POLLIN, 0};
    bool ready = poll(&p, 1, 0) > 0;
    make_cooked();
    return ready;
  }
  // Redirected: a key is there while input remains, and at the end (Ctrl-Z).
  return true;
}

std::uint16_t read() {
  Keyboard &k = kbd();
  std::fflush(stdout);
  if (k.ahead >= 0) {
    auto key = static_cast<std::uint16_t>(k.ahead);
    k.ahead = -1;
    return key;
  }
  if (terminal_input())
    return terminal_key();
  int ch = std::getc(stdin);
  if (ch == EOF) {
    read_at_end(Loc{});
    return kCtrlZ;
  }
  return key_of_byte(ch);
}

std::uint16_t peek() {
  Keyboard &k = kbd();
  if (k.ahead < 0) {
    if (terminal_input()) {
      if (!available())
        return 0;
      k.ahead = terminal_key();
    } else {
      int ch = std::getc(stdin);
      if (ch == EOF)
        return kCtrlZ;
      std::ungetc(ch, stdin);
      return key_of_byte(ch);
    }
  }
  return static_cast<std::uint16_t>(k.ahead);
}

void read_at_end(Loc loc) {
  // The end of a redirected input stays the end: the reads there are counted, not reset.
  if (++kbd().reads_at_end < 100)
    return;
  std::string where = loc.file && *loc.file ? std::string(" (at ") + loc.file + ":" +
                                                  std::to_string(loc.line) + ")"
                                            : std::string();
  stop(100, "the program keeps reading after the end of its standard input (100 reads at its "
            "end); it was stopped" +
                where);
}

} // namespace pas::pc::keyboard
