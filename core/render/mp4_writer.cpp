#include "core/render/mp4_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>

#include <unistd.h>

#include "core/common/error.h"

namespace gaitapp {

namespace {
std::string averror(int err) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(err, buf, sizeof buf);
  return buf;
}
}  // namespace

struct Mp4Writer::Impl {
  std::string path, tmpPath, encoder;
  int width = 0, height = 0, frames = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* yuv = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool headerWritten = false, finished = false;

  [[noreturn]] void fail(const std::string& what, int err = 0) {
    throw InputError(path + ": cannot write MP4: " + what + (err ? ": " + averror(err) : std::string()));
  }

  // Sends a frame (nullptr = flush) and writes every packet the encoder returns.
  void encode(AVFrame* frame) {
    int err = avcodec_send_frame(codec, frame);
    if (err < 0) fail("encoding failed", err);
    while ((err = avcodec_receive_packet(codec, packet)) >= 0) {
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      err = av_interleaved_write_frame(fmt, packet);
      if (err < 0) fail("writing a packet failed", err);
    }
    if (err != AVERROR(EAGAIN) && err != AVERROR_EOF) fail("encoding failed", err);
  }

  void release() {
    sws_freeContext(sws);
    sws = nullptr;
    av_packet_free(&packet);
    av_frame_free(&yuv);
    avcodec_free_context(&codec);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
      fmt = nullptr;
    }
  }
};

Mp4Writer::Mp4Writer(const std::string& path, int width, int height, const VideoOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  m.width = width;
  m.height = height;
  // libav* print per-encoder banners at INFO level; keep warnings and errors only.
  if (av_log_get_level() > AV_LOG_WARNING) av_log_set_level(AV_LOG_WARNING);
  try {
    if (width <= 0 || height <= 0 || width % 2 || height % 2)
      m.fail("frame size must be positive and even for yuv420p, got " + std::to_string(width) + "x" +
             std::to_string(height));
    if (options.fps <= 0) m.fail("fps must be positive, got " + std::to_string(options.fps));
    // Temporary in the same folder, so that the final rename is atomic.
    const std::filesystem::path target(path);
    m.tmpPath = (target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()))).string();
    // First available encoder.
    const AVCodec* enc = nullptr;
    for (const std::string& name : options.encoders)
      if ((enc = avcodec_find_encoder_by_name(name.c_str()))) break;
    if (!enc) m.fail("none of the requested encoders is available in libavcodec");
    m.encoder = enc->name;
    int err = avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmpPath.c_str());
    if (err < 0 || !m.fmt) m.fail("cannot create the MP4 muxer", err);
    m.stream = avformat_new_stream(m.fmt, nullptr);
    m.codec = avcodec_alloc_context3(enc);
    if (!m.stream || !m.codec) m.fail("out of memory");
    // Encoder settings: yuv420p, constant frame rate, x264 quality controls.
    m.codec->width = width;
    m.codec->height = height;
    m.codec->pix_fmt = AV_PIX_FMT_YUV420P;
    m.codec->time_base = AVRational{1, options.fps};
    m.codec->framerate = AVRational{options.fps, 1};
    m.codec->gop_size = options.fps * 2;
    m.codec->thread_count = std::max(0, options.threads);
    if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    if (m.encoder == "libx264") {
      av_opt_set(m.codec->priv_data, "preset", options.preset.c_str(), 0);
      av_opt_set(m.codec->priv_data, "crf", std::to_string(options.crf).c_str(), 0);
    } else {
      m.codec->bit_rate = static_cast<int64_t>(width) * height * options.fps / 8;  // ~0.125 bit/pixel
    }
    if ((err = avcodec_open2(m.codec, enc, nullptr)) < 0) m.fail("cannot open encoder " + m.encoder, err);
    if ((err = avcodec_parameters_from_context(m.stream->codecpar, m.codec)) < 0) m.fail("codec parameters", err);
    m.stream->time_base = m.codec->time_base;
    m.stream->avg_frame_rate = m.codec->framerate;
    // Frame buffers and the RGB -> YUV converter.
    m.yuv = av_frame_alloc();
    m.packet = av_packet_alloc();
    if (!m.yuv || !m.packet) m.fail("out of memory");
    m.yuv->format = AV_PIX_FMT_YUV420P;
    m.yuv->width = width;
    m.yuv->height = height;
    if ((err = av_frame_get_buffer(m.yuv, 0)) < 0) m.fail("frame buffer", err);
    m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BICUBIC, nullptr,
                           nullptr, nullptr);
    if (!m.sws) m.fail("cannot create the RGB -> yuv420p converter");
    if ((err = avio_open(&m.fmt->pb, m.tmpPath.c_str(), AVIO_FLAG_WRITE)) < 0) m.fail("cannot open " + m.tmpPath, err);
    AVDictionary* mux = nullptr;
    av_dict_set(&mux, "movflags", "+faststart", 0);
    err = avformat_write_header(m.fmt, &mux);
    av_dict_free(&mux);
    if (err < 0) m.fail("cannot write the MP4 header", err);
    m.headerWritten = true;
  } catch (...) {
    m.release();
    if (!m.tmpPath.empty()) std::remove(m.tmpPath.c_str());
    throw;
  }
}

Mp4Writer::~Mp4Writer() {
  if (!impl_) return;
  impl_->release();
  if (!impl_->finished && !impl_->tmpPath.empty()) std::remove(impl_->tmpPath.c_str());
}

void Mp4Writer::addFrame(const Image& frame) {
  Impl& m = *impl_;
  if (m.finished) m.fail("addFrame after finish");
  if (frame.width != m.width || frame.height != m.height)
    m.fail("frame " + std::to_string(m.frames) + " is " + std::to_string(frame.width) + "x" +
           std::to_string(frame.height) + ", expected " + std::to_string(m.width) + "x" + std::to_string(m.height));
  int err = av_frame_make_writable(m.yuv);
  if (err < 0) m.fail("frame buffer", err);
  const uint8_t* src[1] = {frame.rgb.data()};
  const int stride[1] = {3 * frame.width};
  sws_scale(m.sws, src, stride, 0, m.height, m.yuv->data, m.yuv->linesize);
  m.yuv->pts = m.frames++;
  m.encode(m.yuv);
}

void Mp4Writer::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  try {
    // Drain the encoder, close the file, then move it into place.
    m.encode(nullptr);
    int err = av_write_trailer(m.fmt);
    if (err < 0) m.fail("cannot write the MP4 trailer", err);
    if ((err = avio_closep(&m.fmt->pb)) < 0) m.fail("closing " + m.tmpPath, err);
    std::error_code ec;
    std::filesystem::rename(m.tmpPath, m.path, ec);
    if (ec) m.fail("cannot rename " + m.tmpPath + ": " + ec.message());
    m.finished = true;
  } catch (...) {
    m.release();
    std::remove(m.tmpPath.c_str());
    m.tmpPath.clear();
    throw;
  }
  m.release();
}

const std::string& Mp4Writer::encoderName() const { return impl_->encoder; }
int Mp4Writer::frameCount() const { return impl_->frames; }

namespace {
// Opens `path`, decodes every frame of its first video stream in presentation order and
// calls onFrame(index, frame) for each. Throws InputError on failure.
VideoInfo decodeVideo(const std::string& path, const std::function<void(int, const AVFrame*)>& onFrame) {
  auto fail = [&](const std::string& what, int err) {
    throw InputError(path + ": cannot read video: " + what + (err ? ": " + averror(err) : std::string()));
  };
  AVFormatContext* fmt = nullptr;
  int err = avformat_open_input(&fmt, path.c_str(), nullptr, nullptr);
  if (err < 0) fail("open", err);
  AVCodecContext* dec = nullptr;
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  VideoInfo info;
  try {
    if ((err = avformat_find_stream_info(fmt, nullptr)) < 0) fail("stream info", err);
    const AVCodec* codec = nullptr;
    const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
    if (si < 0 || !codec) fail("no decodable video stream", si < 0 ? si : 0);
    const AVStream* st = fmt->streams[si];
    dec = avcodec_alloc_context3(codec);
    avcodec_parameters_to_context(dec, st->codecpar);
    if ((err = avcodec_open2(dec, codec, nullptr)) < 0) fail("open decoder", err);
    info.codec = avcodec_get_name(st->codecpar->codec_id);
    const char* pf = av_get_pix_fmt_name(static_cast<AVPixelFormat>(st->codecpar->format));
    info.pixelFormat = pf ? pf : "";
    info.width = st->codecpar->width;
    info.height = st->codecpar->height;
    info.duration = fmt->duration > 0 ? fmt->duration / static_cast<double>(AV_TIME_BASE) : 0;
    info.fps = st->avg_frame_rate.den ? av_q2d(st->avg_frame_rate) : 0;
    // Decode everything, counting frames.
    auto drain = [&]() {
      while (avcodec_receive_frame(dec, frame) >= 0) onFrame(info.frames++, frame);
    };
    while (av_read_frame(fmt, packet) >= 0) {
      if (packet->stream_index == si && avcodec_send_packet(dec, packet) >= 0) drain();
      av_packet_unref(packet);
    }
    avcodec_send_packet(dec, nullptr);
    drain();
  } catch (...) {
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&dec);
    avformat_close_input(&fmt);
    throw;
  }
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return info;
}

// A decoded frame as RGB.
Image toRgb(const AVFrame* frame) {
  Image out(frame->width, frame->height);
  SwsContext* sws = sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
                                   frame->height, AV_PIX_FMT_RGB24, SWS_BICUBIC, nullptr, nullptr, nullptr);
  uint8_t* dst[1] = {out.rgb.data()};
  const int stride[1] = {3 * frame->width};
  sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
  sws_freeContext(sws);
  return out;
}
}  // namespace

VideoInfo probeVideo(const std::string& path, Image* firstFrame) {
  return decodeVideo(path, [&](int index, const AVFrame* frame) {
    if (index == 0 && firstFrame) *firstFrame = toRgb(frame);
  });
}

std::vector<Image> decodeVideoFrames(const std::string& path, const std::vector<int>& indices, VideoInfo* info) {
  std::vector<Image> out(indices.size());
  std::vector<bool> found(indices.size(), false);
  const VideoInfo v = decodeVideo(path, [&](int index, const AVFrame* frame) {
    for (size_t k = 0; k < indices.size(); ++k)
      if (indices[k] == index) out[k] = toRgb(frame), found[k] = true;
  });
  for (size_t k = 0; k < indices.size(); ++k)
    if (!found[k])
      throw InputError(path + ": cannot read video: frame " + std::to_string(indices[k]) + " requested, the video has " +
                       std::to_string(v.frames));
  if (info) *info = v;
  return out;
}

}  // namespace gaitapp
