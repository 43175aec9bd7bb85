// encode_ogg_vorbis: libsndfile writing into a growing string through its virtual I/O
// callbacks, so no temporary file is needed for audio that ends up inside another file; then
// every Ogg page's serial number fixed (libogg recomputes each page's checksum).
#include "dancenet/audio/encode.hpp"

#include "sndfile_blocks.hpp"

#include <ogg/ogg.h>
#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>

namespace dancenet::audio {
namespace {

// The bytes written so far and the write position (the Ogg muxer seeks back to patch pages).
struct MemoryFile {
  std::string bytes;
  sf_count_t pos = 0;
};

sf_count_t mem_length(void* user) { return sf_count_t(static_cast<MemoryFile*>(user)->bytes.size()); }

sf_count_t mem_seek(sf_count_t offset, int whence, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  const sf_count_t base = whence == SEEK_CUR ? f->pos : whence == SEEK_END ? sf_count_t(f->bytes.size()) : 0;
  f->pos = std::max<sf_count_t>(0, base + offset);
  return f->pos;
}

sf_count_t mem_read(void* out, sf_count_t count, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  const sf_count_t n = std::clamp<sf_count_t>(sf_count_t(f->bytes.size()) - f->pos, 0, count);
  std::memcpy(out, f->bytes.data() + f->pos, size_t(n));
  f->pos += n;
  return n;
}

sf_count_t mem_write(const void* in, sf_count_t count, void* user) {
  auto* f = static_cast<MemoryFile*>(user);
  if (f->pos + count > sf_count_t(f->bytes.size())) f->bytes.resize(size_t(f->pos + count));
  std::memcpy(f->bytes.data() + f->pos, in, size_t(count));
  f->pos += count;
  return count;
}

sf_count_t mem_tell(void* user) { return static_cast<MemoryFile*>(user)->pos; }

[[noreturn]] void fail(const std::string& what, const std::string& problem) {
  throw std::runtime_error(what + ": " + problem);
}

// libsndfile gives each Ogg stream a random serial number (in every page's header, bytes
// 14–17, little-endian, under the page's CRC), so two encodings of the same samples differed
// in those bytes, and so did every web player page embedding them. A file of one logical
// stream may use any serial: a fixed one makes the same samples the same bytes.
constexpr uint32_t kSerialNumber = 0x646e6364;  // "dcnd"

void fix_serial_number(const std::string& what, std::string& ogg) {
  size_t at = 0;
  while (at + 27 <= ogg.size() && ogg.compare(at, 4, "OggS") == 0) {
    auto* header = reinterpret_cast<unsigned char*>(ogg.data() + at);
    const size_t header_size = 27 + size_t(header[26]);  // 27 bytes, then one per segment
    if (at + header_size > ogg.size()) break;
    size_t body_size = 0;
    for (size_t k = 27; k < header_size; ++k) body_size += header[k];
    if (at + header_size + body_size > ogg.size()) break;
    for (int k = 0; k < 4; ++k) header[14 + k] = (kSerialNumber >> (8 * k)) & 0xff;
    ogg_page page{header, long(header_size), header + header_size, long(body_size)};
    ogg_page_checksum_set(&page);
    at += header_size + body_size;
  }
  if (at != ogg.size()) fail(what, "the Vorbis encoder wrote Ogg pages that do not parse");
}

}  // namespace

std::string encode_ogg_vorbis(const std::string& what, const std::vector<float>& mono, int sample_rate, double quality) {
  if (sample_rate < 8000 || sample_rate > 192000)
    fail(what, "sample rate " + std::to_string(sample_rate) + " Hz is outside 8000..192000 Hz");
  if (!(quality >= 0 && quality <= 1)) fail(what, "Vorbis quality must be in [0, 1]");
  if (mono.empty()) fail(what, "refusing to encode zero-length audio");
  for (float s : mono)
    if (!std::isfinite(s)) fail(what, "refusing to encode non-finite (NaN or infinite) samples");
  SF_VIRTUAL_IO io{mem_length, mem_seek, mem_read, mem_write, mem_tell};
  MemoryFile file;
  SF_INFO info{};
  info.samplerate = sample_rate;
  info.channels = 1;
  info.format = SF_FORMAT_OGG | SF_FORMAT_VORBIS;
  {
    std::string error;
    std::unique_ptr<SNDFILE, int (*)(SNDFILE*)> sf(
        open_sndfile([&] { return sf_open_virtual(&io, SFM_WRITE, &info, &file); }, error), sf_close);
    if (!sf) fail(what, "cannot start the Vorbis encoder: " + error);
    sf_command(sf.get(), SFC_SET_VBR_ENCODING_QUALITY, &quality, sizeof quality);
    sf_command(sf.get(), SFC_SET_CLIPPING, nullptr, SF_TRUE);
    if (!write_in_blocks(sf.get(), mono.data(), mono.size()))
      fail(what, std::string("Vorbis encoding failed: ") + sf_strerror(sf.get()));
  }  // closing flushes the last Ogg pages
  fix_serial_number(what, file.bytes);
  return std::move(file.bytes);
}

}  // namespace dancenet::audio
