// A slide on a base disc of the event-driven asperity oracle in closed form
// (oracles/asperity/event_driven.cpp): events from the energy integral, times by quadrature.
// Internal to the oracle.
#pragma once

#include "oracles/asperity/segment.hpp"
#include "oracles/common/brent_root.hpp"

#include <gsl/gsl_integration.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace demefg::oracle::asperity_detail {

/// Sliding on base disc j in closed form, with the interface of CvodeSession. On the circle
/// x = X_j + R (cos g, sin g) the energy integral gives g'^2 = a - k sin g, k = 2 g/R,
/// a = g'(0)^2 + k sin g(0); every root function of the segment is then a function of the angle
/// alone -- the gap to disc i 2 D R cos g + const (D = X_j - X_i), the normal force
/// 3 g sin g - R a, the substrate R sin g - r, the ends X_j + R cos g - x, the reversal
/// g'^2 = 0 -- so each event's angle is an acos or asin, and the motion between events is
/// monotonic in the angle (it reverses only where g' = 0, itself an event). The time to an
/// angle is t = int dg / |g'|, by Gauss-Legendre quadrature on panels doubled until two
/// successive sums agree to 1e-13; at a reversal end the integrand's 1/sqrt singularity is
/// removed by g = g_r -+ u^2. Samples between events invert t(g) by Brent's method.
class SlidePath {
  public:
    SlidePath(const Segment& seg, const std::vector<int>& directions, double t0, double angle,
              double rate, double stop)
        : seg_(seg), directions_(directions), stop_(stop), found_(seg.roots.size(), 0) {
        const double R = seg.big_radius;
        k_ = 2.0 * seg.in->gravity / R;
        a_ = rate * rate + k_ * std::sin(angle);
        q_ = a_ / k_;
        // The side of the top a reversal lies on: sin g = q on both; the product form of
        // q - sin g is exact near the one the motion meets.
        if (q_ <= 1.0) reversal_low_ = std::asin(q_);
        start_piece(t0, angle,
                    rate != 0.0 ? (rate > 0.0 ? 1 : -1) : (std::cos(angle) > 0.0 ? -1 : 1),
                    rate == 0.0);
    }

    bool advance(double t_out) {
        if (event_time_ <= t_out && event_time_ <= stop_) {
            std::fill(found_.begin(), found_.end(), 0);
            found_[event_root_] = 1;
            time_ = event_time_;
            angle_ = event_angle_;
            const bool reversal = seg_.roots[event_root_].kind == Root::reversal;
            rate_ = reversal ? 0.0 : sense_ * std::sqrt(rate_squared(angle_));
            if (reversal) start_piece(time_, angle_, -sense_, true);
            return true;
        }
        time_ = std::min(t_out, stop_);
        const double elapsed = time_ - piece_time_;
        if (elapsed <= 0.0) {
            angle_ = piece_angle_;
        } else {
            const double end = std::isfinite(event_angle_) ? event_angle_ : piece_angle_;
            angle_ = end == piece_angle_
                         ? piece_angle_ // no event: balanced on the top, at rest
                         : detail::brent_root([&](double g) { return time_to(g) - elapsed; },
                                              std::min(piece_angle_, end),
                                              std::max(piece_angle_, end), "asperity slide sample");
        }
        rate_ = sense_ * std::sqrt(rate_squared(angle_));
        return false;
    }
    double time() const { return time_; }
    /// (angle, angular rate) at time().
    double state(std::size_t i) const { return i == 0 ? angle_ : rate_; }
    std::vector<int> roots_found() const { return found_; }
    long num_steps() const { return 0; }

  private:
    /// g'^2 at angle g >= 0; exact near a reversal angle by sin a - sin b = 2 cos((a+b)/2)
    /// sin((a-b)/2).
    double rate_squared(double g) const {
        if (!(q_ <= 1.0)) return k_ * (q_ - std::sin(g));
        const double r =
            g <= 0.5 * std::numbers::pi ? reversal_low_ : std::numbers::pi - reversal_low_;
        return std::max(0.0, 2.0 * k_ * std::cos(0.5 * (r + g)) * std::sin(0.5 * (r - g)));
    }

    /// The time from the reversal angle r to the angle at distance d from it, on the side
    /// `side` (+1: g = r + d) [s]: g = r + side u^2 makes the integrand smooth,
    /// dt = 2 du / sqrt(2 k |cos(r + side u^2/2)| sin(u^2/2)/u^2).
    double time_from_reversal(double r, int side, double d) const {
        const auto f = [&](double u) {
            const double d2 = u * u;
            const double sinc = d2 == 0.0 ? 0.5 : std::sin(0.5 * d2) / d2;
            return 2.0 /
                   std::sqrt(2.0 * k_ * std::abs(std::cos(r + 0.5 * double(side) * d2)) * sinc);
        };
        return quadrature(f, 0.0, std::sqrt(d));
    }

    /// The time from the piece's start to angle g within the piece [s].
    double time_to(double g) const {
        if (g == piece_angle_) return 0.0;
        if (piece_from_rest_) // the start is a reversal angle
            return time_from_reversal(piece_angle_, sense_, std::abs(g - piece_angle_));
        if (event_is_reversal_) { // the end is: the whole piece less what is left of it
            const double r = event_angle_;
            return time_from_reversal(r, -sense_, std::abs(r - piece_angle_)) -
                   time_from_reversal(r, -sense_, std::abs(r - g));
        }
        const auto f = [&](double x) { return 1.0 / std::sqrt(rate_squared(x)); };
        return std::abs(quadrature(f, piece_angle_, g));
    }

    /// Gauss-Legendre (16 points) on 2^m equal panels, m doubled until two sums agree.
    template <class F> static double quadrature(const F& f, double lo, double hi) {
        static const std::unique_ptr<gsl_integration_glfixed_table,
                                     decltype(&gsl_integration_glfixed_table_free)>
            table(gsl_integration_glfixed_table_alloc(16), &gsl_integration_glfixed_table_free);
        gsl_function fn;
        fn.function = [](double x, void* p) { return (*static_cast<const F*>(p))(x); };
        fn.params = const_cast<F*>(&f);
        double previous = gsl_integration_glfixed(&fn, lo, hi, table.get());
        for (int panels = 2; panels <= 4096; panels *= 2) {
            double sum = 0.0;
            for (int i = 0; i < panels; ++i)
                sum += gsl_integration_glfixed(&fn, lo + (hi - lo) * i / panels,
                                               lo + (hi - lo) * (i + 1) / panels, table.get());
            if (std::abs(sum - previous) <= 1e-13 * std::abs(sum)) return sum;
            previous = sum;
        }
        throw std::runtime_error("asperity slide: the time quadrature did not converge");
    }

    /// The piece from angle g at time t moving with `sense` (+1: g increasing); its first event.
    void start_piece(double t, double g, int sense, bool from_rest) {
        piece_time_ = t;
        piece_angle_ = g;
        sense_ = sense;
        piece_from_rest_ = from_rest;
        event_angle_ = std::numeric_limits<double>::quiet_NaN();
        event_time_ = std::numeric_limits<double>::infinity();
        event_is_reversal_ = false;
        double best = std::numeric_limits<double>::infinity();
        const auto& xs = seg_.in->surface.centre_x;
        const double R = seg_.big_radius, xb = xs[std::size_t(seg_.base)];
        const double grav = seg_.in->gravity;
        for (std::size_t i = 0; i < seg_.roots.size(); ++i) {
            const RootSpec& r = seg_.roots[i];
            // The angles where root i vanishes, and whether it then falls in time (per unit
            // angular rate sense): a crossing counts if it is ahead and in the root's direction.
            std::array<double, 2> at{std::nan(""), std::nan("")};
            std::array<double, 2> slope{0.0, 0.0}; // d(root)/dg at each
            switch (r.kind) {
            case Root::contact: { // D^2 + R^2 + 2 D R cos g - R_i^2 - offset, D = X_j - X_i
                const double D = xb - xs[std::size_t(r.base)];
                const double Ri = seg_.in->radius + seg_.in->surface.radius[std::size_t(r.base)];
                const double c = (Ri * Ri + r.offset - D * D - R * R) / (2.0 * D * R);
                if (std::abs(c) <= 1.0) {
                    at[0] = std::acos(c);
                    slope[0] = -2.0 * D * R * std::sin(at[0]);
                }
                break;
            }
            case Root::substrate:  // R sin g - r
            case Root::lift_off:   // 3 g sin g - R a - offset
            case Root::reversal: { // a - k sin g (= g'^2)
                const double level = r.kind == Root::substrate  ? seg_.in->radius / R
                                     : r.kind == Root::lift_off ? (R * a_ + r.offset) / (3.0 * grav)
                                                                : q_;
                const double scale = r.kind == Root::reversal ? -k_ : 1.0;
                if (std::abs(level) <= 1.0) {
                    const double low = r.kind == Root::reversal ? reversal_low_ : std::asin(level);
                    at = {low, std::numbers::pi - low};
                    slope = {scale * std::cos(at[0]), scale * std::cos(at[1])};
                }
                break;
            }
            case Root::past_end: { // X_j + R cos g - x_end
                const double c = ((r.base == 0 ? xs.front() : xs.back()) - xb) / R;
                if (std::abs(c) <= 1.0) {
                    at[0] = std::acos(c);
                    slope[0] = -R * std::sin(at[0]);
                }
                break;
            }
            case Root::window:
                throw std::logic_error("SlidePath: a flight root in a slide");
            }
            for (int m = 0; m < 2; ++m) {
                if (std::isnan(at[m])) continue;
                const double ahead = double(sense) * (at[m] - g);
                if (!(ahead > 0.0)) continue;
                const double change = slope[m] * double(sense); // d(root)/dt per |g'|
                const int dir = directions_[i];
                if (r.kind != Root::reversal) {
                    if (dir < 0 && !(change < 0.0)) continue;
                    if (dir > 0 && !(change > 0.0)) continue;
                } else if (!(change < 0.0)) { // g'^2 falls to zero: moving uphill
                    continue;
                }
                if (ahead < best) {
                    best = ahead;
                    event_root_ = i;
                    event_angle_ = at[m];
                    event_is_reversal_ = r.kind == Root::reversal;
                }
            }
        }
        if (std::isfinite(best)) event_time_ = t + time_to(event_angle_);
    }

    const Segment& seg_;
    const std::vector<int>& directions_;
    double stop_;
    double k_ = 0, a_ = 0, q_ = 0, reversal_low_ = 0;
    double piece_time_ = 0, piece_angle_ = 0;
    int sense_ = 1;
    bool piece_from_rest_ = false, event_is_reversal_ = false;
    double event_angle_ = 0, event_time_ = 0;
    std::size_t event_root_ = 0;
    double time_ = 0, angle_ = 0, rate_ = 0;
    std::vector<int> found_;
};

} // namespace demefg::oracle::asperity_detail
