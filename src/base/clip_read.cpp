// A clip decoded frame by frame (base/clip.h: readClip), each converted to RGB8.
#include "base/clip.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

namespace shadelab {

namespace {

// Owns what reading a clip opens.
struct Reader {
  AVFormatContext* demuxer = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  ~Reader() {
    if (sws) sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&demuxer);
  }
};

Image8 rgbOf(Reader& r, const AVFrame* f) {
  Image8 image = Image8::create(f->width, f->height, 3);
  r.sws = sws_getCachedContext(
      r.sws, f->width, f->height, AVPixelFormat(f->format), f->width, f->height, AV_PIX_FMT_RGB24,
      SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT, nullptr, nullptr, nullptr);
  uint8_t* target[1] = {image.pixels.data()};
  int stride[1] = {image.width * 3};
  sws_scale(r.sws, f->data, f->linesize, 0, f->height, target, stride);
  return image;
}

// Every frame the decoder gives back for what it was sent (null: drain it).
Result<void> receive(Reader& r, const AVPacket* packet, DecodedClip& out, const std::string& path) {
  if (avcodec_send_packet(r.codec, packet) < 0)
    return makeError("{}: a packet does not decode", path);
  for (;;) {
    int e = avcodec_receive_frame(r.codec, r.frame);
    if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return {};
    if (e < 0) return makeError("{}: a frame does not decode", path);
    out.frames.push_back(rgbOf(r, r.frame));
    if (out.frames.size() > 100000) return makeError("{}: more than 100000 frames", path);
  }
}

}  // namespace

Result<DecodedClip> readClip(const std::string& path) {
  Reader r;
  av_log_set_level(AV_LOG_ERROR);
  if (avformat_open_input(&r.demuxer, path.c_str(), nullptr, nullptr) < 0)
    return makeError("{}: cannot open the clip", path);
  if (avformat_find_stream_info(r.demuxer, nullptr) < 0) return makeError("{}: no streams", path);
  const AVCodec* decoder = nullptr;
  int stream = av_find_best_stream(r.demuxer, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (stream < 0 || !decoder) return makeError("{}: no video stream this FFmpeg decodes", path);
  r.codec = avcodec_alloc_context3(decoder);
  r.frame = av_frame_alloc();
  r.packet = av_packet_alloc();
  if (!r.codec || !r.frame || !r.packet) return makeError("{}: out of memory", path);
  avcodec_parameters_to_context(r.codec, r.demuxer->streams[stream]->codecpar);
  if (avcodec_open2(r.codec, decoder, nullptr) < 0) return makeError("{}: cannot decode", path);
  DecodedClip out;
  out.codec = decoder->name;
  out.fps = av_q2d(av_guess_frame_rate(r.demuxer, r.demuxer->streams[stream], nullptr));
  while (av_read_frame(r.demuxer, r.packet) >= 0) {
    Result<void> got = {};
    if (r.packet->stream_index == stream) got = receive(r, r.packet, out, path);
    av_packet_unref(r.packet);
    if (!got) return got.error();
  }
  if (auto got = receive(r, nullptr, out, path); !got) return got.error();
  return out;
}

}  // namespace shadelab
