#include "oracles/nine_disc/chain_central_difference.hpp"

#include "oracles/common/argument_checks.hpp"

#include <cmath>
#include <vector>

namespace demefg::oracle::nine_disc {

using detail::require;
using detail::require_positive;

namespace {

/// Steps per phase; a phase must last a whole number of steps, to within the round-off of
/// its duration (boundary_tolerance).
std::vector<long> steps_per_phase(const WallProgramme& programme, double dt) {
    std::vector<long> steps;
    for (const auto& phase : programme.phases) {
        const double count = std::round(phase.duration / dt);
        require(count >= 1.0 &&
                    std::abs(count * dt - phase.duration) <= boundary_tolerance(phase.duration),
                "wall phase duration / dt", phase.duration / dt, "the positive integers");
        steps.push_back(long(count));
    }
    return steps;
}

/// W^{n+1/2}: the velocity of the phase that holds step n (zero after the last phase).
class StepVelocities {
  public:
    StepVelocities(const WallProgramme& programme, double dt)
        : programme_(programme), steps_(steps_per_phase(programme, dt)) {}

    Eigen::Vector2d of_step(long n) const {
        if (n < 0) return Eigen::Vector2d::Zero(); // the walls rest before t = 0
        long end = 0;
        for (std::size_t p = 0; p < steps_.size(); ++p) {
            end += steps_[p];
            if (n < end) return programme_.phases[p].velocity;
        }
        return Eigen::Vector2d::Zero();
    }

  private:
    const WallProgramme& programme_;
    std::vector<long> steps_;
};

} // namespace

ChainHistory central_difference_history(const Chain& chain, const WallProgramme& programme,
                                        double dt, int cycles, WallDashpotVelocity wall_velocity,
                                        ContactCheck check, ContactActivation activation) {
    const ChainOperators ops = chain_operators(chain);
    validate(programme);
    require_positive("dt", dt);
    require(cycles >= 0, "cycles", double(cycles), "[0, inf)");
    require(wall_velocity == WallDashpotVelocity::forward ||
                wall_velocity == WallDashpotVelocity::lagged,
            "wall dashpot velocity", static_cast<double>(wall_velocity), "{forward, lagged}");
    require(activation == ContactActivation::always ||
                activation == ContactActivation::while_overlapping,
            "contact activation", static_cast<double>(activation), "{always, while_overlapping}");
    const bool unilateral = activation == ContactActivation::while_overlapping;
    const StepVelocities steps(programme, dt);
    auto dashpot_wall_velocity = [&](long n) {
        return wall_velocity == WallDashpotVelocity::forward ? steps.of_step(n)
                                                             : steps.of_step(n - 1);
    };
    const Eigen::VectorXd inverse_mass = ops.mass.cwiseInverse();

    const int discs = ops.discs();
    Eigen::VectorXd u = Eigen::VectorXd::Zero(discs);
    Eigen::Vector2d w = Eigen::Vector2d::Zero();
    // The sample of a state with the contacts that act; the net force on the discs from it.
    auto sample = [&](double t, const Eigen::VectorXd& u_n, const Eigen::VectorXd& v_n,
                      const Eigen::Vector2d& w_n, const Eigen::Vector2d& W_n) {
        ChainSample s = chain_sample(ops, t, u_n, v_n, w_n, W_n);
        if (unilateral)
            for (int j = 0; j < ops.contacts(); ++j)
                if (!(s.overlap[j] > 0.0)) s.spring_force[j] = s.dashpot_force[j] = 0.0;
        return s;
    };
    auto disc_forces = [&](const ChainSample& s, const Eigen::VectorXd& v_n) {
        if (!unilateral)
            return chain_disc_forces(ops, s.displacement, v_n, s.wall_displacement,
                                     s.wall_velocity);
        return Eigen::VectorXd(-ops.overlap_from_discs.transpose() * s.total_force() -
                               ops.global_damping.cwiseProduct(v_n));
    };
    // v^{-1/2} = v(0) - (dt/2) a(0), v(0) = 0, the dashpots seeing v(0) and W^0
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(discs);
    const Eigen::VectorXd a0 = inverse_mass.cwiseProduct(
        disc_forces(sample(0.0, u, zero, w, dashpot_wall_velocity(0)), zero));
    Eigen::VectorXd v = -0.5 * dt * a0;

    ChainHistory samples;
    samples.reserve(std::size_t(cycles) + 1);
    for (long n = 0; n <= cycles; ++n) {
        const Eigen::Vector2d W = dashpot_wall_velocity(n);
        samples.push_back(sample(double(n) * dt, u, v, w, W));
        if (n == cycles) break;
        v += dt * inverse_mass.cwiseProduct(disc_forces(samples.back(), v));
        u += dt * v;
        w += dt * steps.of_step(n);
    }
    require_contacts_closed(samples, check, "central-difference chain");
    return samples;
}

} // namespace demefg::oracle::nine_disc
