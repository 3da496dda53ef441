// SPDX-License-Identifier: MIT
// Progress of long runs on stderr, shared by the subcommands.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <mutex>
#include <string>

namespace strata::cli {

/// Progress on stderr for runs longer than a second: a live line on a terminal, else a line
/// every few seconds.
class progress_meter {
  public:
    progress_meter(std::string label, std::string unit)
        : label_(std::move(label)), unit_(std::move(unit)), tty_(isatty(2)) {}

    void update(uint64_t done, uint64_t total) {
        std::lock_guard lock(mutex_);
        const auto now = clock::now();
        const double elapsed = std::chrono::duration<double>(now - start_).count();
        const double since = std::chrono::duration<double>(now - last_).count();
        if (elapsed < 1.0 || (since < (tty_ ? 0.2 : 5.0) && done != total)) return;
        last_ = now;
        shown_ = true;
        std::fprintf(stderr, "%sstrata: %s %5.1f%% (%llu/%llu %s, %.1f s)%s", tty_ ? "\r" : "",
                     label_.c_str(), 100.0 * static_cast<double>(done) / static_cast<double>(total),
                     static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                     unit_.c_str(), elapsed, tty_ ? "" : "\n");
    }
    ~progress_meter() {
        if (shown_ && tty_) std::fputc('\n', stderr);
    }

  private:
    using clock = std::chrono::steady_clock;
    std::string label_, unit_;
    bool tty_;
    bool shown_ = false;
    std::mutex mutex_;
    clock::time_point start_ = clock::now(), last_ = clock::now();
};

} // namespace strata::cli
