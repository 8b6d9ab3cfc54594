// WordTable: a fixed set of words (Pascal's reserved words, the C++ names roopc must not emit)
// in a hash table built at compile time, for lookups on every identifier. A linear search of
// the lists was a sixth of a large translation (bench/NOTES.md); a lookup here hashes the
// length and three bytes, probes one slot in the usual case and compares one word.
//
// With `foldCase` the lookup ignores the case of ASCII letters (the table's words must then be
// lower-case letters only, checked when the table is built), as Pascal does for its reserved
// words.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace roopc {

template <std::size_t N> class WordTable {
public:
  constexpr WordTable(const std::array<std::string_view, N> &words, bool foldCase)
      : words_(words), fold_(foldCase) {
    for (std::size_t i = 0; i < N; ++i) {
      if (fold_)
        for (char c : words[i])
          if (c < 'a' || c > 'z')
            throw "WordTable: with foldCase the words must be lower-case letters";
      std::size_t slot = Slot(words[i]);
      while (slots_[slot] != 0)
        slot = (slot + 1) & (kSlots - 1);
      slots_[slot] = static_cast<std::uint16_t>(i + 1);
    }
  }

  // The index of `word` in the list the table was built from, or -1.
  constexpr int Find(std::string_view word) const {
    if (word.empty())
      return -1;
    for (std::size_t slot = Slot(word);; slot = (slot + 1) & (kSlots - 1)) {
      const std::uint16_t entry = slots_[slot];
      if (entry == 0)
        return -1;
      if (Equal(words_[entry - 1], word))
        return entry - 1;
    }
  }

private:
  // A power of two at least four times N: probes stay short and there is always a free slot.
  static constexpr std::size_t kSlots = [] {
    std::size_t n = 16;
    while (n < 4 * N)
      n *= 2;
    return n;
  }();

  constexpr unsigned char At(std::string_view w, std::size_t i) const {
    const auto c = static_cast<unsigned char>(w[i]);
    return fold_ ? static_cast<unsigned char>(c | 0x20) : c;
  }
  constexpr std::size_t Slot(std::string_view w) const {
    const std::size_t n = w.size();
    std::uint32_t h = static_cast<std::uint32_t>(n);
    h = h * 31 + At(w, 0);
    h = h * 31 + At(w, n > 1 ? 1 : 0);
    h = h * 31 + At(w, n - 1);
    h *= 0x9E3779B1u;
    return (h >> 16) & (kSlots - 1);
  }
  // `stored` is in the table's spelling (lower case when folding); with folding, `c | 0x20`
  // equals a lower-case letter only when c is that letter in either case.
  constexpr bool Equal(std::string_view stored, std::string_view w) const {
    if (stored.size() != w.size())
      return false;
    for (std::size_t i = 0; i < w.size(); ++i)
      if (static_cast<unsigned char>(stored[i]) != At(w, i))
        return false;
    return true;
  }

  std::array<std::string_view, N> words_;
  std::array<std::uint16_t, kSlots> slots_{};
  bool fold_;
};

} // namespace roopc
