// Progress of a long run on stderr: nothing for the first 2 s, then a line at most every
// 5 s with the fraction done and an estimate of the time left, so a run that takes long says
// so while it runs. Call tick(done) often; it reads the clock only every `stride` calls.
// The environment variable DEMEFG_PROGRESS_AFTER (seconds) moves the first line (0: at
// once), for tests that must not depend on the machine's speed.
#pragma once

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace demefg::cases {

class Progress {
  public:
    /// `what`: the run ("restitution kernel run"); `total`: the work it expects (steps).
    Progress(std::string what, double total, std::string unit = "steps")
        : what_(std::move(what)), unit_(std::move(unit)), total_(total),
          start_(std::chrono::steady_clock::now()) {
        if (const char* after = std::getenv("DEMEFG_PROGRESS_AFTER"))
            quiet_seconds_ = std::atof(after);
    }

    void tick(double done) {
        if (++calls_ % stride != 0) return;
        const double elapsed = seconds();
        if (elapsed < quiet_seconds_ || elapsed - last_ < interval_seconds) return;
        last_ = elapsed;
        const double fraction = total_ > 0 ? done / total_ : 0.0;
        if (fraction > 0.0 && fraction <= 1.0)
            std::fprintf(stderr,
                         "demefg: %s: %.0f %% (%.3g of %.3g %s), %.0f s, about %.0f s left\n",
                         what_.c_str(), 100.0 * fraction, done, total_, unit_.c_str(), elapsed,
                         elapsed * (1.0 - fraction) / fraction);
        else
            std::fprintf(stderr, "demefg: %s: %.3g %s, %.0f s\n", what_.c_str(), done,
                         unit_.c_str(), elapsed);
    }

  private:
    static constexpr long stride = 1 << 14;
    static constexpr double interval_seconds = 5.0;
    double quiet_seconds_ = 2.0;
    double seconds() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }
    std::string what_, unit_;
    double total_;
    std::chrono::steady_clock::time_point start_;
    long calls_ = 0;
    double last_ = -interval_seconds; // the first line comes at quiet_seconds
};

} // namespace demefg::cases
