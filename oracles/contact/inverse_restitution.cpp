// Inverse problem e -> zeta by GSL's Brent root bracketing solver.
#include "oracles/contact/inverse_restitution.hpp"

#include "oracles/common/argument_checks.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
namespace {

using detail::format_number;
using detail::require;

constexpr double zeta_absolute_tolerance = 1e-13; // stated in the header
constexpr int max_iterations = 200;               // Brent needs ~50 from a unit bracket

/// What the GSL callback sees: the restitution curve, the target and the first exception
/// the curve threw (an exception must not cross GSL's C frames, so it is parked here and
/// rethrown after the GSL call returns).
struct Residual {
    const std::function<double(double)>* restitution;
    double target;
    std::exception_ptr failure;
};

double residual(double zeta, void* params) {
    auto& r = *static_cast<Residual*>(params);
    try {
        return (*r.restitution)(zeta)-r.target;
    } catch (...) {
        if (!r.failure) r.failure = std::current_exception();
        return std::numeric_limits<double>::quiet_NaN(); // GSL stops with GSL_EBADFUNC
    }
}

/// Turns GSL's abort-on-error handler off for the lifetime of the guard.
class GslErrorHandlerOff {
  public:
    GslErrorHandlerOff() : previous_(gsl_set_error_handler_off()) {}
    ~GslErrorHandlerOff() { gsl_set_error_handler(previous_); }
    GslErrorHandlerOff(const GslErrorHandlerOff&) = delete;
    GslErrorHandlerOff& operator=(const GslErrorHandlerOff&) = delete;

  private:
    gsl_error_handler_t* previous_;
};

void check_gsl(int status, const char* function, Residual& r) {
    if (r.failure) std::rethrow_exception(r.failure);
    if (status != GSL_SUCCESS) {
        throw std::runtime_error(std::string(function) + " failed: " + gsl_strerror(status));
    }
}

} // namespace

double damping_ratio_for_restitution(const std::function<double(double)>& restitution, double e,
                                     double zeta_min, double zeta_max) {
    if (!restitution) throw std::invalid_argument("restitution is an empty function");
    require(std::isfinite(zeta_min) && zeta_min >= 0.0, "zeta_min", zeta_min, "[0, inf)");
    std::string above_min = "(zeta_min, inf) = (";
    above_min += format_number(zeta_min);
    above_min += ", inf)";
    require(std::isfinite(zeta_max) && zeta_max > zeta_min, "zeta_max", zeta_max,
            above_min.c_str());
    require(std::isfinite(e), "e", e, "(-inf, inf)");

    Residual r{&restitution, e, nullptr};
    const double at_min = residual(zeta_min, &r);
    const double at_max = residual(zeta_max, &r);
    if (r.failure) std::rethrow_exception(r.failure);
    if (at_min == 0.0) return zeta_min;
    if (at_max == 0.0) return zeta_max;
    if (!(at_min * at_max < 0.0)) {
        const double e_low = std::min(at_min, at_max) + e;
        const double e_high = std::max(at_min, at_max) + e;
        throw std::invalid_argument("e = " + format_number(e) + " is outside [" +
                                    format_number(e_low) + ", " + format_number(e_high) +
                                    "], the restitution over zeta in [" + format_number(zeta_min) +
                                    ", " + format_number(zeta_max) + "]");
    }

    const GslErrorHandlerOff handler_off; // report by status codes, never abort()
    std::unique_ptr<gsl_root_fsolver, decltype(&gsl_root_fsolver_free)> solver(
        gsl_root_fsolver_alloc(gsl_root_fsolver_brent), &gsl_root_fsolver_free);
    if (!solver) throw std::runtime_error("gsl_root_fsolver_alloc failed: out of memory");
    gsl_function f;
    f.function = &residual;
    f.params = &r;
    check_gsl(gsl_root_fsolver_set(solver.get(), &f, zeta_min, zeta_max), "gsl_root_fsolver_set",
              r);
    for (int iteration = 0; iteration < max_iterations; ++iteration) {
        check_gsl(gsl_root_fsolver_iterate(solver.get()), "gsl_root_fsolver_iterate", r);
        const double lower = gsl_root_fsolver_x_lower(solver.get());
        const double upper = gsl_root_fsolver_x_upper(solver.get());
        const int status = gsl_root_test_interval(lower, upper, zeta_absolute_tolerance, 0.0);
        if (status == GSL_SUCCESS) return gsl_root_fsolver_root(solver.get());
        if (status != GSL_CONTINUE) check_gsl(status, "gsl_root_test_interval", r);
    }
    throw std::runtime_error("damping_ratio_for_restitution: Brent did not converge in " +
                             std::to_string(max_iterations) +
                             " iterations for e = " + format_number(e));
}

} // namespace demefg::oracle
