// SPDX-License-Identifier: MIT
// progress_meter: "label: done/total (x %), elapsed, ETA" lines on stderr for long runs, at most one line per
// interval, thread-safe (the probes of a thread pool report into one meter).
#pragma once

#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <utility>

namespace polygrain::io {

class progress_meter {
 public:
  /// `total` units of work (probes, simulated time, ...); `out` = nullptr silences the meter.
  explicit progress_meter(std::string label, double total, std::FILE* out = stderr, double interval_seconds = 2.0)
      : m_label(std::move(label)), m_total(total), m_out(out), m_interval(interval_seconds),
        m_start(clock::now()), m_last(m_start) {}

  /// Adds `amount` units done (any thread).
  void add(double amount) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_done += amount;
    report(false);
  }
  /// Sets the units done (any thread).
  void set(double done) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_done = done;
    report(false);
  }
  /// Raises the total by `amount` (work found on the way, e.g. the probes of a state just prepared; any thread).
  void add_total(double amount) {
    std::lock_guard<std::mutex> lock(m_mutex);
    m_total += amount;
  }
  /// The final line, whatever the interval.
  void finish() {
    std::lock_guard<std::mutex> lock(m_mutex);
    report(true);
  }
  double done() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_done;
  }
  double elapsed_seconds() const { return std::chrono::duration<double>(clock::now() - m_start).count(); }

 private:
  using clock = std::chrono::steady_clock;

  static std::string duration(double s) {
    if (!std::isfinite(s)) return "?";
    char buf[32];
    long const t = long(s + 0.5);
    if (t >= 3600)
      std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
    else
      std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
    return buf;
  }

  void report(bool force) {
    if (m_out == nullptr) return;
    auto const now = clock::now();
    if (!force && std::chrono::duration<double>(now - m_last).count() < m_interval) return;
    m_last = now;
    double const elapsed = std::chrono::duration<double>(now - m_start).count();
    double const fraction = m_total > 0 ? m_done / m_total : 1.0;
    double const eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : HUGE_VAL;
    std::fprintf(m_out, "%s: %.6g/%.6g (%.1f %%), elapsed %s, ETA %s\n", m_label.c_str(), m_done, m_total,
                 100 * fraction, duration(elapsed).c_str(), force ? "0m00s" : duration(eta).c_str());
    std::fflush(m_out);
  }

  std::string m_label;
  double m_total, m_done = 0;
  std::FILE* m_out;
  double m_interval;
  clock::time_point m_start, m_last;
  mutable std::mutex m_mutex;
};

}  // namespace polygrain::io
