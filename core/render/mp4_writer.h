#pragma once
// H.264 MP4 encoder (render stage, part 3): RGB frames -> yuv420p (sws_scale) -> libx264
// through libavcodec/libavformat in-process. Written atomically: frames go to a temporary
// file beside the target, renamed over it by finish(); on error or without finish() the
// temporary is removed and the target is untouched.
#include <memory>
#include <string>
#include <vector>

#include "core/render/image.h"

namespace gaitapp {

struct VideoOptions {
  int fps = 30;                 // frames per second
  int crf = 20;                 // x264 constant rate factor (0 best .. 51 worst)
  std::string preset = "medium";  // x264 preset (ultrafast .. veryslow)
  int threads = 0;              // encoder threads (0 = libavcodec's choice: x264 takes 1.5 per core)
  /// Encoder names tried in order; the first that libavcodec has is used.
  std::vector<std::string> encoders{"libx264", "libopenh264", "mpeg4"};
};

class Mp4Writer {
 public:
  /// Opens the encoder and the temporary file. Width and height must be even (yuv420p).
  /// Throws InputError naming `path` on any failure (no encoder, folder not writable, ...).
  Mp4Writer(const std::string& path, int width, int height, const VideoOptions& options = {});
  /// Without finish(): closes and removes the temporary.
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  /// Encodes one frame (must be width x height). Throws InputError on a size mismatch.
  void addFrame(const Image& frame);
  /// Flushes the encoder, writes the trailer and renames the temporary to the target.
  void finish();

  const std::string& encoderName() const;  // encoder actually used, e.g. "libx264"
  int frameCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a video file holds, read back with libavformat/libavcodec (for tests and checks).
struct VideoInfo {
  std::string codec;        // codec name, e.g. "h264"
  std::string pixelFormat;  // e.g. "yuv420p"
  int width = 0, height = 0;
  int frames = 0;           // decoded frames
  double duration = 0;      // container duration, s
  double fps = 0;           // average frame rate
};

/// Opens `path`, decodes every frame of its first video stream and, if `firstFrame` is
/// given, converts the first decoded frame to RGB into it. Throws InputError on failure.
VideoInfo probeVideo(const std::string& path, Image* firstFrame = nullptr);

/// Decodes the video and returns the frames `indices` (0-based, presentation order) as RGB;
/// `info`, if given, receives what probeVideo returns. Throws InputError on failure or if
/// an index is not in the video.
std::vector<Image> decodeVideoFrames(const std::string& path, const std::vector<int>& indices,
                                     VideoInfo* info = nullptr);

}  // namespace gaitapp
