// What a real decoder (FFmpeg's libavformat/libavcodec) finds in a video file, for the
// video tests: the streams, their codecs, sizes, rates and durations, every picture decoded
// to RGB and the sound decoded to mono float.
#pragma once

#ifdef DANCENET_FFMPEG

#include "dancenet/export/png.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace dancenet::exporter::testing {

struct Probe {
  int video_streams = 0, audio_streams = 0;
  std::string video_codec, audio_codec;  // FFmpeg's codec names: "h264", "aac", "gif"
  int width = 0, height = 0;
  double fps = 0;                            // the video stream's average frame rate
  double video_s = 0, audio_s = 0, file_s = 0;  // stream durations and the container's
  int audio_rate = 0;
  std::vector<Image> pictures;   // every decoded video frame, in presentation order
  std::vector<float> sound;      // the audio stream's first channel
};

inline Probe probe_video(const std::string& path) {
  Probe p;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) throw std::runtime_error("cannot open " + path);
  struct Close {
    AVFormatContext*& f;
    ~Close() { avformat_close_input(&f); }
  } close{fmt};
  if (avformat_find_stream_info(fmt, nullptr) < 0) throw std::runtime_error("no stream info in " + path);
  p.file_s = fmt->duration > 0 ? fmt->duration / double(AV_TIME_BASE) : 0;
  std::vector<AVCodecContext*> decoders(fmt->nb_streams, nullptr);
  for (unsigned i = 0; i < fmt->nb_streams; ++i) {
    const AVStream* s = fmt->streams[i];
    const AVCodecParameters* par = s->codecpar;
    const double dur = s->duration > 0 ? s->duration * av_q2d(s->time_base) : 0;
    if (par->codec_type == AVMEDIA_TYPE_VIDEO) {
      ++p.video_streams;
      p.video_codec = avcodec_get_name(par->codec_id);
      p.width = par->width;
      p.height = par->height;
      p.fps = av_q2d(s->avg_frame_rate);
      p.video_s = dur;
    } else if (par->codec_type == AVMEDIA_TYPE_AUDIO) {
      ++p.audio_streams;
      p.audio_codec = avcodec_get_name(par->codec_id);
      p.audio_rate = par->sample_rate;
      p.audio_s = dur;
    } else {
      continue;
    }
    const AVCodec* codec = avcodec_find_decoder(par->codec_id);
    decoders[i] = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(decoders[i], par);
    if (avcodec_open2(decoders[i], codec, nullptr) < 0) throw std::runtime_error("cannot open a decoder");
  }
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto drain = [&](unsigned i) {
    while (avcodec_receive_frame(decoders[i], frame) == 0) {
      if (decoders[i]->codec_type == AVMEDIA_TYPE_VIDEO) {
        Image img;
        img.width = frame->width;
        img.height = frame->height;
        img.rgb.resize(size_t(img.width) * img.height * 3);
        sws = sws_getCachedContext(sws, frame->width, frame->height, AVPixelFormat(frame->format), frame->width,
                                   frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
        std::uint8_t* dst[1] = {img.rgb.data()};
        const int stride[1] = {3 * img.width};
        sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
        p.pictures.push_back(std::move(img));
      } else if (frame->format == AV_SAMPLE_FMT_FLTP) {
        const float* d = reinterpret_cast<const float*>(frame->data[0]);
        p.sound.insert(p.sound.end(), d, d + frame->nb_samples);
      }
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    const unsigned i = unsigned(pkt->stream_index);
    if (i < decoders.size() && decoders[i] && avcodec_send_packet(decoders[i], pkt) >= 0) drain(i);
    av_packet_unref(pkt);
  }
  for (unsigned i = 0; i < decoders.size(); ++i)
    if (decoders[i]) {
      avcodec_send_packet(decoders[i], nullptr);
      drain(i);
      avcodec_free_context(&decoders[i]);
    }
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  return p;
}

// Peak signal-to-noise ratio of two RGB images of one size, in dB (infinite when equal).
inline double psnr(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return 0;
  double se = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) {
    const double d = double(a.rgb[i]) - b.rgb[i];
    se += d * d;
  }
  const double mse = se / a.rgb.size();
  return mse == 0 ? INFINITY : 10 * std::log10(255.0 * 255.0 / mse);
}

}  // namespace dancenet::exporter::testing

#endif
