// RAII wrapper around one CVODE integration; see oracles/common/cvode_session.hpp.
#include "oracles/common/cvode_session.hpp"

#include <nvector/nvector_serial.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace demefg::oracle {
namespace {

constexpr int no_anderson_acceleration = 0; // fixed-point iteration without acceleration

} // namespace

int check_cvode_flag(int flag, const char* function, const std::string& detail) {
    if (flag < 0) {
        // CVodeGetReturnFlagName returns a malloc'ed string the caller frees.
        char* name = CVodeGetReturnFlagName(flag);
        std::string message = std::string("CVODE: ") + function + " failed with " +
                              (name ? name : "unknown flag") + " (" + std::to_string(flag) + ")";
        std::free(name);
        if (!detail.empty()) message += ": " + detail;
        throw std::runtime_error(message);
    }
    return flag;
}

void CvodeSession::ContextDeleter::operator()(SUNContext context) const {
    SUNContext_Free(&context);
}
void CvodeSession::VectorDeleter::operator()(N_Vector vector) const {
    N_VDestroy(vector);
}
void CvodeSession::SolverDeleter::operator()(SUNNonlinearSolver solver) const {
    SUNNonlinSolFree(solver);
}
void CvodeSession::CvodeDeleter::operator()(void* cvode_memory) const {
    CVodeFree(&cvode_memory);
}

CvodeSession::CvodeSession(CVRhsFn rhs, void* user_data, double t0, std::span<const double> y0,
                           double relative_tolerance, std::span<const double> absolute_tolerance)
    : size_(y0.size()), time_(t0) {
    if (absolute_tolerance.size() != y0.size()) {
        throw std::invalid_argument("CvodeSession: absolute_tolerance has " +
                                    std::to_string(absolute_tolerance.size()) +
                                    " entries for a state of " + std::to_string(y0.size()));
    }
    SUNContext context = nullptr;
    if (const int flag = SUNContext_Create(nullptr, &context); flag != 0) {
        throw std::runtime_error("CVODE: SUNContext_Create failed with flag " +
                                 std::to_string(flag));
    }
    context_.reset(context);

    const auto length = static_cast<sunindextype>(size_);
    state_.reset(N_VNew_Serial(length, context));
    absolute_tolerance_.reset(N_VNew_Serial(length, context));
    if (!state_ || !absolute_tolerance_) {
        throw std::runtime_error("CVODE: N_VNew_Serial returned NULL");
    }
    for (std::size_t i = 0; i < size_; ++i) {
        N_VGetArrayPointer(state_.get())[i] = y0[i];
        N_VGetArrayPointer(absolute_tolerance_.get())[i] = absolute_tolerance[i];
    }

    cvode_.reset(CVodeCreate(CV_ADAMS, context));
    if (!cvode_) throw std::runtime_error("CVODE: CVodeCreate returned NULL");
    // From here on CVODE reports through record_error instead of printing to stderr.
    check(CVodeSetErrHandlerFn(cvode_.get(), &CvodeSession::record_error, this),
          "CVodeSetErrHandlerFn");
    check(CVodeInit(cvode_.get(), rhs, t0, state_.get()), "CVodeInit");
    check(CVodeSetUserData(cvode_.get(), user_data), "CVodeSetUserData");
    check(CVodeSVtolerances(cvode_.get(), relative_tolerance, absolute_tolerance_.get()),
          "CVodeSVtolerances");

    nonlinear_solver_.reset(
        SUNNonlinSol_FixedPoint(state_.get(), no_anderson_acceleration, context));
    if (!nonlinear_solver_) {
        throw std::runtime_error("CVODE: SUNNonlinSol_FixedPoint returned NULL");
    }
    check(CVodeSetNonlinearSolver(cvode_.get(), nonlinear_solver_.get()),
          "CVodeSetNonlinearSolver");
}

CvodeSession::~CvodeSession() = default;

void CvodeSession::restart(double t0, std::span<const double> y0, double relative_tolerance,
                           std::span<const double> absolute_tolerance) {
    if (y0.size() != size_ || absolute_tolerance.size() != size_) {
        throw std::invalid_argument("CvodeSession::restart: a state of " +
                                    std::to_string(y0.size()) + " and tolerances of " +
                                    std::to_string(absolute_tolerance.size()) +
                                    " entries for a session of " + std::to_string(size_));
    }
    for (std::size_t i = 0; i < size_; ++i) {
        N_VGetArrayPointer(state_.get())[i] = y0[i];
        N_VGetArrayPointer(absolute_tolerance_.get())[i] = absolute_tolerance[i];
    }
    time_ = t0;
    last_message_.clear();
    check(CVodeReInit(cvode_.get(), t0, state_.get()), "CVodeReInit");
    check(CVodeSVtolerances(cvode_.get(), relative_tolerance, absolute_tolerance_.get()),
          "CVodeSVtolerances");
}

int CvodeSession::check(int flag, const char* function) const {
    return check_cvode_flag(flag, function, last_message_);
}

void CvodeSession::record_error(int /*error_code*/, const char* module, const char* function,
                                char* message, void* session) {
    static_cast<CvodeSession*>(session)->last_message_ =
        std::string(module) + " " + function + ": " + message;
}

void CvodeSession::set_root_functions(CVRootFn roots, std::span<const int> directions) {
    num_roots_ = static_cast<int>(directions.size());
    check(CVodeRootInit(cvode_.get(), num_roots_, roots), "CVodeRootInit");
    std::vector<int> copy(directions.begin(), directions.end()); // CVODE takes int*
    check(CVodeSetRootDirection(cvode_.get(), copy.data()), "CVodeSetRootDirection");
}

void CvodeSession::set_stop_time(double stop_time) {
    check(CVodeSetStopTime(cvode_.get(), stop_time), "CVodeSetStopTime");
}

void CvodeSession::set_max_step(double max_step) {
    check(CVodeSetMaxStep(cvode_.get(), max_step), "CVodeSetMaxStep");
}

void CvodeSession::set_max_num_steps(long max_steps) {
    check(CVodeSetMaxNumSteps(cvode_.get(), max_steps), "CVodeSetMaxNumSteps");
}

bool CvodeSession::advance(double t_out) {
    const int flag = check(CVode(cvode_.get(), t_out, state_.get(), &time_, CV_NORMAL), "CVode");
    return flag == CV_ROOT_RETURN;
}

double CvodeSession::state(std::size_t i) const {
    return N_VGetArrayPointer(state_.get())[i];
}

std::vector<int> CvodeSession::roots_found() const {
    std::vector<int> found(static_cast<std::size_t>(num_roots_), 0);
    check(CVodeGetRootInfo(cvode_.get(), found.data()), "CVodeGetRootInfo");
    return found;
}

long CvodeSession::num_steps() const {
    long steps = 0;
    check(CVodeGetNumSteps(cvode_.get(), &steps), "CVodeGetNumSteps");
    return steps;
}

} // namespace demefg::oracle
