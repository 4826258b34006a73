// The coupled EFG-DE time step (thesis §6.3, eq. 6.47, Table 6-1; DESIGN §5): the EFG body is
// integrated by Newmark (gamma, beta) with the step Dt_E, the discs by the DEM's central
// difference with m substeps dt = Dt_E / m per EFG step.
//
// The contact is an explicit element between an explicit body (the disc) and an implicit one
// (Hughes & Liu 1978, "Implicit-explicit finite elements in transient analysis", J. Appl.
// Mech. 45, 371): the EFG step n -> n+1 takes the interface force at the END of the step,
// evaluated with the body at its Newmark predictor
//   U~_{n+1} = U_n + Dt_E U'_n + Dt_E^2 (1/2 - beta) U''_n
// and the disc at its central-difference position x^{n+1} (a predictor too: beta = 0), and
// the disc's next kick uses the same force. One coupled step:
//   1. the predictor U~_{n+1}; over the m substeps the wall moves linearly from x_k(U_n) to
//      x_k(U~_{n+1}) with the parameter velocity (U~_{n+1} - U_n) / Dt_E (its contact velocity);
//   2. the DEM takes m substeps, whose force evaluations sit at (n + j/m) Dt_E, j = 1..m (the
//      DEM runs one substep ahead of the body: the constructor takes the first substep);
//   3. Newmark advances the body with F_{n+1} = F_external + F_c, F_c the reactions
//      Phi(X_H)^T(-F) of the last substep's contacts (the one at t_{n+1});
//   4. the wall snaps to x_k(U_{n+1}) at the next step's start; the jump, O(beta Dt_E^2 U''),
//      is reported to the solver's skin test, and the contact velocity over that interval
//      includes it (an incremental shear spring would otherwise miss the jump and, its wall
//      velocity half a step ahead of the disc's lagged one, pump energy into the contact).
// Evaluating the force from the state at the start of the step instead (the force lagged one
// step) is unstable for every Dt_E with average acceleration: the lagged spring's amplification
// is about 1 + (omega Dt_E)^2 / 2 per step, a disc rattling on the beam's corner. The explicit
// element's own limit: Dt_E < sqrt(2 / gamma) / omega_c, omega_c^2 = k (1/m_disc +
// lambda_max(Phi M^-1 Phi^T)), the contact spring between the disc and the body's point
// inverse mass (interface_stability.hpp; the stress test coupling_stability measures the
// actual limit: 1.09 of it frictionless and 1.00 with friction 0.5 for average
// acceleration, 1.22 for the thesis's 1.5 / 0.8).
//
// Energy (tracked): the body's kinetic and strain energy, the work of the external (constant)
// load and of the interface loads, each a trapezoid over the EFG step (exact for Newmark's
// average acceleration, gamma = 1/2, beta = 1/4, on a linear undamped body); the DEM ledger's
// boundary work is the work the wall did on the discs. Their sum with the body's work is the
// interface's energy error (zero for a perfect interface).
#pragma once

#include "coupling/interface_load.hpp"
#include "dem/solver.hpp"
#include "efg/newmark.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace demefg::coupling {

/// The body's side of the coupled energy ledger [J] (2D: with the body's thickness in M, K).
struct BodyLedger {
    double kinetic = 0.0;          ///< (1/2) U'^T M U'
    double strain = 0.0;           ///< (1/2) U^T K U
    double external_work = 0.0;    ///< work of the external load since t = 0
    double interface_work = 0.0;   ///< work of the discs on the body since t = 0
    double algorithmic_loss = 0.0; ///< work in less energy gained (Newmark's numerical damping)
};

template <class Model> class StaggeredCoupling {
  public:
    /// The wall is scene wall `wall_index` of the solver's scene and already has the shape of
    /// the initial state (set_state(U_0, U'_0) before the solver was built, so the solver's
    /// t = 0 contacts are against it). Initialises Newmark with F_0 = external + the t = 0
    /// reactions and takes the DEM's first substep. Throws std::invalid_argument for
    /// substeps < 1.
    StaggeredCoupling(dem::Solver<2, Model>& solver, int wall_index, EfgBoundaryWall& wall,
                      efg::NewmarkIntegrator& newmark, Eigen::VectorXd external_force, int substeps,
                      const Eigen::VectorXd& initial_displacement,
                      const Eigen::VectorXd& initial_velocity)
        : solver_(solver), wall_index_(wall_index), wall_(wall), newmark_(newmark),
          external_(std::move(external_force)), substeps_(substeps) {
        static_assert(!Model::rolling_type::active,
                      "the coupling does not transmit rolling torques");
        if (substeps < 1)
            throw std::invalid_argument("substeps = " + std::to_string(substeps) +
                                        ": allowed integers >= 1");
        interface_ = Eigen::VectorXd::Zero(external_.size());
        keep_state(); // the constructor's evaluation: the initial state
        add_interface_loads(wall_, wall_index_, solver_.contacts(), state_,
                            solver_.scene().particles, 1.0, interface_);
        newmark_.initialise(initial_displacement, initial_velocity, external_ + interface_);
        ledger_.kinetic = newmark_.kinetic_energy();
        ledger_.strain = newmark_.strain_energy();
        energy_0_ = ledger_.kinetic + ledger_.strain;
        solver_.step(); // the force at t = 0 again (same state), the disc to x^1
        wall_parameters_ = initial_displacement;
    }

    /// One EFG step of m DEM substeps. Throws dem::InstabilityError when the body's state
    /// stops being finite (the DEM's own checks throw from the solver).
    void step() {
        step([](long) {}, [](long) {});
    }
    /// The same with before(cycle) and after(cycle) around each DEM substep, cycle the
    /// solver's step count before it (the level of its force evaluation): a case that
    /// measures the discs at every cycle or changes the rigid walls' motion at one.
    template <class Before, class After> void step(Before&& before, After&& after) {
        const Eigen::VectorXd previous_interface = interface_;
        const Eigen::VectorXd previous_u = newmark_.displacement();
        const double dt = newmark_.parameters().time_step, beta = newmark_.parameters().beta;
        const Eigen::VectorXd& a = newmark_.acceleration();
        const Eigen::VectorXd step_velocity = newmark_.velocity() + dt * (0.5 - beta) * a;
        // The wall at the first substep's force level, U_n + (1/m)(U~_{n+1} - U_n); each
        // substep's advance moves it by dt/m along the same line. The contact velocity is the
        // wall's velocity over the DEM's last interval (the kernel's disc velocity there is
        // the lagged half step): at the first substep it includes the snap from the last
        // step's predictor to U_n, so the incremental shear spring sees every wall motion.
        const double first = dt / substeps_;
        const Eigen::VectorXd start = previous_u + first * step_velocity;
        solver_.add_wall_travel(wall_index_, wall_.set_state(start, step_velocity));
        wall_.set_contact_velocity((start - wall_parameters_) / first);
        for (int j = 0; j < substeps_; ++j) {
            if (j == 1) wall_.set_contact_velocity(step_velocity);
            if (j == substeps_ - 1) keep_state(); // the last substep's force level
            const long cycle = solver_.step_count();
            before(cycle);
            solver_.step();
            after(cycle);
        }
        wall_parameters_ = previous_u + dt * step_velocity; // U~_{n+1}: the last force level
        interface_.setZero();
        resultant_ = add_interface_loads(wall_, wall_index_, solver_.contacts(), state_,
                                         solver_.scene().particles, 1.0, interface_);
        newmark_.step(external_ + interface_);
        ++steps_;
        const Eigen::VectorXd& u = newmark_.displacement();
        if (!u.allFinite() || !newmark_.velocity().allFinite())
            throw dem::InstabilityError("coupled step " + std::to_string(steps_) +
                                            ": the EFG body's displacement is no longer finite",
                                        solver_.step_count(), -1, -1, dt);
        const Eigen::VectorXd du = u - previous_u;
        ledger_.interface_work += 0.5 * du.dot(previous_interface + interface_);
        ledger_.external_work += du.dot(external_);
        const double kinetic = newmark_.kinetic_energy(), strain = newmark_.strain_energy();
        ledger_.kinetic = kinetic;
        ledger_.strain = strain;
        ledger_.algorithmic_loss =
            energy_0_ + ledger_.interface_work + ledger_.external_work - kinetic - strain;
    }

    long steps() const { return steps_; }
    double time() const { return newmark_.time(); }
    int substeps() const { return substeps_; }
    /// The last step's interface load vector F_c [N] and the resultant of its reactions [N].
    const Eigen::VectorXd& interface_force() const { return interface_; }
    const Vec2& interface_resultant() const { return resultant_; }
    const BodyLedger& body_energy() const { return ledger_; }
    /// The interface's energy error [J]: the wall's work on the discs (DEM ledger) plus the
    /// discs' work on the body (zero for a consistent interface; lags by one substep).
    double interface_energy_error() const {
        return solver_.energy().boundary_work + ledger_.interface_work;
    }

  private:
    /// The centres and wall shape the next force evaluation uses (step() drifts both after it,
    /// so a contact located afterwards would be off by dt v: a first-order error in X_H).
    void keep_state() {
        state_.centres = solver_.scene().particles.position;
        state_.vertices = wall_.vertices();
    }

    dem::Solver<2, Model>& solver_;
    int wall_index_;
    EfgBoundaryWall& wall_;
    efg::NewmarkIntegrator& newmark_;
    Eigen::VectorXd external_, interface_;
    Eigen::VectorXd wall_parameters_; ///< U of the wall's shape at the DEM's last force level
    Vec2 resultant_ = Vec2::Zero();
    ContactState state_;
    int substeps_;
    long steps_ = 0;
    BodyLedger ledger_;
    double energy_0_ = 0.0;
};

} // namespace demefg::coupling
