// screen_check: runs a program on a pseudo-terminal (80x25), plays everything it sends to the
// terminal through the test's terminal emulator (vt_screen.hpp), and checks the cells the
// expectation file names. The end-to-end test of the DOS machine's screen: what a program
// writes into video memory or through Crt must reach the terminal at the right cells in the
// right colours.
//
//   screen_check EXPECT PROGRAM [ARGS...]
//
// EXPECT holds one check per line (`#` starts a comment):
//   text ROW COL TEXT      the characters from ROW, COL on are TEXT (UTF-8: code page 437's
//                          glyphs as the terminal shows them)
//   colour ROW COL FG BG   the cell's ANSI colours (0..15)
//   cursor ROW COL         where the terminal's cursor ends
//   exit STATUS            the program's exit status
// Exit status 0 when every check holds; the screen is printed when one does not.
#include "vt_screen.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <poll.h>
#include <pty.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

int Fail(const std::string &why) {
  std::cerr << "screen_check: " << why << "\n";
  return 2;
}

} // namespace

int main(int argc, char **argv) {
  if (argc < 3)
    return Fail("usage: screen_check EXPECT PROGRAM [ARGS...]");
  std::ifstream expect(argv[1]);
  if (!expect)
    return Fail(std::string("cannot read ") + argv[1]);

  winsize ws{};
  ws.ws_row = 25;
  ws.ws_col = 80;
  int master = -1;
  pid_t pid = forkpty(&master, nullptr, nullptr, &ws);
  if (pid < 0)
    return Fail("forkpty failed");
  if (pid == 0) {
    setenv("TERM", "xterm", 1);
    execv(argv[2], argv + 2);
    std::perror("execv");
    _exit(127);
  }
  // Everything the program sends, until it ends and the terminal has nothing left (30 s at
  // most: a program that hangs fails the test).
  std::string out;
  int status = -1;
  bool exited = false;
  for (int waited = 0; waited < 30000;) {
    pollfd p{master, POLLIN, 0};
    int r = poll(&p, 1, 100);
    if (r > 0 && (p.revents & POLLIN)) {
      char buf[4096];
      ssize_t n = read(master, buf, sizeof buf);
      if (n > 0) {
        out.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      if (exited)
        break; // EIO: the program's side is closed
    } else if (r > 0 && (p.revents & (POLLHUP | POLLERR)) && exited) {
      break;
    } else if (r == 0) {
      waited += 100;
    }
    if (!exited && waitpid(pid, &status, WNOHANG) == pid)
      exited = true;
    else if (exited && r == 0)
      break;
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return Fail("the program did not end within 30 s");
  }
  close(master);

  roopl_test::VtScreen vt(25, 80);
  vt.feed(out);
  int failures = 0;
  std::string line;
  int number = 0;
  while (std::getline(expect, line)) {
    ++number;
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream in(line);
    std::string what;
    in >> what;
    auto bad = [&](const std::string &msg) {
      std::cerr << argv[1] << ":" << number << ": " << msg << "\n";
      ++failures;
    };
    if (what == "text") {
      int row = 0, col = 0;
      in >> row >> col;
      std::string text;
      std::getline(in, text);
      if (!text.empty() && text[0] == ' ')
        text.erase(0, 1);
      // the number of cells is the number of code points
      int cells = 0;
      for (unsigned char c : text)
        cells += (c & 0xC0) != 0x80;
      std::string have = vt.text(row, col, cells);
      if (have != text)
        bad("at " + std::to_string(row) + "," + std::to_string(col) + " expected \"" + text +
            "\", the terminal shows \"" + have + "\"");
    } else if (what == "colour") {
      int row = 0, col = 0, fg = 0, bg = 0;
      in >> row >> col >> fg >> bg;
      const roopl_test::VtCell &c = vt.at(row, col);
      if (c.fg != fg || c.bg != bg)
        bad("at " + std::to_string(row) + "," + std::to_string(col) + " expected colours " +
            std::to_string(fg) + "/" + std::to_string(bg) + ", the terminal has " +
            std::to_string(c.fg) + "/" + std::to_string(c.bg));
    } else if (what == "cursor") {
      int row = 0, col = 0;
      in >> row >> col;
      if (vt.cursor_row() != row || vt.cursor_col() != col)
        bad("expected the cursor at " + std::to_string(row) + "," + std::to_string(col) +
            ", it is at " + std::to_string(vt.cursor_row()) + "," +
            std::to_string(vt.cursor_col()));
    } else if (what == "exit") {
      int code = 0;
      in >> code;
      int have = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      if (have != code)
        bad("expected exit status " + std::to_string(code) + ", got " + std::to_string(have));
    } else {
      bad("unknown check '" + what + "'");
    }
  }
  for (const std::string &u : vt.unknown()) {
    std::cerr << "screen_check: the program sent a sequence the test terminal does not know: "
              << u << "\n";
    ++failures;
  }
  if (failures) {
    std::cerr << "the terminal's screen:\n";
    for (int r = 1; r <= 25; ++r)
      std::cerr << (r < 10 ? " " : "") << r << "|" << vt.text(r, 1, 80) << "|\n";
    return 1;
  }
  return 0;
}
