// PNG encoding (8-bit RGB, zlib from Debian's zlib1g) for previews.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dancenet::exporter {

// An 8-bit RGB image, row-major from the top-left, 3 bytes per pixel.
struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // width × height × 3
};

// The PNG file bytes of `image` (colour type 2, bit depth 8, filter 0 on every row, one
// IDAT chunk). Throws std::runtime_error on an empty or inconsistent image.
std::string encode_png(const Image& image);

// Decodes PNG bytes written by encode_png (8-bit RGB, non-interlaced, any row filters of
// type 0-4), checking chunk CRCs. Throws std::runtime_error on anything else or on damage.
Image decode_png(const std::string& bytes);

}  // namespace dancenet::exporter
