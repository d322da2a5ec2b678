#include "chromocap/platform/png_file.h"

#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

namespace chromocap::platform {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

std::string errnoText() { return std::strerror(errno); }

}  // namespace

Status writePng(const std::string& path, const RgbImageView& image) {
  if (image.empty()) return Status::error(path + ": refusing to write an empty image");
  const std::string temp = path + ".tmp";
  {
    FilePtr file(std::fopen(temp.c_str(), "wb"));
    if (!file) return Status::error(temp + ": cannot create: " + errnoText());
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!info) {
      png_destroy_write_struct(&png, nullptr);
      return Status::error(path + ": libpng could not start");
    }
    if (setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::remove(temp.c_str());
      return Status::error(path + ": libpng failed while writing");
    }
    png_init_io(png, file.get());
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, const_cast<png_bytep>(image.row(y)));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    if (std::fflush(file.get()) != 0) {
      std::remove(temp.c_str());
      return Status::error(temp + ": write failed: " + errnoText());
    }
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    std::remove(temp.c_str());
    return Status::error(path + ": cannot rename from " + temp + ": " + errnoText());
  }
  return Status::ok();
}

Result<RgbImage> readPng(const std::string& path) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&img, path.c_str()))
    return Result<RgbImage>::error(path + ": not a readable PNG: " + img.message);
  img.format = PNG_FORMAT_RGB;
  RgbImage out(static_cast<int>(img.width), static_cast<int>(img.height));
  if (!png_image_finish_read(&img, nullptr, out.data(), 0, nullptr)) {
    std::string message = img.message;
    png_image_free(&img);
    return Result<RgbImage>::error(path + ": corrupt PNG: " + message);
  }
  return out;
}

}  // namespace chromocap::platform
