// write_video: frames from VideoFrames, rendered in parallel batches, converted to the
// encoder's pixel format, encoded and muxed by FFmpeg's libraries into a temporary file that
// is renamed into place (core::write_file_atomically). Without FFmpeg (the build did not find
// its -dev packages) the checks say so and nothing is written.
#include "dancenet/export/video.hpp"

#include "dancenet/audio/io.hpp"
#include "dancenet/core/atomic_file.hpp"
#include "dancenet/core/text.hpp"
#include "dancenet/core/threads.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#ifdef DANCENET_FFMPEG
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <ostream>
#endif

namespace dancenet::exporter {

void check_video(const std::string& path, const VideoOptions& o) {
  const std::string ext = core::lower_extension(path);
  auto bad = [&](const std::string& why) { throw std::runtime_error("cannot write '" + path + "': " + why); };
  if (ext != ".mp4" && ext != ".gif") bad("a video is .mp4 or .gif, not '" + ext + "'");
  if (!video_supported()) bad("this build lacks FFmpeg (install libavcodec-dev libavformat-dev libswscale-dev and rebuild)");
  if (o.width < 64 || o.height < 64 || o.width > 3840 || o.height > 2160 || o.width % 2 || o.height % 2)
    bad("video size " + std::to_string(o.width) + "×" + std::to_string(o.height) +
        " (width and height must be even, 64..3840 × 64..2160)");
  if (ext == ".gif" && size_t(o.width) * o.height > size_t(1280) * 720) bad("a .gif is at most 1280×720 pixels");
  if (!std::isfinite(o.seconds) || o.seconds < 0) bad("--seconds must be a number >= 0");
  if (ext == ".mp4") {
    if (o.music.empty()) bad("an .mp4 needs the song (no audio given)");
    if (!std::filesystem::is_regular_file(o.music)) bad("the song '" + o.music + "' is not a file");
  }
}

#ifndef DANCENET_FFMPEG

bool video_supported() { return false; }

void write_video(const std::string& path, const motion::Motion&, const VideoOptions& options) {
  check_video(path, options);  // throws: this build lacks FFmpeg
}

#else

bool video_supported() { return true; }

namespace {

bool is_gif(const std::string& path) { return core::lower_extension(path) == ".gif"; }

constexpr int kAudioRate = 48000;  // AAC's usual rate; the song is resampled to it (audio::load_audio)

std::string av_error(int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buf, sizeof buf);
  return buf;
}

void check_av(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string(what) + ": " + av_error(code));
}

struct CodecFree {
  void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameFree {
  void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketFree {
  void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsFree {
  void operator()(SwsContext* s) const { sws_freeContext(s); }
};
struct FormatFree {
  void operator()(AVFormatContext* f) const {
    if (f->pb) {
      av_freep(&f->pb->buffer);
      avio_context_free(&f->pb);
    }
    avformat_free_context(f);
  }
};
using Codec = std::unique_ptr<AVCodecContext, CodecFree>;
using Frame = std::unique_ptr<AVFrame, FrameFree>;

// libavformat writes through these into the atomic writer's stream. They return an AVERROR
// rather than throw: an exception must not unwind through FFmpeg's C frames.
int write_packet(void* opaque, std::uint8_t* buf, int size) {  // FFmpeg 5.1: not const
  auto& out = *static_cast<std::ostream*>(opaque);
  out.write(reinterpret_cast<const char*>(buf), size);
  return out ? size : AVERROR(EIO);
}
std::int64_t seek(void* opaque, std::int64_t offset, int whence) {
  auto& out = *static_cast<std::ostream*>(opaque);
  if (whence & AVSEEK_SIZE) {
    const auto here = out.tellp();
    out.seekp(0, std::ios::end);
    const auto size = out.tellp();
    out.seekp(here);
    return out ? std::int64_t(size) : AVERROR(EIO);
  }
  whence &= ~AVSEEK_FORCE;
  out.seekp(offset, whence == SEEK_END ? std::ios::end : whence == SEEK_CUR ? std::ios::cur : std::ios::beg);
  return out ? std::int64_t(out.tellp()) : AVERROR(EIO);
}

const AVCodec* video_encoder(bool gif) {
  if (gif) return avcodec_find_encoder(AV_CODEC_ID_GIF);
  if (const AVCodec* x264 = avcodec_find_encoder_by_name("libx264")) return x264;
  return avcodec_find_encoder(AV_CODEC_ID_H264);
}

// One output stream: its encoder and the muxer it feeds.
struct Encoder {
  AVFormatContext* fmt;
  AVStream* stream;
  Codec ctx;
  std::unique_ptr<AVPacket, PacketFree> packet{av_packet_alloc()};
  // Video: libavcodec 59's encoders leave packets without a duration, so the muxer would
  // end the stream at the last frame's start, one frame short; each lasts one tick (1 / fps).
  bool one_tick_packets = false;

  // Sends `frame` (null: flush) and muxes every packet that comes out.
  void send(AVFrame* frame) {
    check_av(avcodec_send_frame(ctx.get(), frame), "encoding");
    for (;;) {
      const int r = avcodec_receive_packet(ctx.get(), packet.get());
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return;
      check_av(r, "encoding");
      if (one_tick_packets && packet->duration <= 0) packet->duration = 1;
      av_packet_rescale_ts(packet.get(), ctx->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check_av(av_interleaved_write_frame(fmt, packet.get()), "writing");
    }
  }
};

Encoder open_encoder(AVFormatContext* fmt, const AVCodec* codec, const std::function<void(AVCodecContext*)>& setup) {
  if (!codec) throw std::runtime_error("FFmpeg has no encoder for this format");
  Encoder e{fmt, avformat_new_stream(fmt, nullptr), Codec(avcodec_alloc_context3(codec))};
  if (!e.stream || !e.ctx || !e.packet) throw std::runtime_error("out of memory");
  setup(e.ctx.get());
  if (fmt->oformat->flags & AVFMT_GLOBALHEADER) e.ctx->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  check_av(avcodec_open2(e.ctx.get(), codec, nullptr), codec->name);
  check_av(avcodec_parameters_from_context(e.stream->codecpar, e.ctx.get()), codec->name);
  e.stream->time_base = e.ctx->time_base;
  return e;
}

Frame picture(AVPixelFormat format, int width, int height) {
  Frame f(av_frame_alloc());
  if (!f) throw std::runtime_error("out of memory");
  f->format = format;
  f->width = width;
  f->height = height;
  check_av(av_frame_get_buffer(f.get(), 0), "frame buffer");
  return f;
}

// The song as AAC: mono samples at kAudioRate, sent in the encoder's frame size, interleaved
// with the video by time.
struct AudioTrack {
  Encoder enc;
  std::vector<float> samples;
  size_t sent = 0;

  // Encodes the samples before `until_s` seconds (the last, partial, encoder frame only
  // once they reach the end).
  void encode_until(double until_s) {
    const size_t end = std::min(samples.size(), size_t(std::max(0.0, until_s) * kAudioRate + 0.5));
    const int frame_size = enc.ctx->frame_size;
    const bool small_last = enc.ctx->codec->capabilities & AV_CODEC_CAP_VARIABLE_FRAME_SIZE ||
                            enc.ctx->codec->capabilities & AV_CODEC_CAP_SMALL_LAST_FRAME;
    while (sent < end && (end - sent >= size_t(frame_size) || end == samples.size())) {
      Frame f(av_frame_alloc());
      const size_t n = std::min(size_t(frame_size), samples.size() - sent);
      f->format = enc.ctx->sample_fmt;
      f->sample_rate = kAudioRate;
      f->nb_samples = small_last ? int(n) : frame_size;
      check_av(av_channel_layout_copy(&f->ch_layout, &enc.ctx->ch_layout), "audio frame");
      check_av(av_frame_get_buffer(f.get(), 0), "audio frame");
      float* data = reinterpret_cast<float*>(f->data[0]);
      std::fill_n(data, f->nb_samples, 0.0f);
      std::copy_n(samples.begin() + sent, n, data);
      f->pts = std::int64_t(sent);
      sent += n;
      enc.send(f.get());
    }
  }
};

void encode(std::ostream& out, const std::string& path, const motion::Motion& motion, const VideoOptions& o) {
  av_log_set_level(AV_LOG_ERROR);  // libx264 reports its statistics at AV_LOG_INFO; errors come as exceptions
  const bool gif = is_gif(path);
  const int fps = gif ? kGifFps : kVideoFps;
  std::vector<float> song;
  double seconds = o.seconds > 0 ? o.seconds : gif ? kGifSeconds : 0;
  if (gif) {
    seconds = std::min(seconds, motion.frames() / double(motion.fps));
  } else {
    song = audio::load_audio(o.music, kAudioRate).samples;
    const double song_s = double(song.size()) / kAudioRate;
    seconds = seconds > 0 ? std::min(seconds, song_s) : song_s;
    song.resize(std::min(song.size(), size_t(std::llround(seconds * kAudioRate))));
  }
  const int frames = std::max(1, int(std::lround(seconds * fps)));
  const VideoFrames pictures(motion, frames, fps, o.width, o.height);

  AVFormatContext* raw = nullptr;
  check_av(avformat_alloc_output_context2(&raw, nullptr, gif ? "gif" : "mp4", nullptr), "muxer");
  const std::unique_ptr<AVFormatContext, FormatFree> fmt(raw);
  constexpr int kIoBuffer = 1 << 16;
  auto* io_buffer = static_cast<unsigned char*>(av_malloc(kIoBuffer));
  fmt->pb = avio_alloc_context(io_buffer, kIoBuffer, 1, &out, nullptr, write_packet, seek);
  if (!io_buffer || !fmt->pb) throw std::runtime_error("out of memory");
  fmt->flags |= AVFMT_FLAG_CUSTOM_IO;

  const AVPixelFormat pix = gif ? AV_PIX_FMT_RGB8 : AV_PIX_FMT_YUV420P;
  Encoder video = open_encoder(fmt.get(), video_encoder(gif), [&](AVCodecContext* c) {
    c->width = o.width;
    c->height = o.height;
    c->time_base = {1, fps};
    c->framerate = {fps, 1};
    c->pix_fmt = pix;
    if (!gif) {
      // swscale's RGB → YUV uses BT.601 coefficients, limited range: say so, so players agree.
      c->colorspace = AVCOL_SPC_SMPTE170M;
      c->color_range = AVCOL_RANGE_MPEG;
      c->gop_size = 2 * fps;  // a key frame every 2 s, for seeking
      av_opt_set(c->priv_data, "preset", "veryfast", 0);
      av_opt_set(c->priv_data, "crf", "20", 0);
    }
  });
  video.one_tick_packets = true;
  std::unique_ptr<AudioTrack> sound;
  if (!gif) {
    sound.reset(new AudioTrack{open_encoder(fmt.get(), avcodec_find_encoder(AV_CODEC_ID_AAC), [](AVCodecContext* c) {
                                 c->sample_fmt = AV_SAMPLE_FMT_FLTP;
                                 c->sample_rate = kAudioRate;
                                 c->time_base = {1, kAudioRate};
                                 c->bit_rate = 128000;
                                 av_channel_layout_default(&c->ch_layout, 1);
                               }),
                               std::move(song)});
  }
  check_av(avformat_write_header(fmt.get(), nullptr), "writing the header");

  // Batches of frames: rendered and converted on every thread, then encoded in order.
  const int batch = 2 * core::num_threads();
  std::vector<Frame> slots;
  for (int i = 0; i < batch; ++i) slots.push_back(picture(pix, o.width, o.height));
  for (int first = 0; first < frames; first += batch) {
    const int count = std::min(batch, frames - first);
    core::parallel_for_each(count, [&](int i) {
      const Image img = pictures.frame(first + i);
      AVFrame* f = slots[i].get();
      if (av_frame_make_writable(f) < 0) throw std::runtime_error("frame buffer");
      const std::uint8_t* src[1] = {img.rgb.data()};
      const int stride[1] = {3 * img.width};
      // A converter of its own per picture: a converter carries its dithering from one
      // picture to the next, so sharing one per thread made the bytes depend on which
      // thread was free first (two exports of one dance differed). Made one at a time:
      // swscale's set-up is not documented as thread-safe.
      std::unique_ptr<SwsContext, SwsFree> scaler;
#pragma omp critical(dancenet_sws_context)
      scaler.reset(sws_getContext(o.width, o.height, AV_PIX_FMT_RGB24, o.width, o.height, pix, SWS_BILINEAR, nullptr,
                                  nullptr, nullptr));
      if (!scaler) throw std::runtime_error("no pixel format conversion to " + std::string(av_get_pix_fmt_name(pix)));
      sws_scale(scaler.get(), src, stride, 0, img.height, f->data, f->linesize);
      f->pts = first + i;
    });
    for (int i = 0; i < count; ++i) {
      video.send(slots[i].get());
      if (sound) sound->encode_until(double(first + i + 1) / fps);
      if (o.progress) o.progress(first + i + 1, frames);
    }
  }
  video.send(nullptr);
  if (sound) {
    sound->encode_until(double(sound->samples.size()) / kAudioRate);
    sound->enc.send(nullptr);
  }
  check_av(av_write_trailer(fmt.get()), "writing the trailer");
  avio_flush(fmt->pb);
  if (fmt->pb->error < 0) check_av(fmt->pb->error, "writing");
}

}  // namespace

void write_video(const std::string& path, const motion::Motion& motion, const VideoOptions& options) {
  check_video(path, options);
  core::write_file_atomically(path, [&](std::ostream& out) { encode(out, path, motion, options); });
}

#endif

}  // namespace dancenet::exporter
