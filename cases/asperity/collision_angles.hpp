// The collision-angle measures of thesis §5.4.5-5.4.7, from a travel's first contacts with
// each base disc (AsperityMeasurement::first_contacts, kernel or oracle alike):
//   - the average actual collision angle (§5.4.6: "the sum of the collision angles divided by
//     the number of collisions", over the base discs the disc reaches);
//   - the energy dissipated "at the 15th collision" (Fig. 5-18), here from the start until the
//     disc reaches a 16th new base disc (or comes to rest having reached 15);
//   - the largest collision angle, where it happens, and L_r = S_gamma,max / S_stop (eq. 5.45);
//     whether the disc comes to rest against that base disc (§5.4.7).
// Angles are contact angles from the +x axis, in [pi/2, pi] for a disc hitting the next base
// disc from its valley (oracles/asperity/profile.hpp states both readings of eq. 5.44).
#pragma once

#include "cases/asperity/case.hpp"

namespace demefg::cases {

struct CollisionAngleSummary {
    int collisions = 0;              ///< base discs reached after the start disc
    double mean_angle = 0;           ///< [rad]; NaN without collisions
    double max_angle = 0;            ///< [rad]; NaN without collisions
    int max_angle_base = -1;         ///< base disc (0-based) of the largest angle
    double max_angle_distance = 0;   ///< S_gamma,max: its centre x minus the start x [m]
    double relative_distance = 0;    ///< L_r = S_gamma,max / S_stop (rests only; else NaN)
    bool rests_at_max_angle = false; ///< at rest against max_angle_base
};

CollisionAngleSummary summarise_collision_angles(const AsperitySetup& setup,
                                                 const AsperityMeasurement& m);

/// Largest excess of a first contact's angle over the valley angle of its base disc
/// (oracles/asperity/profile.hpp), in units of what a position error slack = slack_fixed +
/// slack_per_radius R [m] allows (R = r + r_j): clear of disc j-1 when it first touches disc j,
/// the centre lies on disc j's circle of reach at or past the point where it meets disc j-1's.
/// Where the two circles cross at an angle alpha, a centre `slack` inside disc j-1's circle
/// moves that point by slack / sin(alpha) along the circle, an angle of slack / (R sin alpha).
/// Valleys whose circles do not meet give no bound. <= 1: every first contact is where the
/// geometry allows. -1e9 without first contacts.
double first_contact_excess(const AsperitySetup& setup, const AsperityMeasurement& m,
                            double slack_fixed, double slack_per_radius);

/// Energy dissipated [J/m] until the disc reaches its (k+1)-th new base disc; if it comes to
/// rest having reached exactly k, its energy_dissipated; NaN if it reached fewer than k.
double dissipated_through_collision(const AsperityMeasurement& m, int k);

} // namespace demefg::cases
