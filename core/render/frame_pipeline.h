#pragma once
// A bounded queue of frames between a producer (the caller: rendering) and a consumer on its
// own thread (encoding), so that frame N + 1 is drawn while frame N is encoded. A fixed set
// of frame buffers circulates; nothing is allocated per frame once every buffer has been
// filled once.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "core/render/image.h"

namespace gaitapp {

class FramePipeline {
 public:
  using Consumer = std::function<void(const Image&)>;
  /// Starts the consumer thread with `slots` (>= 1) frame buffers.
  explicit FramePipeline(Consumer consume, int slots = 3);
  /// Without finish(): stops after the frame being consumed; queued frames are dropped.
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  /// A free buffer to fill (holding whatever an earlier frame left in it); blocks while every
  /// buffer is queued. Rethrows the consumer's exception if it failed.
  Image& acquire();
  /// Queues the buffer of the last acquire() for the consumer.
  void submit();
  /// Waits until every queued frame is consumed and stops the thread. Rethrows the
  /// consumer's exception if it failed.
  void finish();

  double consumeMs() const;  // total time inside the consumer, ms
  double waitMs() const;     // total time acquire() waited for a free buffer, ms

 private:
  void run();
  void rethrowLocked();

  Consumer consume_;
  std::vector<Image> buffers_;
  std::deque<int> free_, queued_;
  int acquired_ = -1;
  bool stop_ = false, finished_ = false;
  std::exception_ptr error_;
  double consumeMs_ = 0, waitMs_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;
};

}  // namespace gaitapp
