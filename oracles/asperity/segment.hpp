// The pieces of the event-driven asperity oracle (oracles/asperity/event_driven.cpp): a
// segment of motion between events in one mode, and its root functions. Internal to the
// oracle: the closed-form paths (flight_path.hpp, slide_path.hpp) and CVODE's callbacks read it.
#pragma once

#include "oracles/asperity/model.hpp"

#include <cmath>
#include <cstddef>
#include <vector>

namespace demefg::oracle::asperity_detail {

enum class Root { contact, substrate, lift_off, reversal, window, past_end };

struct RootSpec {
    Root kind;
    int base;              ///< base disc for contact roots
    double offset;         ///< subtracted so that a support touching at t0 starts at +slack
    bool touching = false; ///< the support touches at t0
};

/// One continuous piece of the motion, in one mode between two events: what the closed-form
/// paths and the CVODE callbacks read.
struct Segment {
    const AsperityInput* in = nullptr;
    AsperityMode mode = AsperityMode::flight;
    int base = -1;         ///< the disc slid on
    double big_radius = 0; ///< R_j of the disc slid on
    double x_lo = 0, x_hi = 0;
    std::vector<RootSpec> roots;

    Vec2 position(const double* y) const {
        if (mode == AsperityMode::sliding) {
            const double xj = in->surface.centre_x[std::size_t(base)];
            return {xj + big_radius * std::cos(y[0]), big_radius * std::sin(y[0])};
        }
        if (mode == AsperityMode::substrate) return {y[0], in->radius};
        return {y[0], y[1]};
    }
    Vec2 velocity(const double* y) const {
        if (mode == AsperityMode::sliding)
            return {-big_radius * y[1] * std::sin(y[0]), big_radius * y[1] * std::cos(y[0])};
        if (mode == AsperityMode::substrate) return {y[1], 0.0};
        return {y[2], y[3]};
    }
    double contact_function(int j, Vec2 p) const {
        const double dx = p.x - in->surface.centre_x[std::size_t(j)];
        const double big = in->radius + in->surface.radius[std::size_t(j)];
        return dx * dx + p.y * p.y - big * big;
    }
};

} // namespace demefg::oracle::asperity_detail
