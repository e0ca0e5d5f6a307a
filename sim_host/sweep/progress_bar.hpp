// A progress bar on stderr for the long commands (skid-sim sweep, skid-sim tune): a redrawn bar with the count, an
// extra text and the estimated time left on a terminal; one line per tenth of the work otherwise (logs, CI).
#pragma once

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace skid::sim {

class ProgressBar {
 public:
  /// what: the command in the plain lines ("skid-sim sweep"); unit: what is counted ("runs").
  ProgressBar(std::size_t total, bool on, const char* what, const char* unit)
      : total_(total), on_(on), tty_(::isatty(2) == 1), what_(what), unit_(unit), t0_(Clock::now()) {}

  /// n of the total are done; extra is shown after the count ("best cost 0.123").
  void done(std::size_t n, const std::string& extra = "") {
    if (!on_) return;
    const double el = std::chrono::duration<double>(Clock::now() - t0_).count();
    const double eta = n == 0 ? 0 : el / static_cast<double>(n) * static_cast<double>(total_ - std::min(n, total_));
    const std::string sep = extra.empty() ? "" : ", ";
    if (tty_) {
      const int w = 30, filled = static_cast<int>(w * std::min(n, total_) / std::max<std::size_t>(1, total_));
      std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu %s%s%s, ETA %.0f s ", filled, "##############################",
                   w - filled, "", n, total_, unit_, sep.c_str(), extra.c_str(), eta);
      if (n == total_) std::fprintf(stderr, "\n");
    } else {
      const std::size_t step = std::max<std::size_t>(1, total_ / 10);
      if (n % step == 0 || n == total_)
        std::fprintf(stderr, "%s: %zu/%zu %s%s%s, ETA %.0f s\n", what_, n, total_, unit_, sep.c_str(), extra.c_str(),
                     eta);
    }
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::size_t total_;
  bool on_, tty_;
  const char* what_;
  const char* unit_;
  Clock::time_point t0_;
};

}  // namespace skid::sim
