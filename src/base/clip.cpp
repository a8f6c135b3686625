// The clip writer (base/clip.h) over libavformat's muxers and libavcodec's encoders: libx264 in
// MP4, libvpx-vp9 in WebM, and the GIF encoder fed palette indices.
#include "base/clip.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>

#include "base/clip_palette.h"
#include "base/file.h"

namespace shadelab {

namespace fs = std::filesystem;

namespace {

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

struct Format {
  const char* muxer;
  const char* encoder;
  AVPixelFormat pixels;
};

Result<Format> formatFor(const std::string& path) {
  std::string ext = fileExtension(path);
  if (ext == "mp4") return Format{"mp4", "libx264", AV_PIX_FMT_YUV420P};
  if (ext == "webm") return Format{"webm", "libvpx-vp9", AV_PIX_FMT_YUV420P};
  if (ext == "gif") return Format{"gif", "gif", AV_PIX_FMT_PAL8};
  return makeError("-o {}: unknown clip type '.{}', expected .mp4, .webm or .gif", path, ext);
}

// Owns the muxer, the encoder and its frame; frames go in as RGB.
class FfmpegClip : public ClipWriter {
 public:
  ~FfmpegClip() override {
    if (sws_) sws_freeContext(sws_);
    av_frame_free(&frame_);
    av_packet_free(&packet_);
    avcodec_free_context(&codec_);
    if (muxer_ && muxer_->pb) avio_closep(&muxer_->pb);
    avformat_free_context(muxer_);
    if (!finished_ && !temporary_.empty()) std::remove(temporary_.c_str());
  }

  Result<void> open(const ClipDesc& d, const Format& f);
  Result<void> add(const Image8& frame) override;
  Result<void> finish() override;

 private:
  Result<void> encode(AVFrame* frame);
  Result<void> encodeGif();
  Result<void> toFrame(const Image8& image);

  ClipDesc desc_;
  Format format_{};
  AVFormatContext* muxer_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  int64_t next_ = 0;
  std::vector<Image8> kept_;  // a GIF's frames, until its palette can be built
  std::string temporary_;
  bool finished_ = false;
};

Result<void> FfmpegClip::open(const ClipDesc& d, const Format& f) {
  desc_ = d, format_ = f;
  temporary_ = d.path + ".part";
  if (int e = avformat_alloc_output_context2(&muxer_, nullptr, f.muxer, temporary_.c_str()); e < 0)
    return makeError("{}: no {} muxer: {}", d.path, f.muxer, averror(e));
  const AVCodec* encoder = avcodec_find_encoder_by_name(f.encoder);
  if (!encoder) return makeError("{}: this FFmpeg has no {} encoder", d.path, f.encoder);
  stream_ = avformat_new_stream(muxer_, nullptr);
  codec_ = avcodec_alloc_context3(encoder);
  frame_ = av_frame_alloc();
  packet_ = av_packet_alloc();
  if (!stream_ || !codec_ || !frame_ || !packet_) return makeError("{}: out of memory", d.path);
  bool pal = f.pixels == AV_PIX_FMT_PAL8;
  codec_->width = pal ? d.width : (d.width + 1) & ~1;
  codec_->height = pal ? d.height : (d.height + 1) & ~1;
  codec_->pix_fmt = f.pixels;
  // A GIF counts in hundredths of a second; the others in frames.
  codec_->time_base = pal ? AVRational{1, 100} : av_inv_q(av_d2q(d.fps, 100000));
  codec_->framerate = av_d2q(d.fps, 100000);
  codec_->gop_size = std::max(1, int(d.fps));
  if (muxer_->oformat->flags & AVFMT_GLOBALHEADER) codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  if (!pal)
    av_opt_set(codec_->priv_data, "crf",
               f.pixels == AV_PIX_FMT_YUV420P && std::string(f.encoder) == "libx264" ? "16" : "24",
               0);
  if (std::string(f.encoder) == "libx264") {
    av_opt_set(codec_->priv_data, "preset", "medium", 0);
    codec_->max_b_frames = 0;  // frames in order: a frame's packet is that frame's
  }
  if (std::string(f.encoder) == "libvpx-vp9")
    av_opt_set(codec_->priv_data, "b", "0", 0), av_opt_set(codec_->priv_data, "cpu-used", "4", 0);
  if (int e = avcodec_open2(codec_, encoder, nullptr); e < 0)
    return makeError("{}: the {} encoder refused {}x{} at {} fps: {}", d.path, f.encoder, d.width,
                     d.height, d.fps, averror(e));
  if (int e = avcodec_parameters_from_context(stream_->codecpar, codec_); e < 0)
    return makeError("{}: {}", d.path, averror(e));
  stream_->time_base = codec_->time_base;
  if (int e = avio_open(&muxer_->pb, temporary_.c_str(), AVIO_FLAG_WRITE); e < 0)
    return makeError("{}: cannot write: {}", temporary_, averror(e));
  if (int e = avformat_write_header(muxer_, nullptr); e < 0)
    return makeError("{}: {}", d.path, averror(e));
  return {};
}

Result<void> FfmpegClip::encode(AVFrame* frame) {
  if (int e = avcodec_send_frame(codec_, frame); e < 0)
    return makeError("{}: encoding: {}", desc_.path, averror(e));
  for (;;) {
    int e = avcodec_receive_packet(codec_, packet_);
    if (e == AVERROR(EAGAIN) || e == AVERROR_EOF) return {};
    if (e < 0) return makeError("{}: encoding: {}", desc_.path, averror(e));
    // Each frame lasts one frame: MP4's edit list ends with the last one's duration, and a
    // last packet without any is cut off (marked discard) by the reader.
    if (packet_->duration <= 0)
      packet_->duration =
          std::max<int64_t>(1, av_rescale_q(1, av_inv_q(codec_->framerate), codec_->time_base));
    av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    if (int w = av_interleaved_write_frame(muxer_, packet_); w < 0)
      return makeError("{}: writing: {}", desc_.path, averror(w));
  }
}

// The RGB picture into the encoder's frame, its odd last row and column repeated.
Result<void> FfmpegClip::toFrame(const Image8& image) {
  av_frame_unref(frame_);
  frame_->format = codec_->pix_fmt;
  frame_->width = codec_->width;
  frame_->height = codec_->height;
  if (int e = av_frame_get_buffer(frame_, 0); e < 0)
    return makeError("{}: {}", desc_.path, averror(e));
  Image8 rgb = convertChannels(image, 3);
  if (rgb.width != codec_->width || rgb.height != codec_->height) {
    Image8 padded = Image8::create(codec_->width, codec_->height, 3);
    for (int y = 0; y < padded.height; ++y)
      for (int x = 0; x < padded.width; ++x)
        std::copy_n(rgb.at(std::min(x, rgb.width - 1), std::min(y, rgb.height - 1)), 3,
                    padded.at(x, y));
    rgb = std::move(padded);
  }
  sws_ = sws_getCachedContext(sws_, rgb.width, rgb.height, AV_PIX_FMT_RGB24, rgb.width, rgb.height,
                              codec_->pix_fmt, SWS_BICUBIC | SWS_ACCURATE_RND | SWS_FULL_CHR_H_INT,
                              nullptr, nullptr, nullptr);
  if (!sws_)
    return makeError("{}: no RGB to {} conversion", desc_.path,
                     av_get_pix_fmt_name(codec_->pix_fmt));
  const uint8_t* source[1] = {rgb.pixels.data()};
  int stride[1] = {rgb.width * 3};
  sws_scale(sws_, source, stride, 0, rgb.height, frame_->data, frame_->linesize);
  return {};
}

Result<void> FfmpegClip::add(const Image8& image) {
  if (image.width != desc_.width || image.height != desc_.height)
    return makeError("{}: a frame of {}x{} in a {}x{} clip", desc_.path, image.width, image.height,
                     desc_.width, desc_.height);
  if (format_.pixels == AV_PIX_FMT_PAL8) {
    if (uint64_t(kept_.size() + 1) * uint64_t(image.width) * uint64_t(image.height) * 3 >
        (1ull << 30))
      return makeError(
          "{}: a GIF keeps every frame to build its palette, at most 1 GiB of them: "
          "fewer frames or a smaller size",
          desc_.path);
    kept_.push_back(convertChannels(image, 3));
    return {};
  }
  if (auto r = toFrame(image); !r) return r;
  frame_->pts = next_++;
  return encode(frame_);
}

Result<void> FfmpegClip::encodeGif() {
  ClipPalette palette = buildPalette(kept_);
  for (size_t k = 0; k < kept_.size(); ++k) {
    av_frame_unref(frame_);
    frame_->format = AV_PIX_FMT_PAL8;
    frame_->width = codec_->width;
    frame_->height = codec_->height;
    if (int e = av_frame_get_buffer(frame_, 0); e < 0)
      return makeError("{}: {}", desc_.path, averror(e));
    std::vector<uint8_t> indices = paletteIndices(palette, kept_[k]);
    for (int y = 0; y < codec_->height; ++y)
      std::copy_n(&indices[size_t(y) * size_t(codec_->width)], codec_->width,
                  frame_->data[0] + y * frame_->linesize[0]);
    auto* colors = reinterpret_cast<uint32_t*>(frame_->data[1]);
    for (size_t i = 0; i < 256; ++i) {
      auto c = i < palette.colors.size() ? palette.colors[i] : std::array<uint8_t, 3>{0, 0, 0};
      colors[i] = 0xff000000u | uint32_t(c[0]) << 16 | uint32_t(c[1]) << 8 | uint32_t(c[2]);
    }
    frame_->pts = int64_t(double(k) * 100.0 / desc_.fps + 0.5);
    if (auto r = encode(frame_); !r) return r;
  }
  return {};
}

Result<void> FfmpegClip::finish() {
  if (format_.pixels == AV_PIX_FMT_PAL8)
    if (auto r = encodeGif(); !r) return r;
  if (auto r = encode(nullptr); !r) return r;
  if (int e = av_write_trailer(muxer_); e < 0) return makeError("{}: {}", desc_.path, averror(e));
  avio_closep(&muxer_->pb);
  std::error_code ec;
  fs::rename(temporary_, desc_.path, ec);
  if (ec)
    return makeError("{}: cannot rename the finished clip into place: {}", desc_.path,
                     ec.message());
  finished_ = true;
  return {};
}

}  // namespace

bool isClipFile(const std::string& path) {
  std::string ext = fileExtension(path);
  return ext == "mp4" || ext == "webm" || ext == "gif";
}

Result<std::unique_ptr<ClipWriter>> ClipWriter::create(const ClipDesc& d) {
  auto format = formatFor(d.path);
  if (!format) return format.error();
  if (d.width < 2 || d.height < 2 || d.width > 8192 || d.height > 8192)
    return makeError("{}: a clip of {}x{}, expected 2 to 8192 pixels a side", d.path, d.width,
                     d.height);
  if (!(d.fps >= 1.0 && d.fps <= 240.0))
    return makeError("{}: {} fps, expected 1 to 240", d.path, d.fps);
  av_log_set_level(AV_LOG_ERROR);
  auto clip = std::make_unique<FfmpegClip>();
  if (auto r = clip->open(d, *format); !r) return r.error();
  return std::unique_ptr<ClipWriter>(std::move(clip));
}

}  // namespace shadelab
