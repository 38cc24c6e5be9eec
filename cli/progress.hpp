// A one-line progress report on stderr (label: done/total, rate, time left),
// redrawn in place, for work long enough to wonder about; log lines can be
// printed above it. A run with stages (the study's cases) restarts it with a
// new label and total, and the rate and time left are then the stage's own.
// Silent when stderr is not a terminal unless forced, so logs and pipes stay
// clean. Every command's progress goes through this one class.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace fc::cli {

class Progress {
 public:
  explicit Progress(bool force = false) : enabled_(force || isatty(STDERR_FILENO)) {}
  Progress(std::string label, std::uint64_t total, bool force = false) : Progress(force) {
    restart(std::move(label), total);
  }
  ~Progress() { finish(); }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // A new stage: its label, its total, its own clock.
  void restart(std::string label, std::uint64_t total) {
    label_ = std::move(label);
    total_ = total;
    start_ = drawn_ = Clock::now();  // the first draw waits too: a rate needs some time
    last_done_ = UINT64_MAX;         // nothing of this stage drawn yet
  }

  // Redraws at most every 250 ms, and always once the stage is done.
  void update(std::uint64_t done) {
    if (!enabled_) return;
    const auto now = Clock::now();
    if (done < total_ && now - drawn_ < std::chrono::milliseconds(250)) return;
    if (done >= total_ && last_done_ == done) return;  // the final count is already on screen
    drawn_ = now;
    last_done_ = done;
    const double secs = std::chrono::duration<double>(now - start_).count();
    const double rate = secs > 0 ? done / secs : 0;
    const double left = rate > 0 && done < total_ ? (total_ - done) / rate : 0;
    std::fprintf(stderr, "\r\x1b[K%s: %llu/%llu (%.0f/s, %.0f s left)", label_.c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_), rate, left);
    std::fflush(stderr);
    shown_ = true;
  }

  // Prints a line above the progress line (which the next update redraws).
  void log(const std::string& line) {
    std::fprintf(stderr, "%s%s\n", shown_ ? "\r\x1b[K" : "", line.c_str());
    shown_ = false;
  }

  // Ends the progress line, leaving its last state on the terminal.
  void finish() {
    if (shown_) std::fputc('\n', stderr);
    shown_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_;
  bool shown_ = false;
  std::string label_;
  std::uint64_t total_ = 0, last_done_ = 0;
  Clock::time_point start_{}, drawn_{};
};

}  // namespace fc::cli
