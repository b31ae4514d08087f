// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file progress.h
/// A progress bar on standard error for runs longer than about a second; silent when standard
/// error is not a terminal (pipes, CI logs).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace driftstrip::app {

class Progress {
 public:
  Progress(long total, std::string label) : total_(total), label_(std::move(label)), start_(Clock::now()), tty_(isatty(2)) {}
  ~Progress() { finish(); }
  /// Report that `done` of `total` items are complete.
  void update(long done) {
    if (!tty_ || total_ <= 0) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 1.0 || std::chrono::duration<double>(now - last_).count() < 0.1) return;
    last_ = now;
    const int width = 30;
    const int fill = static_cast<int>(width * done / total_);
    const double eta = done > 0 ? elapsed * (total_ - done) / done : 0.0;
    std::fprintf(stderr, "\r%s [%.*s%*s] %ld/%ld  %.0f s left ", label_.c_str(), fill, "##############################",
                 width - fill, "", done, total_, eta);
    std::fflush(stderr);
    shown_ = true;
  }
  void finish() {
    if (shown_) std::fprintf(stderr, "\r%*s\r", 80, "");
    shown_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  long total_;
  std::string label_;
  Clock::time_point start_, last_{};
  bool tty_;
  bool shown_ = false;
};

}  // namespace driftstrip::app
