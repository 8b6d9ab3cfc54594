// PNG writing and reading for the Graph unit (png.hpp) with libpng's simplified and classic
// interfaces. Pictures are written with as few bits per pixel as the mode's colours need.
#include "png.hpp"

#include <png.h>

#include <cstdio>
#include <cstring>
#include <memory>

namespace graph::detail {

namespace {

struct FileCloser {
  void operator()(std::FILE *f) const { std::fclose(f); }
};

} // namespace

namespace {

// The rows of the frame; libpng's errors longjmp to WritePng's setjmp, past this function.
// No object with a destructor lives in it (a longjmp would skip the destructor).
void WriteImage(png_structp png, png_infop info, std::FILE *file, const Frame &f,
                png_byte *row) {
  const int colors = f.colorCount;
  const int depth = colors <= 2 ? 1 : colors <= 4 ? 2 : colors <= 16 ? 4 : 8;
  png_init_io(png, file);
  png_set_compression_level(png, 9);
  png_set_IHDR(png, info, static_cast<png_uint_32>(f.width), static_cast<png_uint_32>(f.height),
               depth, PNG_COLOR_TYPE_PALETTE, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_color palette[256];
  for (int i = 0; i < colors; ++i)
    palette[i] = {f.colors[static_cast<std::size_t>(i)].r, f.colors[static_cast<std::size_t>(i)].g,
                  f.colors[static_cast<std::size_t>(i)].b};
  png_set_PLTE(png, info, palette, colors);
  png_write_info(png, info);
  png_set_packing(png);
  const png_byte mask = static_cast<png_byte>(colors - 1);
  for (int y = 0; y < f.height; ++y) {
    for (int x = 0; x < f.width; ++x)
      row[static_cast<std::size_t>(x)] =
          f.pixels[static_cast<std::size_t>(y) * f.width + x] & mask;
    png_write_row(png, row);
  }
  png_write_end(png, nullptr);
}

} // namespace

bool WritePng(const std::string &path, const Frame &f, std::string &error) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  std::vector<png_byte> row(static_cast<std::size_t>(f.width));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    error = "cannot write " + path + ": libpng could not start";
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    error = "cannot write " + path;
    return false;
  }
  WriteImage(png, info, file.get(), f, row.data());
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.get()) != 0) {
    error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  return true;
}

bool ReadPng(const std::string &path, RgbImage &image, std::string &error) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    error = path + ": " + img.message;
    return false;
  }
  img.format = PNG_FORMAT_RGB;
  image.width = static_cast<int>(img.width);
  image.height = static_cast<int>(img.height);
  image.rgb.assign(PNG_IMAGE_SIZE(img), 0);
  if (!png_image_finish_read(&img, nullptr, image.rgb.data(), 0, nullptr)) {
    error = path + ": " + img.message;
    png_image_free(&img);
    return false;
  }
  return true;
}

} // namespace graph::detail
