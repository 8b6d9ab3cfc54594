// Tests of the Crt unit: cursor tracking, windows, colours as TextAttr, the screen in video
// memory, and what a terminal shows of it.
#include <roopl/pascal.hpp>
#include <roopl/units/crt.hpp>

#include "../../e2e/vt_screen.hpp"

#include <gtest/gtest.h>

#include <string>
#include <unistd.h>

namespace {

/// Runs `body` with standard output captured and returns what it wrote.
template <class F> std::string captured(F body) {
  std::fflush(stdout);
  testing::internal::CaptureStdout();
  body();
  std::fflush(stdout);
  return testing::internal::GetCapturedStdout();
}

class Crt : public testing::Test {
protected:
  void SetUp() override {
    crt::detail::set_terminal(false);
    crt::TextMode(crt::CO80); // full screen window, normal colours
    crt::ClrScr();
  }
  void TearDown() override { crt::detail::set_terminal(false); }
};

TEST_F(Crt, WhereXYFollowTheOutput) {
  std::string out = captured([] {
    pas::Write(pas::Output, "abc");
    EXPECT_EQ(crt::WhereX(), 4);
    EXPECT_EQ(crt::WhereY(), 1);
    pas::Writeln(pas::Output, "de");
    EXPECT_EQ(crt::WhereX(), 1);
    EXPECT_EQ(crt::WhereY(), 2);
    crt::GotoXY(10, 5);
    EXPECT_EQ(crt::WhereX(), 10);
    EXPECT_EQ(crt::WhereY(), 5);
    crt::GotoXY(81, 5); // outside the screen: ignored
    EXPECT_EQ(crt::WhereX(), 10);
  });
  EXPECT_EQ(out, "abcde\n"); // not a terminal: no escape sequences
}

TEST_F(Crt, LinesWrapAtColumn80AndTheBottomScrolls) {
  captured([] {
    pas::Write(pas::Output, pas::Fmt('x', 80));
    EXPECT_EQ(crt::WhereX(), 1);
    EXPECT_EQ(crt::WhereY(), 2);
    for (int i = 0; i < 40; ++i)
      pas::Writeln(pas::Output);
    EXPECT_EQ(crt::WhereY(), 25);
  });
}

TEST_F(Crt, WindowIsTheCoordinateOrigin) {
  captured([] {
    crt::Window(11, 6, 30, 10);
    EXPECT_EQ(crt::WhereX(), 1);
    EXPECT_EQ(crt::WhereY(), 1);
    EXPECT_EQ(crt::WindMin, (5 << 8) | 10);
    EXPECT_EQ(crt::WindMax, (9 << 8) | 29);
    pas::Write(pas::Output, pas::Fmt('y', 20)); // fills the window's line
    EXPECT_EQ(crt::WhereX(), 1);
    EXPECT_EQ(crt::WhereY(), 2);
    crt::GotoXY(21, 1); // outside the window
    EXPECT_EQ(crt::WhereY(), 2);
    crt::Window(1, 1, 90, 25); // invalid: ignored
    EXPECT_EQ(crt::WindMax, (9 << 8) | 29);
  });
}

TEST_F(Crt, TextAttrFromColours) {
  crt::TextColor(crt::Yellow);
  EXPECT_EQ(crt::TextAttr, 0x0E);
  crt::TextBackground(crt::Blue);
  EXPECT_EQ(crt::TextAttr, 0x1E);
  crt::LowVideo();
  EXPECT_EQ(crt::TextAttr, 0x16);
  crt::HighVideo();
  EXPECT_EQ(crt::TextAttr, 0x1E);
  crt::TextColor(crt::Red + crt::Blink);
  EXPECT_EQ(crt::TextAttr, 0x94);
  crt::NormVideo();
  EXPECT_EQ(crt::TextAttr, crt::LightGray);
}

// Crt writes video memory: character and attribute per cell at $B800.
TEST_F(Crt, OutputLandsInVideoMemory) {
  captured([] {
    crt::GotoXY(3, 2);
    crt::TextColor(crt::Yellow);
    crt::TextBackground(crt::Blue);
    pas::Write(pas::Output, "hi");
  });
  EXPECT_EQ(pas::Mem(0xB800, (1 * 80 + 2) * 2), 'h');
  EXPECT_EQ(pas::Mem(0xB800, (1 * 80 + 2) * 2 + 1), 0x1E);
  EXPECT_EQ(pas::Mem(0xB800, (1 * 80 + 3) * 2), 'i');
  // the BIOS cursor is Crt's
  EXPECT_EQ(pas::Mem(0x40, 0x50), 4);
  EXPECT_EQ(pas::Mem(0x40, 0x51), 1);
  // and a direct write is what ClrEol then blanks from the cursor on
  pas::Mem(0xB800, (1 * 80 + 10) * 2) = 'Z';
  crt::ClrEol();
  EXPECT_EQ(pas::Mem(0xB800, (1 * 80 + 10) * 2), ' ');
  EXPECT_EQ(pas::Mem(0xB800, (1 * 80 + 10) * 2 + 1), 0x1E);
}

TEST_F(Crt, NarrowWindowsClipAndScrollInVideoMemory) {
  captured([] {
    crt::Window(11, 6, 15, 7); // 5 columns, 2 rows
    pas::Write(pas::Output, "abcdefgh"); // wraps inside the window
    pas::Writeln(pas::Output);
    pas::Write(pas::Output, "XY"); // the window scrolls: "abcde" leaves it
  });
  auto cell = [](int row, int col) { return static_cast<char>(pas::Mem(0xB800, ((row - 1) * 80 + col - 1) * 2)); };
  EXPECT_EQ(std::string({cell(6, 11), cell(6, 12), cell(6, 13)}), "fgh");
  EXPECT_EQ(std::string({cell(7, 11), cell(7, 12)}), "XY");
  EXPECT_EQ(cell(6, 16), ' '); // nothing outside the window
  EXPECT_EQ(crt::WhereX(), 3);
  EXPECT_EQ(crt::WhereY(), 2);
}

TEST_F(Crt, OnATerminalTheCellsAreDrawnWithEscapeSequences) {
  std::string out = captured([] {
    crt::detail::set_terminal(true);
    crt::ClrScr();
    crt::GotoXY(3, 2);
    crt::TextColor(crt::LightRed);
    crt::TextBackground(crt::Green);
    pas::Write(pas::Output, "hi\xCD");
    pas::Mem(0xB800, (4 * 80 + 9) * 2) = 'Q'; // a direct write, shown at the next safe point
    pas::Mem(0xB800, (4 * 80 + 9) * 2 + 1) = 0x4F;
    crt::GotoXY(1, 10);
    crt::Delay(0);
    crt::detail::set_terminal(false);
  });
  roopl_test::VtScreen vt;
  vt.feed(out);
  EXPECT_TRUE(vt.unknown().empty()) << vt.unknown().front();
  EXPECT_EQ(vt.text(2, 3, 3), "hi\u2550"); // #205 is a double horizontal line
  EXPECT_EQ(vt.at(2, 3).fg, 9);            // light red (ANSI's bright red)
  EXPECT_EQ(vt.at(2, 3).bg, 2);            // green
  EXPECT_EQ(vt.text(5, 10, 1), "Q");
  EXPECT_EQ(vt.at(5, 10).fg, 15);
  EXPECT_EQ(vt.at(5, 10).bg, 1); // TP's red is ANSI's 1
  EXPECT_EQ(vt.cursor_row(), 10);
  EXPECT_EQ(vt.cursor_col(), 1);
}

TEST_F(Crt, ReadKeyFromRedirectedInputGivesCRForLineEnd) {
  EXPECT_EXIT(
      {
        int fds[2];
        if (pipe(fds) != 0 || write(fds[1], "a\n", 2) != 2)
          std::_Exit(2);
        close(fds[1]);
        dup2(fds[0], 0);
        // at the end of the input a key is "pressed", and it is Ctrl-Z
        bool ok = crt::KeyPressed() && crt::ReadKey() == u8'a' &&
                  crt::ReadKey() == pas::Char(13) && crt::KeyPressed() &&
                  crt::ReadKey() == pas::Char(26);
        std::_Exit(ok ? 0 : 1);
      },
      testing::ExitedWithCode(0), "");
}

} // namespace
