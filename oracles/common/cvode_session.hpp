// A small RAII owner of one SUNDIALS CVODE integration (SUNDIALS 6.4): the SUNContext, the
// state and tolerance vectors, the CVODE memory and the nonlinear solver. Every CVODE call is
// checked and a failure throws std::runtime_error naming the function, its flag and CVODE's
// own message, in the manner of the check_flag helper of the SUNDIALS cvRoberts example.
#pragma once

#include <cvode/cvode.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_nonlinearsolver.h>
#include <sundials/sundials_nvector.h>

#include <memory>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace demefg::oracle {

/// Throws std::runtime_error("CVODE: <function> failed with <flag name> (<flag>)[: detail]")
/// when flag < 0; returns flag otherwise.
int check_cvode_flag(int flag, const char* function, const std::string& detail = {});

/// One initial-value problem y' = f(t, y) integrated by CVODE's Adams-Moulton method
/// (variable order up to 12, for non-stiff problems) with fixed-point iteration, so no
/// Jacobian or linear solver is needed. Not copyable: it owns the C resources.
class CvodeSession {
  public:
    /// Copies y0; `user_data` is passed to `rhs` and to the root functions.
    CvodeSession(CVRhsFn rhs, void* user_data, double t0, std::span<const double> y0,
                 double relative_tolerance, std::span<const double> absolute_tolerance);
    ~CvodeSession();
    CvodeSession(const CvodeSession&) = delete;
    CvodeSession& operator=(const CvodeSession&) = delete;

    /// Starts a new problem of the same size on the same CVODE memory (CVodeReInit: the
    /// history, step size, order and counters are reset as for a new session; the right-hand
    /// side, user data and nonlinear solver are kept). Root functions, the stop time and the
    /// step limits must be set again. Saves the allocations of a new session when many short
    /// problems follow one another (an event-driven solver's segments).
    void restart(double t0, std::span<const double> y0, double relative_tolerance,
                 std::span<const double> absolute_tolerance);
    std::size_t size() const { return size_; }

    /// Root functions g_i(t, y); directions[i] = -1 reports only decreasing crossings, +1
    /// only increasing, 0 both. CVODE never reports a root at t0: a g_i that is exactly zero
    /// there is switched off until it leaves zero (cvRcheck1).
    void set_root_functions(CVRootFn roots, std::span<const int> directions);
    void set_stop_time(double stop_time);
    void set_max_step(double max_step);
    void set_max_num_steps(long max_steps);

    /// Integrates toward t_out (CV_NORMAL) and returns true if it stopped at a root, false
    /// if it reached t_out or the stop time.
    bool advance(double t_out);

    double time() const { return time_; }
    double state(std::size_t i) const;
    /// rootsfound from CVodeGetRootInfo after a root return: +1/-1 for the g_i that crossed
    /// zero (increasing/decreasing), 0 for the others.
    std::vector<int> roots_found() const;
    long num_steps() const;

  private:
    struct ContextDeleter {
        void operator()(SUNContext context) const;
    };
    struct VectorDeleter {
        void operator()(N_Vector vector) const;
    };
    struct SolverDeleter {
        void operator()(SUNNonlinearSolver solver) const;
    };
    struct CvodeDeleter {
        void operator()(void* cvode_memory) const;
    };

    int check(int flag, const char* function) const;
    static void record_error(int error_code, const char* module, const char* function,
                             char* message, void* session);

    // Declaration order is release order reversed: CVODE memory first, the context last.
    std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context_;
    std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> state_;
    std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> absolute_tolerance_;
    std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, SolverDeleter> nonlinear_solver_;
    std::unique_ptr<void, CvodeDeleter> cvode_;
    std::size_t size_ = 0;
    int num_roots_ = 0;
    double time_ = 0.0;
    std::string last_message_; ///< CVODE's last error or warning text, quoted on failure
};

} // namespace demefg::oracle
