// The thesis's fixed-step bounce/slide algorithm, corrected; see oracles/asperity/stepped.hpp.
#include "oracles/asperity/stepped.hpp"

#include "oracles/common/argument_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace demefg::oracle {
namespace {

using namespace asperity_detail;
using detail::format_number;

constexpr long max_steps = 200'000'000; // a run that long has lost its rest criterion

class SteppedSolver {
  public:
    SteppedSolver(const AsperityInput& in, double dt) : in_(in), dt_(dt) {
        const auto& s = in.surface;
        reach_ = in.radius + *std::max_element(s.radius.begin(), s.radius.end());
        p_ = {in.start_x, in.start_y};
        v_ = {in.start_vx, in.start_vy};
        result_.initial_energy = kinetic();
        hit_.assign(s.size(), false);
        // The start touches the first base disc: sliding on it if the velocity is tangent.
        for (int j : near()) {
            if (std::abs(base_gap(s, j, in.radius, p_.x, p_.y)) <= 1e-12 * big(j) &&
                dot(v_, base_normal(s, j, p_.x, p_.y)) <= 0.0) {
                start_sliding(j);
                break;
            }
        }
    }

    AsperityResult run() {
        const long sample_every =
            in_.sample_interval > 0.0 ? std::max(1L, std::lround(in_.sample_interval / dt_)) : 0;
        long n = 0;
        if (sample_every) record_sample();
        bool ended = false;
        while (!at_rest()) {
            if (in_.end_time > 0.0 && t_ >= in_.end_time * (1.0 - 1e-12)) {
                ended = true;
                break;
            }
            if (++n > max_steps)
                throw std::runtime_error("asperity stepped solver: no rest after " +
                                         std::to_string(max_steps) + " steps");
            step();
            t_ = double(n) * dt_;
            check_on_surface();
            if (sample_every && n % sample_every == 0) record_sample();
        }
        result_.solver_steps = n;
        if (ended) {
            result_.time_to_rest = t_;
            result_.energy_dissipated = dissipated_;
            return std::move(result_);
        }
        // Rest: the valley floor of the valley the centre is in.
        const int k = valley_of(in_.surface, p_.x);
        const Vec2 floor = valley_point(k);
        const double lost = kinetic() + in_.mass * in_.gravity * (p_.y - floor.y);
        result_.chatter_loss += lost;
        dissipated_ += lost;
        p_ = floor;
        v_ = {0.0, 0.0};
        sliding_ = false;
        record_sample();
        result_.rest_valley = k;
        result_.rest_x = p_.x;
        result_.rest_y = p_.y;
        result_.time_to_rest = t_;
        result_.energy_dissipated = result_.initial_energy - potential();
        return std::move(result_);
    }

  private:
    double big(int j) const { return in_.radius + in_.surface.radius[std::size_t(j)]; }
    double kinetic() const { return 0.5 * in_.mass * dot(v_, v_); }
    double potential() const { return in_.mass * in_.gravity * (p_.y - in_.start_y); }

    /// Base discs that a centre at x can touch (eq. 5.4 for each), by reach.
    std::vector<int> near() const {
        const auto& xs = in_.surface.centre_x;
        const auto lo = std::lower_bound(xs.begin(), xs.end(), p_.x - reach_ - 1e-9);
        const auto hi = std::upper_bound(xs.begin(), xs.end(), p_.x + reach_ + 1e-9);
        std::vector<int> out;
        for (auto it = lo; it != hi; ++it)
            out.push_back(int(it - xs.begin()));
        return out;
    }

    /// Where the disc touches base discs k and k+1 (or the substrate between them).
    Vec2 valley_point(int k) const {
        const auto& s = in_.surface;
        const double x1 = s.centre_x[std::size_t(k)], x2 = s.centre_x[std::size_t(k) + 1];
        const double r1 = big(k), r2 = big(k + 1), d = x2 - x1;
        const double a = (d * d + r1 * r1 - r2 * r2) / (2.0 * d); // from x1 along the axis
        const double h2 = r1 * r1 - a * a;
        if (h2 > in_.radius * in_.radius) return {x1 + a, std::sqrt(h2)};
        return {p_.x, in_.radius}; // the valley reaches the substrate
    }

    bool at_rest() const {
        if (t_ == 0.0) return false;
        const Vec2 floor = valley_point(valley_of(in_.surface, p_.x));
        const double above = 0.5 * dot(v_, v_) + in_.gravity * (p_.y - floor.y);
        // Rocking in the valley faster than a step cannot be resolved: below the speed g dt
        // a step cannot tell a bounce from rest, so that is the rest speed at coarse steps.
        const double rest_speed = std::max(in_.chatter_speed, in_.gravity * dt_);
        return above < 0.5 * rest_speed * rest_speed;
    }

    void check_on_surface() const {
        const auto& xs = in_.surface.centre_x;
        if (p_.x > xs.back() || p_.x < xs.front())
            throw AsperityPastEnd(
                std::string("the disc passes the top of the ") +
                    (p_.x > xs.back() ? "last" : "first") +
                    " base disc at t = " + format_number(t_) + " s, x = " + format_number(p_.x) +
                    " m: it leaves the surface of " + std::to_string(in_.surface.size()) +
                    " base discs before resting",
                t_, p_.x);
    }

    void record_sample() {
        AsperitySample s;
        s.time = t_;
        s.x = p_.x;
        s.y = p_.y;
        s.vx = v_.x;
        s.vy = v_.y;
        s.mode = sliding_ ? AsperityMode::sliding : AsperityMode::flight;
        s.base = sliding_ ? base_ : -1;
        s.kinetic = kinetic();
        s.potential = potential();
        s.dissipated = dissipated_;
        result_.samples.push_back(s);
    }

    /// Free flight for tau (eq. 5.7-5.10: x linear, y exact by the averaged velocity).
    void fly(Vec2& p, Vec2& v, double tau) const {
        const double vy1 = v.y - in_.gravity * tau;
        p.x += v.x * tau;
        p.y += 0.5 * (v.y + vy1) * tau;
        v.y = vy1;
    }

    /// Does the chord a -> b enter a support (eq. 5.4: D_j < r + r_j at b)?
    /// Returns the support whose chord intersection comes first and its parameter s.
    bool first_hit(Vec2 a, Vec2 b, int& which, double& s_hit) const {
        s_hit = 2.0;
        const Vec2 d{b.x - a.x, b.y - a.y};
        for (int j : near()) {
            if (base_gap(in_.surface, j, in_.radius, b.x, b.y) >= 0.0) continue;
            // |a + s d - X_j|^2 = R_j^2: the entering root (eq. 5.11-5.13)
            const Vec2 e{a.x - in_.surface.centre_x[std::size_t(j)], a.y};
            const double qa = dot(d, d), qb = dot(d, e), qc = dot(e, e) - big(j) * big(j);
            const double disc = std::max(qb * qb - qa * qc, 0.0);
            const double s = qc <= 0.0 ? 0.0 : std::clamp((-qb - std::sqrt(disc)) / qa, 0.0, 1.0);
            if (s < s_hit) {
                s_hit = s;
                which = j;
            }
        }
        if (b.y < in_.radius) {
            const double s = std::clamp((in_.radius - a.y) / (b.y - a.y), 0.0, 1.0);
            if (s < s_hit) {
                s_hit = s;
                which = -1;
            }
        }
        return s_hit <= 1.0;
    }

    Vec2 normal_of(int j, Vec2 p) const {
        return j < 0 ? Vec2{0.0, 1.0} : base_normal(in_.surface, j, p.x, p.y);
    }

    void step() {
        if (sliding_) {
            Vec2 p = p_, v = v_;
            fly(p, v, dt_);
            // The thesis's sliding test: the trial flight ends inside the disc slid on.
            if (base_gap(in_.surface, base_, in_.radius, p.x, p.y) < 0.0) {
                slide_step();
                return;
            }
            ++result_.lift_offs;
            sliding_ = false;
        }
        Vec2 p = p_, v = v_;
        fly(p, v, dt_);
        int j = 0;
        double s = 0;
        if (!first_hit(p_, p, j, s)) {
            p_ = p;
            v_ = v;
            return;
        }
        // Collision with support j at dt0 = s dt (eq. 5.14) on the chord.
        const double dt0 = s * dt_;
        Vec2 q = p_, w = v_;
        fly(q, w, dt0);
        // eq. 5.16 (sign corrected): the y-speed at the contact height from energy
        const double vy2 = v_.y * v_.y + 2.0 * in_.gravity * (p_.y - q.y);
        w.y = std::copysign(std::sqrt(std::max(vy2, 0.0)), v_.y - in_.gravity * dt0);
        p_ = q;
        v_ = w;
        snap_to(j);
        after_collision(j, dt_ - dt0);
    }

    /// The collision with j, then the rest of the step as a flight (eq. 5.25-5.28), or as a
    /// slide on j if that flight would end inside a support again (micro bounces).
    void after_collision(int j, double rest) {
        collide_with(j);
        Vec2 q = p_, w = v_;
        fly(q, w, rest);
        int j2 = 0;
        double s2 = 0;
        if (!first_hit(p_, q, j2, s2)) {
            p_ = q;
            v_ = w;
            return;
        }
        // Micro bounces: the normal velocity is fully dissipated; slide on j (§5.2.3.2).
        const Vec2 n = normal_of(j, p_);
        const double vn = dot(v_, n);
        if (vn > 0.0) {
            result_.chatter_loss += 0.5 * in_.mass * vn * vn;
            dissipated_ += 0.5 * in_.mass * vn * vn;
            v_.x -= vn * n.x;
            v_.y -= vn * n.y;
            ++result_.chatter_ends;
        }
        if (j < 0) { // on the substrate: horizontal motion
            p_.x += v_.x * rest;
            return;
        }
        start_sliding(j);
        // Sliding on j right after a collision with j: the slide stays clear of j.
        slide(rest);
    }

    /// One sliding step; if the arc reaches a neighbour (the valley point) within the step,
    /// the slide stops there (bisection on the arc) and the collision with it follows.
    void slide_step() {
        const Arc end = arc(dt_);
        int hit = -3;
        for (int j : near())
            if (j != base_ && base_gap(in_.surface, j, in_.radius, end.p.x, end.p.y) < 0.0) hit = j;
        if (end.p.y < in_.radius) hit = -1;
        if (hit == -3) {
            apply(end, dt_);
            return;
        }
        double lo = 0.0, hi = dt_;
        auto inside = [&](double tau) {
            const Arc a = arc(tau);
            return hit < 0 ? a.p.y < in_.radius
                           : base_gap(in_.surface, hit, in_.radius, a.p.x, a.p.y) < 0.0;
        };
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (inside(mid) ? hi : lo) = mid;
        }
        apply(arc(lo), lo);
        sliding_ = false;
        after_collision(hit, dt_ - lo);
    }

    void snap_to(int j) {
        if (j < 0) {
            p_.y = in_.radius;
            return;
        }
        const Vec2 n = base_normal(in_.surface, j, p_.x, p_.y);
        p_ = {in_.surface.centre_x[std::size_t(j)] + big(j) * n.x, big(j) * n.y};
    }

    void collide_with(int j) {
        const Vec2 n = normal_of(j, p_);
        const double vn = collide(v_, n, in_.restitution); // eq. 5.20-5.24 (corrected)
        if (vn >= 0.0) return;
        AsperityCollision c;
        c.time = t_;
        c.x = p_.x;
        c.y = p_.y;
        c.base = j;
        c.contact_angle = std::atan2(n.y, n.x);
        c.normal_speed_before = -vn;
        c.normal_speed_after = -in_.restitution * vn;
        c.energy_lost = 0.5 * in_.mass * (1.0 - in_.restitution * in_.restitution) * vn * vn;
        if (j >= 0 && !hit_[std::size_t(j)]) {
            c.primary = true;
            hit_[std::size_t(j)] = true;
        }
        if (j >= 0 && last_base_ >= 0 && j != last_base_) ++result_.transfers;
        if (j >= 0) last_base_ = j;
        result_.collision_loss += c.energy_lost;
        dissipated_ += c.energy_lost;
        result_.collisions.push_back(c);
    }

    void start_sliding(int j) {
        sliding_ = true;
        base_ = j;
        const Vec2 n = base_normal(in_.surface, j, p_.x, p_.y);
        gamma_ = std::atan2(n.y, n.x);
        // eq. 5.29: omega = v_s/(r + r_j), clockwise positive (v_s as corrected)
        omega_ = -(-v_.x * n.y + v_.y * n.x) / big(j);
        if (j != last_base_ && last_base_ >= 0) ++result_.transfers;
        last_base_ = j;
    }

    struct Arc {
        double gamma, omega;
        Vec2 p, v;
    };

    /// The state after sliding on base_ for tau (eq. 5.30-5.38, corrected).
    Arc arc(double tau) const {
        const double R = big(base_);
        const double xj = in_.surface.centre_x[std::size_t(base_)];
        const double omega_dot = in_.gravity * std::cos(gamma_) / R;     // eq. 5.30
        const double theta = omega_ * tau + 0.5 * omega_dot * tau * tau; // eq. 5.31
        Arc a;
        a.gamma = gamma_ - theta;                                  // eq. 5.32
        a.p = {xj + R * std::cos(a.gamma), R * std::sin(a.gamma)}; // eq. 5.33-5.34
        // eq. 5.35 from the height at the start of this slide (the thesis writes y^t)
        const double w2 = omega_ * omega_ - 2.0 * in_.gravity * (a.p.y - p_.y) / (R * R);
        const double taylor = omega_ + omega_dot * tau;
        a.omega = w2 > 0.0 ? std::copysign(std::sqrt(w2), taylor) : taylor;
        // eq. 5.36-5.38 corrected: the velocity is tangent, w R (sin g, -cos g)
        a.v = {a.omega * R * std::sin(a.gamma), -a.omega * R * std::cos(a.gamma)};
        return a;
    }

    void apply(const Arc& a, double /*tau*/) {
        if (a.omega * omega_ < 0.0) ++result_.reversals;
        gamma_ = a.gamma;
        omega_ = a.omega;
        p_ = a.p;
        v_ = a.v;
    }

    void slide(double tau) { apply(arc(tau), tau); }

    const AsperityInput& in_;
    double dt_;
    double reach_ = 0;
    AsperityResult result_;
    double t_ = 0;
    Vec2 p_, v_;
    bool sliding_ = false;
    int base_ = -1, last_base_ = -1;
    double gamma_ = 0, omega_ = 0;
    double dissipated_ = 0;
    std::vector<bool> hit_;
};

} // namespace

AsperityResult solve_asperity_stepped(const AsperityInput& input, double dt) {
    validate_asperity_input(input, false);
    detail::require(std::isfinite(dt) && dt > 0.0, "dt", dt, "(0, inf) s");
    SteppedSolver solver(input, dt);
    return solver.run();
}

} // namespace demefg::oracle
