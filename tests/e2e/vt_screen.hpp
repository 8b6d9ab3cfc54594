// A small terminal emulator for the tests: it plays what a program sent to its terminal
// (UTF-8 text, CR, LF, BS, BEL and the escape sequences the runtime's screen uses: cursor
// position, erase display and line, SGR colours, scroll region, reverse index, cursor
// visibility) onto a grid of cells, so a test can ask which character, in which colours,
// stands at a row and column. Unknown sequences are recorded (`unknown`), not guessed at.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace roopl_test {

struct VtCell {
  char32_t ch = U' ';
  int fg = 7, bg = 0; // ANSI colour numbers 0..15 (bright ones 8..15)
  bool blink = false;
};

class VtScreen {
public:
  VtScreen(int rows = 25, int cols = 80)
      : rows_(rows), cols_(cols), cells_(static_cast<std::size_t>(rows * cols)), bottom_(rows - 1) {}

  void feed(std::string_view s) {
    for (char c : s)
      byte(static_cast<unsigned char>(c));
  }

  const VtCell &at(int row, int col) const { return cells_[static_cast<std::size_t>((row - 1) * cols_ + (col - 1))]; }
  /// The characters of a row from column `col`, `n` of them, as UTF-8.
  std::string text(int row, int col, int n) const {
    std::string out;
    for (int i = 0; i < n && col + i <= cols_; ++i)
      utf8(out, at(row, col + i).ch);
    return out;
  }
  int cursor_row() const { return row_ + 1; }
  int cursor_col() const { return col_ + 1; }
  bool cursor_visible() const { return cursor_visible_; }
  int bells() const { return bells_; }
  const std::vector<std::string> &unknown() const { return unknown_; }

  static void utf8(std::string &out, char32_t cp) {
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

private:
  void byte(unsigned char b) {
    if (state_ == State::Esc) {
      esc(b);
      return;
    }
    if (state_ == State::Csi) {
      csi(b);
      return;
    }
    if (pending_ > 0) { // a UTF-8 continuation byte
      cp_ = (cp_ << 6) | (b & 0x3F);
      if (--pending_ == 0)
        put(cp_);
      return;
    }
    switch (b) {
    case 0x1B:
      state_ = State::Esc;
      return;
    case '\r':
      col_ = 0;
      wrap_ = false;
      return;
    case '\n':
      line_feed();
      col_ = 0; // the tty's ONLCR: output LF arrives as CR LF
      wrap_ = false;
      return;
    case '\b':
      if (col_ > 0)
        --col_;
      wrap_ = false;
      return;
    case '\a':
      ++bells_;
      return;
    default:
      break;
    }
    if (b >= 0xF0) {
      cp_ = b & 0x07;
      pending_ = 3;
    } else if (b >= 0xE0) {
      cp_ = b & 0x0F;
      pending_ = 2;
    } else if (b >= 0xC0) {
      cp_ = b & 0x1F;
      pending_ = 1;
    } else if (b >= 0x20) {
      put(b);
    }
  }

  void put(char32_t cp) {
    if (wrap_) {
      col_ = 0;
      line_feed();
      wrap_ = false;
    }
    VtCell &c = cells_[static_cast<std::size_t>(row_ * cols_ + col_)];
    c.ch = cp;
    c.fg = fg_;
    c.bg = bg_;
    c.blink = blink_;
    if (col_ + 1 < cols_)
      ++col_;
    else
      wrap_ = true;
  }

  void line_feed() {
    if (row_ == bottom_)
      scroll_up(top_, bottom_);
    else if (row_ + 1 < rows_)
      ++row_;
  }

  void blank_row(int r) {
    for (int c = 0; c < cols_; ++c)
      cells_[static_cast<std::size_t>(r * cols_ + c)] = VtCell{U' ', 7, bg_, false};
  }
  void scroll_up(int top, int bottom) {
    for (int r = top; r < bottom; ++r)
      for (int c = 0; c < cols_; ++c)
        cells_[static_cast<std::size_t>(r * cols_ + c)] = cells_[static_cast<std::size_t>((r + 1) * cols_ + c)];
    blank_row(bottom);
  }
  void scroll_down(int top, int bottom) {
    for (int r = bottom; r > top; --r)
      for (int c = 0; c < cols_; ++c)
        cells_[static_cast<std::size_t>(r * cols_ + c)] = cells_[static_cast<std::size_t>((r - 1) * cols_ + c)];
    blank_row(top);
  }

  void esc(unsigned char b) {
    state_ = State::Text;
    if (b == '[') {
      state_ = State::Csi;
      params_.clear();
      private_ = false;
      return;
    }
    if (b == 'M') { // reverse index
      if (row_ == top_)
        scroll_down(top_, bottom_);
      else if (row_ > 0)
        --row_;
      return;
    }
    unknown_.push_back(std::string("ESC ") + static_cast<char>(b));
  }

  int param(std::size_t i, int def) const {
    return i < numbers_.size() && numbers_[i] > 0 ? numbers_[i] : def;
  }

  void csi(unsigned char b) {
    if (b == '?') {
      private_ = true;
      return;
    }
    if ((b >= '0' && b <= '9') || b == ';') {
      params_ += static_cast<char>(b);
      return;
    }
    state_ = State::Text;
    numbers_.clear();
    std::size_t i = 0;
    while (i <= params_.size()) {
      std::size_t j = params_.find(';', i);
      if (j == std::string::npos)
        j = params_.size();
      numbers_.push_back(j > i ? std::stoi(params_.substr(i, j - i)) : 0);
      i = j + 1;
    }
    wrap_ = false;
    switch (b) {
    case 'H':
      row_ = clamp(param(0, 1) - 1, rows_);
      col_ = clamp(param(1, 1) - 1, cols_);
      return;
    case 'J':
      if (param(0, 0) == 2) {
        for (int r = 0; r < rows_; ++r)
          blank_row(r);
        return;
      }
      break;
    case 'K':
      if (param(0, 0) == 0) {
        for (int c = col_; c < cols_; ++c)
          cells_[static_cast<std::size_t>(row_ * cols_ + c)] = VtCell{U' ', 7, bg_, false};
        return;
      }
      break;
    case 'm':
      for (std::size_t k = 0; k < numbers_.size(); ++k)
        sgr(numbers_[k]);
      return;
    case 'r':
      top_ = params_.empty() ? 0 : clamp(param(0, 1) - 1, rows_);
      bottom_ = params_.empty() ? rows_ - 1 : clamp(param(1, rows_) - 1, rows_);
      row_ = col_ = 0;
      return;
    case 'h':
    case 'l':
      if (private_ && param(0, 0) == 25) {
        cursor_visible_ = b == 'h';
        return;
      }
      break;
    default:
      break;
    }
    unknown_.push_back("CSI " + std::string(private_ ? "?" : "") + params_ + static_cast<char>(b));
  }

  void sgr(int n) {
    if (n == 0) {
      fg_ = 7;
      bg_ = 0;
      blink_ = false;
    } else if (n >= 30 && n <= 37) {
      fg_ = n - 30;
    } else if (n >= 90 && n <= 97) {
      fg_ = n - 90 + 8;
    } else if (n >= 40 && n <= 47) {
      bg_ = n - 40;
    } else if (n >= 100 && n <= 107) {
      bg_ = n - 100 + 8;
    } else if (n == 5) {
      blink_ = true;
    } else {
      unknown_.push_back("SGR " + std::to_string(n));
    }
  }

  static int clamp(int v, int n) { return v < 0 ? 0 : v >= n ? n - 1 : v; }

  enum class State { Text, Esc, Csi } state_ = State::Text;
  int rows_, cols_;
  std::vector<VtCell> cells_;
  int row_ = 0, col_ = 0, top_ = 0, bottom_;
  bool wrap_ = false;
  int fg_ = 7, bg_ = 0;
  bool blink_ = false;
  bool cursor_visible_ = true;
  int bells_ = 0;
  std::string params_;
  bool private_ = false;
  std::vector<int> numbers_;
  char32_t cp_ = 0;
  int pending_ = 0;
  std::vector<std::string> unknown_;
};

} // namespace roopl_test
