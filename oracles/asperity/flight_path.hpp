// A flight of the event-driven asperity oracle in closed form (oracles/asperity/event_driven.cpp):
// the parabola, and each root function of the segment as a polynomial in time whose earliest
// crossing is found by first_crossing (polynomial_crossing.hpp). Internal to the oracle.
#pragma once

#include "oracles/asperity/polynomial_crossing.hpp"
#include "oracles/asperity/segment.hpp"

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <vector>

namespace demefg::oracle::asperity_detail {

/// A flight under gravity in closed form, with the interface of CvodeSession so that a segment's
/// event handling is shared: p(t) = p0 + v0 (t - t0) + a (t - t0)^2 / 2, a = (0, -g), and each
/// root function of the segment (the same g_i as `roots`, minus the same offsets) a polynomial
/// in t - t0 whose earliest crossing in its direction is found by first_crossing.
class FlightPath {
  public:
    FlightPath(const Segment& seg, double t0, Vec2 p0, Vec2 v0, double stop,
               const std::vector<int>& directions)
        : t0_(t0), time_(t0), p0_(p0), v0_(v0), gravity_(seg.in->gravity),
          found_(seg.roots.size(), 0) {
        const double horizon = stop - t0;
        const auto& xs = seg.in->surface.centre_x;
        const double g = gravity_;
        for (std::size_t i = 0; i < seg.roots.size(); ++i) {
            const RootSpec& r = seg.roots[i];
            Quartic q{0.0, 0.0, 0.0, 0.0, 0.0};
            switch (r.kind) {
            case Root::contact: { // |d0 + v0 t + a t^2/2|^2 - (r + r_j)^2 - offset
                const double dx = p0.x - xs[std::size_t(r.base)], dy = p0.y;
                q = {seg.contact_function(r.base, p0) - r.offset, 2.0 * (dx * v0.x + dy * v0.y),
                     v0.x * v0.x + v0.y * v0.y - g * dy, -g * v0.y, 0.25 * g * g};
                break;
            }
            case Root::substrate:
                q = {p0.y - seg.in->radius - r.offset, v0.y, -0.5 * g, 0.0, 0.0};
                break;
            case Root::window:
                q = {p0.x - (r.base == 0 ? seg.x_lo : seg.x_hi), v0.x, 0.0, 0.0, 0.0};
                break;
            case Root::past_end:
                q = {p0.x - (r.base == 0 ? xs.front() : xs.back()), v0.x, 0.0, 0.0, 0.0};
                break;
            case Root::lift_off:
            case Root::reversal:
                throw std::logic_error("FlightPath: a sliding root in a flight");
            }
            if (horizon <= 0.0) continue;
            const std::optional<double> t = first_crossing(q, directions[i], horizon);
            if (t && (!event_ || *t < *event_)) {
                event_ = t;
                event_root_ = i;
            }
        }
    }

    /// Moves to t_out, or to the earliest event before it (returns true then).
    bool advance(double t_out) {
        const bool root = event_ && t0_ + *event_ <= t_out;
        elapsed_ = root ? *event_ : t_out - t0_;
        time_ = t0_ + elapsed_;
        if (root) {
            std::fill(found_.begin(), found_.end(), 0);
            found_[event_root_] = 1;
        }
        return root;
    }
    double time() const { return time_; }
    /// (x, y, vx, vy) at time().
    double state(std::size_t i) const {
        const double t = elapsed_;
        switch (i) {
        case 0:
            return p0_.x + v0_.x * t;
        case 1:
            return p0_.y + v0_.y * t - 0.5 * gravity_ * t * t;
        case 2:
            return v0_.x;
        default:
            return v0_.y - gravity_ * t;
        }
    }
    std::vector<int> roots_found() const { return found_; }
    long num_steps() const { return 0; }

  private:
    double t0_, time_, elapsed_ = 0.0; ///< start, now, and now - start [s]
    Vec2 p0_, v0_;
    double gravity_;
    std::optional<double> event_; ///< earliest root, in seconds after t0
    std::size_t event_root_ = 0;
    std::vector<int> found_;
};

} // namespace demefg::oracle::asperity_detail
