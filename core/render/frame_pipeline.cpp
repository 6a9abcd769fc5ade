#include "core/render/frame_pipeline.h"

#include <chrono>

#include "core/common/error.h"

namespace gaitapp {

namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

FramePipeline::FramePipeline(Consumer consume, int slots) : consume_(std::move(consume)) {
  GAITAPP_DEMAND(slots >= 1, "FramePipeline needs at least one slot");
  buffers_.resize(slots);
  for (int i = 0; i < slots; ++i) free_.push_back(i);
  thread_ = std::thread([this] { run(); });
}

FramePipeline::~FramePipeline() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    queued_.clear();
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

// Consumer thread: takes queued buffers in order until stopped; the first exception stops it.
void FramePipeline::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || !queued_.empty(); });
    if (queued_.empty()) return;
    const int i = queued_.front();
    queued_.pop_front();
    lock.unlock();
    const auto t0 = Clock::now();
    std::exception_ptr error;
    try {
      consume_(buffers_[i]);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    consumeMs_ += msSince(t0);
    free_.push_back(i);
    if (error) {
      error_ = error;
      stop_ = true;
      queued_.clear();
    }
    changed_.notify_all();
    if (error) return;
  }
}

void FramePipeline::rethrowLocked() {
  if (error_) std::rethrow_exception(error_);
}

Image& FramePipeline::acquire() {
  std::unique_lock<std::mutex> lock(mutex_);
  GAITAPP_DEMAND(!finished_ && acquired_ < 0, "FramePipeline::acquire after finish or twice without submit");
  const auto t0 = Clock::now();
  changed_.wait(lock, [&] { return error_ || !free_.empty(); });
  waitMs_ += msSince(t0);
  rethrowLocked();
  acquired_ = free_.front();
  free_.pop_front();
  return buffers_[acquired_];
}

void FramePipeline::submit() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    GAITAPP_DEMAND(acquired_ >= 0, "FramePipeline::submit without acquire");
    rethrowLocked();
    queued_.push_back(acquired_);
    acquired_ = -1;
  }
  changed_.notify_all();
}

void FramePipeline::finish() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (finished_) return;
    changed_.wait(lock, [&] { return error_ || (queued_.empty() && free_.size() + (acquired_ >= 0) == buffers_.size()); });
    stop_ = true;
    finished_ = true;
  }
  changed_.notify_all();
  thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  rethrowLocked();
}

double FramePipeline::consumeMs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return consumeMs_;
}
double FramePipeline::waitMs() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return waitMs_;
}

}  // namespace gaitapp
