#include "roam_alignment/grey_image.h"

#include <stdexcept>

namespace roam {
namespace alignment {

namespace {

struct Layout {
  int channels;
  int red, green, blue;  // byte offsets within a pixel
};

Layout layoutOf(PixelFormat format) {
  switch (format) {
    case PixelFormat::kMono8: return {1, 0, 0, 0};
    case PixelFormat::kRgb8: return {3, 0, 1, 2};
    case PixelFormat::kBgr8: return {3, 2, 1, 0};
    case PixelFormat::kRgba8: return {4, 0, 1, 2};
    case PixelFormat::kBgra8: return {4, 2, 1, 0};
  }
  throw std::invalid_argument("toGrey: unknown pixel format");
}

}  // namespace

std::optional<PixelFormat> pixelFormatFromEncoding(const std::string& encoding) {
  if (encoding == "mono8") return PixelFormat::kMono8;
  if (encoding == "rgb8") return PixelFormat::kRgb8;
  if (encoding == "bgr8") return PixelFormat::kBgr8;
  if (encoding == "rgba8") return PixelFormat::kRgba8;
  if (encoding == "bgra8") return PixelFormat::kBgra8;
  return std::nullopt;
}

GreyImage toGrey(const uint8_t* data, size_t size, int width, int height, size_t step, PixelFormat format) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("image has no pixels");
  const Layout layout = layoutOf(format);
  const size_t row_bytes = static_cast<size_t>(width) * layout.channels;
  if (step < row_bytes) throw std::invalid_argument("row step shorter than a row of pixels");
  if (size < step * (height - 1) + row_bytes) throw std::invalid_argument("data shorter than the image");

  GreyImage grey;
  grey.width = width;
  grey.height = height;
  grey.pixels.resize(static_cast<size_t>(width) * height);
  for (int v = 0; v < height; ++v) {
    const uint8_t* row = data + step * v;
    for (int u = 0; u < width; ++u) {
      const uint8_t* p = row + static_cast<size_t>(u) * layout.channels;
      // Integer weights in thousandths: exact for grey input (299 + 587 + 114 = 1000).
      grey.pixels[static_cast<size_t>(v) * width + u] =
          static_cast<uint8_t>((299 * p[layout.red] + 587 * p[layout.green] + 114 * p[layout.blue] + 500) / 1000);
    }
  }
  return grey;
}

}  // namespace alignment
}  // namespace roam
