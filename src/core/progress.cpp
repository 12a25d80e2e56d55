#include "core/progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/log.hpp"

namespace riley::core {

ProgressLine::ProgressLine(double start_time, double end_time, bool enabled)
    : start_time_(start_time),
      end_time_(end_time),
      active_(enabled && isatty(STDERR_FILENO) == 1 && verbosity() != Verbosity::quiet) {}

ProgressLine::~ProgressLine() {
  finish();
}

namespace {
std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--";
  const long s = std::lround(seconds);
  if (s >= 3600) return fmt::format("{}h{:02d}m", s / 3600, static_cast<int>((s % 3600) / 60));
  if (s >= 60) return fmt::format("{}m{:02d}s", s / 60, static_cast<int>(s % 60));
  return fmt::format("{}s", s);
}
}  // namespace

std::string ProgressLine::format_line(double t, double end_time, long steps, double elapsed,
                                      double fraction_done) {
  const double rate = elapsed > 0 ? static_cast<double>(steps) / elapsed : 0.0;
  const double eta = fraction_done > 0 ? elapsed * (1.0 - fraction_done) / fraction_done : NAN;
  return fmt::format("t = {:.6g} / {:.6g} s  {:5.1f}%  {:.3g} steps/s  ETA {}", t, end_time,
                     100.0 * fraction_done, rate, format_duration(eta));
}

void ProgressLine::update(double t, long steps) {
  if (!active_) return;
  const double now = timer_.seconds();
  if (now - last_draw_ < 0.25) return;
  last_draw_ = now;
  const double span = end_time_ - start_time_;
  const double fraction = span > 0 ? std::clamp((t - start_time_) / span, 0.0, 1.0) : 1.0;
  const std::string line = format_line(t, end_time_, steps, now, fraction);
  std::fprintf(stderr, "\r%s\033[K", line.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressLine::finish() {
  if (drawn_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    drawn_ = false;
  }
}

}  // namespace riley::core
