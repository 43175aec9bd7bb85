// PNG chunks (length, type, data, CRC-32) around a zlib stream of filtered rows.
#include "dancenet/export/png.hpp"

#include <zlib.h>

#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace dancenet::exporter {
namespace {

constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<char>((v >> shift) & 0xff));
}

std::uint32_t get_u32(const std::string& s, size_t at) {
  return (std::uint32_t(std::uint8_t(s[at])) << 24) | (std::uint32_t(std::uint8_t(s[at + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[at + 2])) << 8) | std::uint32_t(std::uint8_t(s[at + 3]));
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = std::string(type, 4) + data;
  out += body;
  put_u32(out, static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())));
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  return pa <= pb && pa <= pc ? a : (pb <= pc ? b : c);
}

[[noreturn]] void bad(const std::string& why) { throw std::runtime_error("PNG: " + why); }

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgb.size() != size_t(image.width) * image.height * 3)
    throw std::runtime_error("PNG: image of " + std::to_string(image.width) + "×" + std::to_string(image.height) +
                             " with " + std::to_string(image.rgb.size()) + " bytes");
  const size_t row = size_t(image.width) * 3;
  std::string raw;
  raw.reserve((row + 1) * image.height);
  for (int y = 0; y < image.height; ++y) {
    raw.push_back(0);  // filter type 0: none (previews are small; zlib does the work)
    raw.append(reinterpret_cast<const char*>(image.rgb.data() + y * row), row);
  }
  uLongf size = compressBound(raw.size());
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), raw.size(), 6) != Z_OK)
    throw std::runtime_error("PNG: zlib compression failed");
  z.resize(size);
  std::string out(reinterpret_cast<const char*>(kSignature), 8);
  std::string ihdr;
  put_u32(ihdr, image.width);
  put_u32(ihdr, image.height);
  ihdr += std::string("\x08\x02\x00\x00\x00", 5);  // depth 8, RGB, deflate, filter 0, no interlace
  put_chunk(out, "IHDR", ihdr);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", "");
  return out;
}

Image decode_png(const std::string& bytes) {
  if (bytes.size() < 8 || std::memcmp(bytes.data(), kSignature, 8) != 0) bad("not a PNG signature");
  Image img;
  std::string z;
  bool end = false;
  for (size_t at = 8; !end;) {
    if (at + 12 > bytes.size()) bad("truncated chunk");
    const std::uint32_t len = get_u32(bytes, at);
    if (len > bytes.size() - at - 12) bad("chunk longer than the file");
    const std::string type = bytes.substr(at + 4, 4);
    const std::string data = bytes.substr(at + 8, len);
    const std::uint32_t crc = get_u32(bytes, at + 8 + len);
    const std::string body = type + data;
    if (crc != crc32(0, reinterpret_cast<const Bytef*>(body.data()), body.size())) bad("CRC mismatch in " + type);
    if (type == "IHDR") {
      if (len != 13) bad("IHDR length");
      img.width = static_cast<int>(get_u32(data, 0));
      img.height = static_cast<int>(get_u32(data, 4));
      if (data.substr(8, 5) != std::string("\x08\x02\x00\x00\x00", 5)) bad("not 8-bit RGB non-interlaced");
      if (img.width <= 0 || img.height <= 0 || size_t(img.width) * img.height > (1u << 28)) bad("absurd size");
    } else if (type == "IDAT") {
      z += data;
    } else if (type == "IEND") {
      end = true;
    }
    at += 12 + len;
  }
  if (img.width == 0) bad("no IHDR");
  const size_t row = size_t(img.width) * 3;
  std::string raw((row + 1) * img.height, '\0');
  uLongf size = raw.size();
  if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size, reinterpret_cast<const Bytef*>(z.data()), z.size()) != Z_OK ||
      size != raw.size())
    bad("corrupt image data");
  img.rgb.resize(row * img.height);
  for (int y = 0; y < img.height; ++y) {
    const int filter = std::uint8_t(raw[y * (row + 1)]);
    const std::uint8_t* in = reinterpret_cast<const std::uint8_t*>(raw.data()) + y * (row + 1) + 1;
    std::uint8_t* out = img.rgb.data() + y * row;
    const std::uint8_t* up = y ? out - row : nullptr;
    for (size_t x = 0; x < row; ++x) {
      const int a = x >= 3 ? out[x - 3] : 0, b = up ? up[x] : 0, c = (up && x >= 3) ? up[x - 3] : 0;
      int pred = 0;
      switch (filter) {
        case 0: pred = 0; break;
        case 1: pred = a; break;
        case 2: pred = b; break;
        case 3: pred = (a + b) / 2; break;
        case 4: pred = paeth(a, b, c); break;
        default: bad("unknown row filter");
      }
      out[x] = static_cast<std::uint8_t>(in[x] + pred);
    }
  }
  return img;
}

}  // namespace dancenet::exporter
