// A hard disc travelling on a row of fixed base discs (thesis §5.2.3, Fig. 5-1 and 5-4): the
// plain structs both asperity references share — the surface, the input, the collision list,
// trajectory samples and the result — and the geometry and collision map they both use.
//
// Coordinates: x along the substrate, y up; gravity is (0, -g). Base disc j has its centre at
// (x_j, 0) and radius r_j; the flat substrate is the line y = 0 under them. The moving disc
// (radius r, no overlap allowed) touches base disc j when |X - X_j| = r + r_j and the
// substrate when y = r. Frictionless: the disc never spins; a collision multiplies the normal
// velocity by -e and keeps the tangential one. With n = (cos g, sin g) from the base disc
// centre to the moving disc centre (g the contact angle from the x axis):
//   v_n = v_x cos g + v_y sin g,  v_s = -v_x sin g + v_y cos g
// (thesis eq. 5.18-5.19 mix sin and cos; eq. 5.23-5.24 likewise).
//
// Independent reference: this header sees no kernel code. Energies are in J with the mass
// given (2D: per thickness), potential energy relative to the start height (thesis §5.4.2).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace demefg::oracle {

/// Base discs on the x axis, in increasing x, each with its radius [m].
struct AsperitySurface {
    std::vector<double> centre_x; ///< x_j [m], strictly increasing
    std::vector<double> radius;   ///< r_j [m] > 0

    std::size_t size() const { return centre_x.size(); }
};

/// `count` equal base discs of radius r_b with gaps gap_ratio * r_b between edges: centre
/// spacing (2 + gap_ratio) r_b, x_0 = r_b (thesis eq. 5.5 with gaps; eq. 5.5 is the
/// touching case x_j = r_j + 2 sum_{i<j} r_i).
AsperitySurface even_asperity_surface(int count, double base_radius, double gap_ratio);

struct AsperityInput {
    AsperitySurface surface;
    double radius = 0.0;      ///< moving disc r [m] > 0
    double mass = 1.0;        ///< [kg] (2D: per thickness); scales the energies only
    double gravity = 9.81;    ///< g [m/s^2] > 0
    double start_x = 0.0;     ///< centre at the start [m]; must not overlap any base disc
    double start_y = 0.0;     ///< (touching one is allowed)
    double start_vx = 0.0;    ///< velocity at the start [m/s]
    double start_vy = 0.0;    ///<
    double restitution = 0.0; ///< e in [0, 1]: normal velocity out = -e * in
    /// Chattering (a Zeno sequence of ever smaller bounces) ends in sliding when a rebound
    /// normal speed falls below this [m/s] (the thesis assumes it, §5.2.3.2); the disc is at
    /// rest when its normal speeds against two touching supports both fall below it.
    /// >= 1e-6 m/s (lower bounces are below the event solver's root resolution).
    double chatter_speed = 1e-5;
    double relative_tolerance = 1e-10; ///< touch tolerance / (100 R), event-driven only
    double sample_interval = 0.0;      ///< [s]: trajectory samples at k * interval; 0: none
    double end_time = 0.0; ///< [s] > 0: stop there (rest_valley stays -1); 0: run to rest
};

/// One impulsive collision.
struct AsperityCollision {
    double time = 0.0;                ///< [s]
    double x = 0.0, y = 0.0;          ///< centre of the moving disc [m]
    int base = 0;                     ///< base disc index (0-based), -1 for the substrate
    double contact_angle = 0.0;       ///< gamma [rad] of n from the base centre (pi/2: top)
    double normal_speed_before = 0.0; ///< approach speed -v_n > 0 [m/s]
    double normal_speed_after = 0.0;  ///< rebound speed e (-v_n) [m/s]
    double energy_lost = 0.0;         ///< (1 - e^2) m v_n^2 / 2 [J]
    bool primary = false;             ///< the first collision with this base disc
};

enum class AsperityMode { flight, sliding, substrate, rest };

struct AsperitySample {
    double time = 0.0, x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
    AsperityMode mode = AsperityMode::flight;
    int base = -1;           ///< the base disc slid on (sliding), else -1
    double kinetic = 0.0;    ///< [J]
    double potential = 0.0;  ///< m g (y - start_y) [J]
    double dissipated = 0.0; ///< lost in collisions, chatter ends and the rest so far [J]
};

struct AsperityResult {
    std::vector<AsperitySample> samples; ///< at k * sample_interval, and the final state
    std::vector<AsperityCollision> collisions;
    int rest_valley = -1; ///< k: at rest between base discs k and k+1 (0-based)
    /// The disc slides on the substrate in a pocket — a valley too wide for the disc to touch
    /// both its base discs while on the substrate — with less mechanical energy than it needs
    /// to climb over either of them. Frictionless, it never comes to rest there: it shuttles
    /// between the two base discs, its speed falling by e at each collision while the time
    /// between collisions grows by 1/e, so the time to rest diverges. The run ends at that
    /// moment: rest_valley is the pocket, time_to_rest the time it was trapped, rest_x the
    /// position then.
    bool trapped = false;
    double rest_x = 0.0, rest_y = 0.0; ///< [m]
    double time_to_rest = 0.0;         ///< [s]
    double initial_energy = 0.0;       ///< kinetic at the start (potential is 0 there) [J]
    double energy_dissipated = 0.0;    ///< E_m(0) - E_m(rest) [J]
    double collision_loss = 0.0;       ///< sum of the collisions' energy_lost [J]
    double chatter_loss = 0.0;         ///< normal speeds below chatter_speed set to zero [J]
    long lift_offs = 0, transfers = 0, reversals = 0, chatter_ends = 0;
    long segments = 0;     ///< continuous pieces (flights and slides) integrated
    long solver_steps = 0; ///< CVODE steps on the substrate (event-driven: flights and
                           ///< slides on discs are closed-form) or fixed steps (stepped)
};

/// The disc left the surface: it passed the top of the last (or first) base disc, so no
/// rest position exists on this surface.
class AsperityPastEnd : public std::runtime_error {
  public:
    AsperityPastEnd(const std::string& what, double time, double x)
        : std::runtime_error(what), time(time), x(x) {}
    double time, x;
};

/// Throws std::invalid_argument naming the argument, its value and the allowed range: radii
/// <= 0, a surface with fewer than 2 discs or not increasing or with overlapping base discs,
/// e outside [0, 1], g <= 0, chatter_speed < 1e-6 m/s, a start overlapping a base disc or the
/// substrate, a start beyond the first or last base disc.
void validate_asperity_input(const AsperityInput& input, bool needs_tolerance);

/// The surface part of validate_asperity_input: at least 2 discs, one radius each, radii > 0,
/// centres finite, increasing and not overlapping (to 1e-12 of the radii).
void validate_asperity_surface(const AsperitySurface& surface);

namespace asperity_detail {

struct Vec2 {
    double x = 0.0, y = 0.0;
};
inline double dot(Vec2 a, Vec2 b) {
    return a.x * b.x + a.y * b.y;
}

/// Unit normal from base disc j's centre to the moving disc centre (x, y).
Vec2 base_normal(const AsperitySurface& s, int j, double x, double y);
/// |X - X_j| - (r + r_j): the gap to base disc j [m] (< 0: overlap).
double base_gap(const AsperitySurface& s, int j, double radius, double x, double y);
/// The valley index k with x_k <= x < x_{k+1}, clamped to [0, size - 2].
int valley_of(const AsperitySurface& s, double x);
/// The horizontal free play [m] of a disc of `radius` on the substrate in valley k: the gap
/// x_{k+1} - x_k minus the reach sqrt((r + r_j)^2 - r^2) of each base disc at the height y = r.
/// Positive: a pocket (on the substrate the disc cannot touch both base discs, and no rest
/// against both exists above it, since its valley position would lie below y = r).
double pocket_free_play(const AsperitySurface& s, int k, double radius);
/// The centre height [m] the disc must reach to leave valley k over either base disc: on top
/// of the lower one, y = r + min(r_k, r_{k+1}).
double pocket_escape_height(const AsperitySurface& s, int k, double radius);

/// Apply the collision map v <- v - (1 + e) v_n n against support n; returns v_n (< 0).
double collide(Vec2& velocity, Vec2 normal, double restitution);

} // namespace asperity_detail

} // namespace demefg::oracle
