// Event-driven hard-disc motion on an asperity surface; see oracles/asperity/event_driven.hpp.
#include "oracles/asperity/event_driven.hpp"

#include "oracles/asperity/flight_path.hpp"
#include "oracles/asperity/segment.hpp"
#include "oracles/asperity/slide_path.hpp"

#include "oracles/common/argument_checks.hpp"
#include "oracles/common/cvode_session.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace demefg::oracle {
namespace {

using namespace asperity_detail;
using detail::format_number;

// Integration and event settings, each with its reason.
// atol = rtol * scale: positions scale with R = r + r_j, speeds with the speed scale.
constexpr double touch_tolerance_factor = 100.0; // a support touches if |gap| <= 100 rtol R:
                                                 // the root's state error is ~rtol R
constexpr double slack_fraction = 1e-14;         // root slack of a touching support, in units of R
constexpr double step_fraction = 0.1;            // max step: 1/10 of the time to cross a base disc
                                      // radius, so no brief grazing contact is stepped over
constexpr double slide_give_up = 1e3;  // a slide longer than 1e3 sqrt(R/g) has no event: bug
constexpr long max_events = 5'000'000; // e < 1 ends every Zeno sequence far sooner
constexpr long max_collisions_per_event = 1000; // sequential impulses in a valley converge
                                                // geometrically; beyond this, plastic

/// The one piece CVODE integrates: sliding along the substrate, x'' = 0 (flights and slides on
/// a base disc are closed-form: FlightPath, SlidePath).
int rhs(double /*t*/, N_Vector y, N_Vector ydot, void* /*data*/) {
    const double* u = N_VGetArrayPointer(y);
    double* du = N_VGetArrayPointer(ydot);
    du[0] = u[1];
    du[1] = 0.0;
    return 0;
}

int roots(double /*t*/, N_Vector y, double* g, void* data) {
    const auto& s = *static_cast<const Segment*>(data);
    const double* u = N_VGetArrayPointer(y);
    const Vec2 p = s.position(u);
    const auto& xs = s.in->surface.centre_x;
    for (std::size_t i = 0; i < s.roots.size(); ++i) {
        const RootSpec& r = s.roots[i];
        switch (r.kind) {
        case Root::contact:
            g[i] = s.contact_function(r.base, p) - r.offset;
            break;
        case Root::substrate:
            g[i] = p.y - s.in->radius - r.offset;
            break;
        case Root::lift_off: // roots of a slide on a base disc: SlidePath's
        case Root::reversal:
            g[i] = 1.0;
            break;
        case Root::window:
            g[i] = r.base == 0 ? p.x - s.x_lo : p.x - s.x_hi;
            break;
        case Root::past_end:
            g[i] = r.base == 0 ? p.x - xs.front() : p.x - xs.back();
            break;
        }
    }
    return 0;
}

class EventDrivenSolver {
  public:
    explicit EventDrivenSolver(const AsperityInput& in) : in_(in) {
        const auto& s = in.surface;
        min_base_radius_ = *std::min_element(s.radius.begin(), s.radius.end());
        max_base_radius_ = *std::max_element(s.radius.begin(), s.radius.end());
        window_ = 2.0 * (s.centre_x.back() - s.centre_x.front()) / double(s.size() - 1);
        speed_scale_ = std::max(std::hypot(in.start_vx, in.start_vy),
                                std::sqrt(in.gravity * min_base_radius_));
        t_ = 0.0;
        p_ = {in.start_x, in.start_y};
        v_ = {in.start_vx, in.start_vy};
        result_.initial_energy = kinetic();
        hit_.assign(s.size(), false);
    }

    AsperityResult run() {
        if (in_.sample_interval > 0.0) {
            record_sample(false);
            advance_sample_clock();
        }
        resolve_contacts(); // the start may touch (it does: on top of the first base disc)
        long events = 0;
        while (mode_ != AsperityMode::rest && !ended_ && !trapped_in_pocket()) {
            if (++events > max_events)
                throw std::runtime_error("asperity event-driven solver: more than " +
                                         std::to_string(max_events) + " events without rest");
            integrate_segment();
        }
        record_sample(true);
        if (result_.trapped) {
            result_.rest_x = p_.x;
            result_.rest_y = p_.y;
            result_.rest_valley = valley_of(in_.surface, p_.x);
            result_.time_to_rest = t_;
            result_.energy_dissipated = dissipated_;
            return std::move(result_);
        }
        if (ended_) {
            result_.time_to_rest = t_;
            result_.energy_dissipated = dissipated_;
            return std::move(result_);
        }
        result_.rest_x = p_.x;
        result_.rest_y = p_.y;
        result_.rest_valley = valley_of(in_.surface, p_.x);
        result_.time_to_rest = t_;
        result_.energy_dissipated = result_.initial_energy - potential();
        return std::move(result_);
    }

  private:
    /// Touching the substrate in a pocket with too little energy to climb out (see
    /// AsperityResult::trapped); energy only falls, so the pocket holds the disc for good.
    bool trapped_in_pocket() {
        // On the substrate: sliding on it, or just bounced off it (the DEM's first touch).
        if (std::abs(p_.y - in_.radius) > 10.0 * touch_tolerance(in_.radius)) return false;
        const int k = valley_of(in_.surface, p_.x);
        if (!(pocket_free_play(in_.surface, k, in_.radius) > 0.0)) return false;
        const double escape = pocket_escape_height(in_.surface, k, in_.radius);
        const double mechanical = kinetic() + in_.mass * in_.gravity * p_.y;
        result_.trapped = mechanical < in_.mass * in_.gravity * escape;
        return result_.trapped;
    }

    double kinetic() const { return 0.5 * in_.mass * dot(v_, v_); }
    double potential() const { return in_.mass * in_.gravity * (p_.y - in_.start_y); }
    double big_radius(int j) const { return in_.radius + in_.surface.radius[std::size_t(j)]; }
    double touch_tolerance(double big) const {
        return touch_tolerance_factor * std::max(in_.relative_tolerance, 1e-13) * big;
    }

    void record_sample(bool force) {
        if (!force && in_.sample_interval <= 0.0) return;
        AsperitySample s;
        s.time = t_;
        s.x = p_.x;
        s.y = p_.y;
        s.vx = v_.x;
        s.vy = v_.y;
        s.mode = mode_;
        s.base = mode_ == AsperityMode::sliding ? base_ : -1;
        s.kinetic = kinetic();
        s.potential = potential();
        s.dissipated = dissipated_;
        result_.samples.push_back(s);
    }

    /// The supports touching now: base discs within reach and the substrate.
    std::vector<int> touching() const {
        std::vector<int> out;
        for (std::size_t j = 0; j < in_.surface.size(); ++j) {
            const double big = big_radius(int(j));
            if (std::abs(p_.x - in_.surface.centre_x[j]) > big) continue;
            // 10 tolerances: a root is located within one slack (one tolerance) of the support
            if (std::abs(base_gap(in_.surface, int(j), in_.radius, p_.x, p_.y)) <=
                10.0 * touch_tolerance(big))
                out.push_back(int(j));
        }
        if (std::abs(p_.y - in_.radius) <= 10.0 * touch_tolerance(in_.radius)) out.push_back(-1);
        return out;
    }

    Vec2 support_normal(int j) const {
        return j < 0 ? Vec2{0.0, 1.0} : base_normal(in_.surface, j, p_.x, p_.y);
    }

    void add_collision(int j, double vn) {
        AsperityCollision c;
        c.time = t_;
        c.x = p_.x;
        c.y = p_.y;
        c.base = j;
        const Vec2 n = support_normal(j);
        c.contact_angle = std::atan2(n.y, n.x);
        c.normal_speed_before = -vn;
        c.normal_speed_after = -in_.restitution * vn;
        c.energy_lost = 0.5 * in_.mass * (1.0 - in_.restitution * in_.restitution) * vn * vn;
        if (j >= 0 && !hit_[std::size_t(j)]) {
            c.primary = true;
            hit_[std::size_t(j)] = true;
        }
        result_.collision_loss += c.energy_lost;
        dissipated_ += c.energy_lost;
        result_.collisions.push_back(c);
    }

    /// Collisions with every approaching support, then the next mode (see the header).
    void resolve_contacts() {
        const std::vector<int> supports = touching();
        const double tiny = 1e-14 * speed_scale_;
        bool collided = false;
        for (long k = 0;; ++k) {
            int worst = 0;
            double worst_vn = -tiny;
            for (int j : supports) {
                const double vn = dot(v_, support_normal(j));
                if (vn < worst_vn) {
                    worst_vn = vn;
                    worst = j;
                }
            }
            if (worst_vn >= -tiny) break;
            if (k >= max_collisions_per_event) { // plastic: remove what still approaches
                for (int j : supports) {
                    const double vn = dot(v_, support_normal(j));
                    if (vn < 0.0) collide(v_, support_normal(j), 0.0);
                }
                break;
            }
            const Vec2 n = support_normal(worst);
            const double vn = collide(v_, n, in_.restitution);
            add_collision(worst, vn);
            collided = true;
        }
        std::vector<int> slow;
        for (int j : supports)
            if (dot(v_, support_normal(j)) < in_.chatter_speed) slow.push_back(j);
        if (slow.size() >= 2) { // at rest between two supports
            const double lost = kinetic();
            result_.chatter_loss += lost;
            dissipated_ += lost;
            v_ = {0.0, 0.0};
            mode_ = AsperityMode::rest;
            return;
        }
        if (slow.size() == 1) {
            const int j = slow.front();
            const Vec2 n = support_normal(j);
            const double vn = dot(v_, n);
            if (vn != 0.0) {
                const double lost = 0.5 * in_.mass * vn * vn;
                result_.chatter_loss += lost;
                dissipated_ += lost;
                v_.x -= vn * n.x;
                v_.y -= vn * n.y;
                if (collided) ++result_.chatter_ends;
            }
            if (j < 0) {
                if (std::abs(v_.x) < in_.chatter_speed) { // at rest on the substrate
                    const double lost = kinetic();
                    result_.chatter_loss += lost;
                    dissipated_ += lost;
                    v_ = {0.0, 0.0};
                    mode_ = AsperityMode::rest;
                    return;
                }
                start_substrate();
                return;
            }
            const double gamma = std::atan2(n.y, n.x);
            const double big = big_radius(j);
            const double gamma_dot = (-v_.x * std::sin(gamma) + v_.y * std::cos(gamma)) / big;
            if (in_.gravity * std::sin(gamma) - big * gamma_dot * gamma_dot >= 0.0) {
                start_sliding(j, gamma, gamma_dot);
                return;
            }
            ++result_.lift_offs; // grazing: the curvature of the flight exceeds the disc's
        }
        mode_ = AsperityMode::flight;
        base_ = -1;
    }

    void note_base(int j) {
        if (j != last_base_ && last_base_ >= 0 && j >= 0) ++result_.transfers;
        if (j >= 0) last_base_ = j;
    }

    void start_sliding(int j, double gamma, double gamma_dot) {
        mode_ = AsperityMode::sliding;
        base_ = j;
        gamma_ = gamma;
        gamma_dot_ = gamma_dot;
        const double big = big_radius(j);
        p_ = {in_.surface.centre_x[std::size_t(j)] + big * std::cos(gamma), big * std::sin(gamma)};
        v_ = {-big * gamma_dot * std::sin(gamma), big * gamma_dot * std::cos(gamma)};
        note_base(j);
    }

    void start_substrate() {
        mode_ = AsperityMode::substrate;
        base_ = -1;
        p_.y = in_.radius;
        v_.y = 0.0;
    }

    /// The gap to support j grows with positive curvature: v_t^2/R - g n_y >= 0.
    bool leaving_convexly(int j) const {
        const Vec2 n = support_normal(j);
        const double u = dot(v_, n);
        return u >= 0.0 && (dot(v_, v_) - u * u) / big_radius(j) - in_.gravity * n.y >= 0.0;
    }

    /// Contact roots for the base discs whose reach overlaps [lo, hi], except `skip`.
    void add_contact_roots(Segment& seg, double lo, double hi, int skip) const {
        const auto& s = in_.surface;
        for (std::size_t j = 0; j < s.size(); ++j) {
            if (int(j) == skip) continue;
            const double big = big_radius(int(j));
            if (s.centre_x[j] + big < lo || s.centre_x[j] - big > hi) continue;
            const double value = seg.contact_function(int(j), p_);
            const bool touches =
                std::abs(std::sqrt(std::max(value + big * big, 0.0)) - big) <= touch_tolerance(big);
            // A touching support's root starts at +slack: CVODE's masking of roots that are
            // exactly zero at t0 is not relied on, and a departure with zero normal speed
            // (lift-off) cannot produce a round-off root at once. The slack, 1e-14 R, is above
            // the round-off of the gap (~1e-16 R) and below the lowest bounce resolved,
            // chatter_speed^2/(2g) >= 5e-14 m (chatter_speed >= 1e-6 m/s is required).
            // A disc leaving a support with a convex gap (v_t^2/R > g n_y: lift-off) cannot come
            // back soon; its root gets the larger slack of the integration error, 100 rtol R,
            // so that CVODE's interpolation error is not taken for a return.
            const double slack =
                2.0 * big *
                (leaving_convexly(int(j)) ? touch_tolerance(big) : slack_fraction * big);
            seg.roots.push_back({Root::contact, int(j), touches ? value - slack : 0.0, touches});
        }
    }

    /// The substrate's session, restarted at t_ (reused across segments: a new session per
    /// segment would cost its allocations each time).
    CvodeSession& session_for(std::span<const double> y0, double rtol,
                              std::span<const double> atol) {
        if (!substrate_session_)
            substrate_session_ =
                std::make_unique<CvodeSession>(&rhs, &segment_, t_, y0, rtol, atol);
        else
            substrate_session_->restart(t_, y0, rtol, atol);
        return *substrate_session_;
    }

    void integrate_segment() {
        Segment& seg = segment_;
        seg.in = &in_;
        seg.mode = mode_;
        seg.base = base_;
        seg.big_radius = 0.0;
        seg.x_lo = seg.x_hi = 0.0;
        seg.roots.clear();
        std::vector<double> y0, atol; // the substrate's CVODE piece only
        const double rtol = in_.relative_tolerance;
        double max_step = 0.0, stop = 0.0;
        const double cross = min_base_radius_ / (std::hypot(v_.x, v_.y) + speed_scale_);
        if (mode_ == AsperityMode::sliding) {
            seg.big_radius = big_radius(base_);
            const double xj = in_.surface.centre_x[std::size_t(base_)];
            add_contact_roots(seg, xj - seg.big_radius, xj + seg.big_radius, base_);
            const double lift =
                in_.gravity * std::sin(gamma_) - seg.big_radius * gamma_dot_ * gamma_dot_;
            seg.roots.push_back({Root::lift_off, 0, lift <= 1e-14 * in_.gravity ? lift : 0.0});
            seg.roots.push_back({Root::reversal, 0, 0.0});
            seg.roots.push_back({Root::substrate, 0, 0.0, false});
            max_step = step_fraction * cross;
            stop = t_ + slide_give_up * std::sqrt(seg.big_radius / in_.gravity);
        } else {
            const double scale = in_.radius + max_base_radius_;
            seg.x_lo = p_.x - window_;
            seg.x_hi = p_.x + window_;
            if (mode_ == AsperityMode::substrate) {
                y0 = {p_.x, v_.x};
                atol = {rtol * scale, rtol * speed_scale_};
            } else {
                const double height = std::max(p_.y - in_.radius, 0.0);
                const double fall =
                    (v_.y + std::sqrt(v_.y * v_.y + 2.0 * in_.gravity * height)) / in_.gravity;
                stop = t_ + 1.01 * fall;
                const bool touches = height <= touch_tolerance(in_.radius);
                seg.roots.push_back({Root::substrate, 0,
                                     touches ? height - slack_fraction * in_.radius : 0.0,
                                     touches});
            }
            add_contact_roots(seg, seg.x_lo, seg.x_hi, -1);
            seg.roots.push_back({Root::window, 0, 0.0});
            seg.roots.push_back({Root::window, 1, 0.0});
            max_step = step_fraction * cross;
            if (mode_ == AsperityMode::substrate)
                stop = t_ + 2.0 * window_ / std::max(std::abs(v_.x), 1e-300);
            else
                stop += 10.0 * max_step;
        }
        seg.roots.push_back({Root::past_end, 0, 0.0});
        seg.roots.push_back({Root::past_end, 1, 0.0});
        std::vector<int> directions;
        for (const RootSpec& r : seg.roots) {
            switch (r.kind) {
            case Root::contact:
            case Root::substrate:
            case Root::lift_off:
                directions.push_back(-1);
                break;
            case Root::reversal:
                directions.push_back(0);
                break;
            case Root::window:
            case Root::past_end:
                directions.push_back(r.base == 0 ? -1 : 1);
                break;
            }
        }
        const bool limited = in_.end_time > 0.0 && stop >= in_.end_time;
        if (limited) stop = in_.end_time;
        ++result_.segments;
        if (mode_ == AsperityMode::flight) {
            // A parabola: its events in closed form, no integration error and no step to
            // step over a graze (FlightPath).
            FlightPath path(seg, t_, p_, v_, stop, directions);
            follow(path, seg, stop, limited, t_, max_step, max_step);
            return;
        }
        if (mode_ == AsperityMode::sliding) {
            SlidePath path(seg, directions, t_, gamma_, gamma_dot_, stop);
            follow(path, seg, stop, limited, t_, max_step, max_step);
            return;
        }
        // A disc leaving a touching support it can come back to (the gap's second derivative
        // a = v_t^2/R - g n_y is negative) rises only u^2/(2|a|) above it (u its normal speed
        // away, >= chatter_speed since a slower one slides) and returns after 2 u/|a|: the
        // excursion can be smaller than the integration error of a long step, so steps are
        // held to 1/8 of the return-time bound 2 u/(g + |v|^2/R) (>= |a|) until twice the
        // return time has passed, after which the disc is back (a root) or higher above the
        // support than the error; then the segment's own max_step applies.
        double guard_step = max_step, guard_until = t_;
        for (const RootSpec& r : seg.roots) {
            if (!r.touching) continue;
            const int j = r.kind == Root::contact ? r.base : -1;
            const Vec2 n = support_normal(j);
            const double u = dot(v_, n);
            const double radius = j < 0 ? std::numeric_limits<double>::infinity() : big_radius(j);
            const double curvature = (dot(v_, v_) - u * u) / radius - in_.gravity * n.y;
            const double back = in_.gravity + dot(v_, v_) / (j < 0 ? in_.radius : big_radius(j));
            if (u > 0.0 && curvature < 0.0) {
                guard_step = std::min(guard_step, 0.25 * u / back);
                guard_until = std::max(guard_until, t_ + 4.0 * u / -curvature);
            }
        }
        CvodeSession& session = session_for(y0, rtol, atol);
        session.set_root_functions(&roots, directions);
        session.set_stop_time(stop);
        session.set_max_num_steps(10'000'000);
        follow(session, seg, stop, limited, guard_until, guard_step, max_step);
    }

    /// Advances a segment's path (a CvodeSession, or a FlightPath in closed form) from event
    /// to event, recording samples on the way, until an event ends the segment. Steps are held
    /// to guard_step until guard_until, then to max_step.
    template <class Path>
    void follow(Path& session, const Segment& seg, double stop, bool limited, double guard_until,
                double guard_step, double max_step) {
        bool guarded = guard_until > t_ && guard_step < max_step;
        if constexpr (std::is_same_v<Path, CvodeSession>)
            session.set_max_step(guarded ? guard_step : max_step);
        std::vector<double> state(seg.mode == AsperityMode::flight ? 4 : 2);
        auto read = [&] {
            t_ = session.time();
            for (std::size_t i = 0; i < state.size(); ++i)
                state[i] = session.state(i);
            p_ = seg.position(state.data());
            v_ = seg.velocity(state.data());
            if (mode_ == AsperityMode::sliding) {
                gamma_ = state[0];
                gamma_dot_ = state[1];
            }
        };
        const bool sampling = in_.sample_interval > 0.0;
        for (;;) {
            while (sampling && next_sample_ <= t_)
                advance_sample_clock();
            if (guarded && t_ >= guard_until) {
                if constexpr (std::is_same_v<Path, CvodeSession>) session.set_max_step(max_step);
                guarded = false;
            }
            double target = sampling ? std::min(next_sample_, stop) : stop;
            if (guarded) target = std::min(target, guard_until);
            const bool root = session.advance(target);
            read();
            if (!root) {
                if (guarded && t_ >= guard_until && t_ < stop) continue;
                if (sampling && t_ >= next_sample_ && t_ < stop) {
                    record_sample(false);
                    advance_sample_clock();
                    continue;
                }
                result_.solver_steps += session.num_steps();
                if (limited) {
                    ended_ = true;
                    return;
                }
                throw std::runtime_error(
                    "asperity event-driven solver: no event by t = " + format_number(t_) +
                    " s in mode " + std::to_string(int(mode_)) + " (an event was stepped over)");
            }
            const std::vector<int> found = session.roots_found();
            bool contact = false, lift = false, window = false;
            for (std::size_t i = 0; i < found.size(); ++i) {
                if (found[i] == 0) continue;
                const RootSpec& r = seg.roots[i];
                if (r.kind == Root::past_end) {
                    result_.solver_steps += session.num_steps();
                    throw AsperityPastEnd(
                        std::string("the disc passes the top of the ") +
                            (r.base == 0 ? "first" : "last") +
                            " base disc at t = " + format_number(t_) +
                            " s, x = " + format_number(p_.x) + " m: it leaves the surface of " +
                            std::to_string(in_.surface.size()) + " base discs before resting",
                        t_, p_.x);
                }
                if (r.kind == Root::contact || r.kind == Root::substrate) {
                    contact = true;
                    if (r.kind == Root::contact) snap_to(r.base);
                    if (r.kind == Root::substrate) p_.y = in_.radius;
                }
                if (r.kind == Root::lift_off) lift = true;
                if (r.kind == Root::window) window = true;
                if (r.kind == Root::reversal) ++result_.reversals;
            }
            if (contact) {
                result_.solver_steps += session.num_steps();
                const std::size_t before = result_.collisions.size();
                resolve_contacts();
                for (std::size_t k = before; k < result_.collisions.size(); ++k)
                    note_base(result_.collisions[k].base);
                return;
            }
            if (lift) {
                result_.solver_steps += session.num_steps();
                ++result_.lift_offs;
                mode_ = AsperityMode::flight;
                base_ = -1;
                return;
            }
            if (window) {
                result_.solver_steps += session.num_steps();
                return; // same mode, new candidates
            }
        }
    }

    /// Move the centre onto the contact circle of base disc j (removes the root's error).
    void snap_to(int j) {
        const Vec2 n = base_normal(in_.surface, j, p_.x, p_.y);
        const double big = big_radius(j);
        if (mode_ == AsperityMode::sliding) return; // on the circle of base_ exactly
        p_ = {in_.surface.centre_x[std::size_t(j)] + big * n.x, big * n.y};
    }

    void advance_sample_clock() {
        ++sample_index_;
        next_sample_ = double(sample_index_) * in_.sample_interval;
    }

    const AsperityInput& in_;
    AsperityResult result_;
    double min_base_radius_ = 0, max_base_radius_ = 0, window_ = 0, speed_scale_ = 0;
    double t_ = 0;
    Vec2 p_, v_;
    AsperityMode mode_ = AsperityMode::flight;
    int base_ = -1, last_base_ = -1;
    double gamma_ = 0, gamma_dot_ = 0;
    double dissipated_ = 0;
    double next_sample_ = 0;
    long sample_index_ = 0;
    bool ended_ = false;
    std::vector<bool> hit_;
    Segment segment_; ///< the piece being integrated: the CVODE callbacks' user data
    std::unique_ptr<CvodeSession> substrate_session_; ///< the only integrated piece
};

} // namespace

AsperityResult solve_asperity_event_driven(const AsperityInput& input) {
    validate_asperity_input(input, true);
    EventDrivenSolver solver(input);
    return solver.run();
}

} // namespace demefg::oracle
