// PNG files of the Graph unit's pictures, through libpng: a Frame (what the screen shows)
// written as an indexed-colour PNG with the palette's colours, and read back as RGB (for the
// tests that compare pictures).
#pragma once

#include <string>
#include <vector>

#include "device.hpp"

namespace graph::detail {

/// Writes the frame to `path`; on failure returns false with the reason in `error`.
bool WritePng(const std::string &path, const Frame &frame, std::string &error);

/// An image as 8-bit RGB triples, row by row.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
/// Reads any PNG as RGB; false with the reason in `error` when it cannot.
bool ReadPng(const std::string &path, RgbImage &image, std::string &error);

} // namespace graph::detail
