#pragma once
// Progress reporting and cooperative cancellation, shared by every stage.
// A stage calls Report() at coarse steps and Check() inside long loops;
// both are cheap, and both may be called from a worker thread.
#include <atomic>
#include <functional>
#include <string>

namespace fc {

class Progress {
public:
  // stage: a short human name ("Solving flow"); fraction: 0..1 within the stage;
  // detail: optional text such as a residual.
  using Callback = std::function<void(const std::string& stage, double fraction, const std::string& detail)>;

  Progress() = default;
  explicit Progress(Callback callback, std::atomic<bool>* cancelFlag = nullptr)
    : CallbackFunction(std::move(callback)), CancelFlag(cancelFlag) {}

  void Report(const std::string& stage, double fraction, const std::string& detail = std::string()) const;
  // Throws fc::Cancelled when cancellation was requested.
  void Check() const;
  bool CancelRequested() const { return this->CancelFlag && this->CancelFlag->load(); }

private:
  Callback CallbackFunction;
  std::atomic<bool>* CancelFlag = nullptr;
};

} // namespace fc
