// PNG files of the Graph unit (runtime/src/graph/png.hpp): a frame read back has the
// palette's colours at every pixel, for every bit depth a mode needs.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "png.hpp"

using namespace graph::detail;

TEST(GraphPng, FramesRoundTripAtEveryDepth) {
  for (int colors : {2, 4, 16, 256}) {
    Frame f;
    f.width = 13;
    f.height = 5;
    f.colorCount = colors;
    for (int i = 0; i < colors; ++i)
      f.colors[static_cast<std::size_t>(i)] = {static_cast<std::uint8_t>(i * 7),
                                               static_cast<std::uint8_t>(255 - i),
                                               static_cast<std::uint8_t>(i * 3)};
    for (int i = 0; i < f.width * f.height; ++i)
      f.pixels.push_back(static_cast<std::uint8_t>((i * 5) % colors));
    const std::string path =
        (std::filesystem::temp_directory_path() / ("graph_png_test_" + std::to_string(colors) +
                                                   ".png"))
            .string();
    std::string error;
    ASSERT_TRUE(WritePng(path, f, error)) << error;
    RgbImage img;
    ASSERT_TRUE(ReadPng(path, img, error)) << error;
    EXPECT_EQ(img.width, 13);
    EXPECT_EQ(img.height, 5);
    for (int i = 0; i < f.width * f.height; ++i) {
      const Rgb &c = f.colors[f.pixels[static_cast<std::size_t>(i)]];
      EXPECT_EQ(img.rgb[static_cast<std::size_t>(i) * 3], c.r) << colors << " " << i;
      EXPECT_EQ(img.rgb[static_cast<std::size_t>(i) * 3 + 1], c.g);
      EXPECT_EQ(img.rgb[static_cast<std::size_t>(i) * 3 + 2], c.b);
    }
    std::remove(path.c_str());
  }
}

TEST(GraphPng, AFileThatCannotBeWrittenIsAnError) {
  Frame f;
  f.width = f.height = 1;
  f.pixels = {0};
  std::string error;
  EXPECT_FALSE(WritePng("/nonexistent-folder/x.png", f, error));
  EXPECT_NE(error.find("/nonexistent-folder/x.png"), std::string::npos);
}
