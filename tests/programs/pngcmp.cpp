// roopl_pngcmp EXPECTED.png ACTUAL.png: compares two pictures pixel by pixel as RGB (the
// files' palettes and bit depths may differ); exit 0 when they show the same, 1 with the
// size or the first differing pixels on standard output otherwise, 2 when one cannot be
// read. The Graph test programs' golden pictures are checked with it (compare-run.sh).
#include <cstdio>
#include <string>

#include "png.hpp"

int main(int argc, char **argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: roopl_pngcmp EXPECTED.png ACTUAL.png\n");
    return 2;
  }
  graph::detail::RgbImage a, b;
  std::string error;
  if (!graph::detail::ReadPng(argv[1], a, error) || !graph::detail::ReadPng(argv[2], b, error)) {
    std::printf("%s\n", error.c_str());
    return 2;
  }
  if (a.width != b.width || a.height != b.height) {
    std::printf("size %dx%d, expected %dx%d\n", b.width, b.height, a.width, a.height);
    return 1;
  }
  long differ = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 3;
      if (a.rgb[i] == b.rgb[i] && a.rgb[i + 1] == b.rgb[i + 1] && a.rgb[i + 2] == b.rgb[i + 2])
        continue;
      if (++differ <= 5)
        std::printf("pixel (%d, %d): #%02X%02X%02X, expected #%02X%02X%02X\n", x, y, b.rgb[i],
                    b.rgb[i + 1], b.rgb[i + 2], a.rgb[i], a.rgb[i + 1], a.rgb[i + 2]);
    }
  if (differ)
    std::printf("%ld pixels differ\n", differ);
  return differ ? 1 : 0;
}
