#include "app/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cstdlib>
#include <cstring>
#include <sstream>

#include "app/serial_vector_ops.h"

namespace b747::app {
namespace {

// What CVODE's callback sees: the system, and how its last evaluation went (CVODE does not
// always say that a failure came from the right-hand side: the Adams fixed-point iteration
// reports a failed evaluation as CV_CONV_FAILURE).
struct RhsContext {
  OdeSystem* system = nullptr;
  int last_flag = 0;
};

}  // namespace

struct CvodeIntegrator::Sundials {
  RhsContext rhs;
  SUNContext context = nullptr;
  N_Vector x = nullptr;
  N_Vector abstol = nullptr;
  void* cvode = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;

  ~Sundials() {
    if (cvode) CVodeFree(&cvode);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (abstol) N_VDestroy(abstol);
    if (x) N_VDestroy(x);
    if (context) SUNContext_Free(&context);
  }
};

namespace {

// CVODE calls back into C++ through this trampoline; the system promises not to throw.
int rhs_trampoline(sunrealtype t, N_Vector x, N_Vector xdot, void* user_data) {
  auto* context = static_cast<RhsContext*>(user_data);
  context->last_flag = context->system->derivatives(t, N_VGetArrayPointer(x), N_VGetArrayPointer(xdot));
  return context->last_flag;
}

// CVODE prints its own errors by default; ours are raised as exceptions with the same facts.
void silent_error_handler(int, const char*, const char*, char*, void*) {}

// CVodeGetReturnFlagName returns a string it allocated with malloc; the caller frees it.
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  if (!name) return "flag " + std::to_string(flag);
  std::string copy(name);
  std::free(name);
  return copy;
}

void check(int flag, const char* call, double t_s) {
  if (flag >= 0) return;
  std::ostringstream msg;
  msg << "CVODE " << call << " failed at t = " << t_s << " s: " << flag_name(flag);
  throw IntegrationError(msg.str(), t_s);
}

template <class T>
T* check_ptr(T* p, const char* what) {
  if (!p) throw IntegrationError(std::string("SUNDIALS could not create ") + what, 0.0);
  return p;
}

}  // namespace

CvodeIntegrator::CvodeIntegrator(OdeSystem& system, const IntegratorSettings& settings,
                                 double t0_s, const double* x0,
                                 const std::vector<double>& absolute_tols)
    : s_(std::make_unique<Sundials>()), system_(system), n_(system.size()), t_s_(t0_s) {
  if (!absolute_tols.empty() && static_cast<int>(absolute_tols.size()) != n_)
    throw std::invalid_argument("CvodeIntegrator: one absolute tolerance per state expected");
  if (SUNContext_Create(nullptr, &s_->context) != 0) throw IntegrationError("SUNContext_Create failed", t0_s);
  s_->x = check_ptr(N_VNew_Serial(n_, s_->context), "the state vector");
  install_compiled_vector_ops(s_->x);
  std::memcpy(N_VGetArrayPointer(s_->x), x0, sizeof(double) * static_cast<std::size_t>(n_));

  if (settings.method != IntegrationMethod::bdf && settings.method != IntegrationMethod::adams)
    throw std::invalid_argument("CvodeIntegrator: CVODE offers bdf and adams only");
  const bool bdf = settings.method == IntegrationMethod::bdf;
  s_->cvode = check_ptr(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, s_->context), "the CVODE memory");
  check(CVodeSetErrHandlerFn(s_->cvode, silent_error_handler, nullptr), "CVodeSetErrHandlerFn", t0_s);
  check(CVodeInit(s_->cvode, rhs_trampoline, t0_s, s_->x), "CVodeInit", t0_s);
  s_->rhs.system = &system_;
  check(CVodeSetUserData(s_->cvode, &s_->rhs), "CVodeSetUserData", t0_s);
  if (absolute_tols.empty()) {
    check(CVodeSStolerances(s_->cvode, settings.relative_tol, settings.absolute_tol),
          "CVodeSStolerances", t0_s);
  } else {
    s_->abstol = check_ptr(N_VNew_Serial(n_, s_->context), "the tolerance vector");
    install_compiled_vector_ops(s_->abstol);
    std::memcpy(N_VGetArrayPointer(s_->abstol), absolute_tols.data(), sizeof(double) * absolute_tols.size());
    check(CVodeSVtolerances(s_->cvode, settings.relative_tol, s_->abstol), "CVodeSVtolerances", t0_s);
  }
  if (bdf) {
    s_->jacobian = check_ptr(SUNDenseMatrix(n_, n_, s_->context), "the Jacobian matrix");
    s_->linear_solver = check_ptr(SUNLinSol_Dense(s_->x, s_->jacobian, s_->context), "the linear solver");
    check(CVodeSetLinearSolver(s_->cvode, s_->linear_solver, s_->jacobian), "CVodeSetLinearSolver", t0_s);
  } else {
    s_->nonlinear_solver = check_ptr(SUNNonlinSol_FixedPoint(s_->x, 0, s_->context), "the fixed-point solver");
    check(CVodeSetNonlinearSolver(s_->cvode, s_->nonlinear_solver), "CVodeSetNonlinearSolver", t0_s);
  }
  if (settings.max_order > 0) check(CVodeSetMaxOrd(s_->cvode, settings.max_order), "CVodeSetMaxOrd", t0_s);
  if (settings.max_step_s > 0.0) check(CVodeSetMaxStep(s_->cvode, settings.max_step_s), "CVodeSetMaxStep", t0_s);
  check(CVodeSetMaxNumSteps(s_->cvode, settings.max_num_steps), "CVodeSetMaxNumSteps", t0_s);
}

CvodeIntegrator::~CvodeIntegrator() = default;

const double* CvodeIntegrator::advance_to(double t_s) {
  // the stop time is cleared each time CVODE reaches it (SUNDIALS 6.4), so set it every call
  check(CVodeSetStopTime(s_->cvode, t_s), "CVodeSetStopTime", t_s_);
  double t_reached = t_s_;
  const int flag = CVode(s_->cvode, t_s, s_->x, &t_reached, CV_NORMAL);
  if (flag < 0) {
    std::ostringstream msg;
    msg << "CVODE failed at t = " << t_reached << " s: " << flag_name(flag);
    if (flag == CV_RHSFUNC_FAIL || flag == CV_REPTD_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR ||
        flag == CV_FIRST_RHSFUNC_ERR || s_->rhs.last_flag != 0)
      msg << " (" << system_.failure_reason() << ")";
    throw IntegrationError(msg.str(), t_reached);
  }
  t_s_ = t_s;  // CV_TSTOP_RETURN lands on t_s exactly
  return N_VGetArrayPointer(s_->x);
}

void CvodeIntegrator::reinit(double t_s, const double* x) {
  const IntegratorStats so_far = stats();
  before_reinits_ = so_far;
  ++before_reinits_.reinits;
  double* dst = N_VGetArrayPointer(s_->x);
  if (dst != x) std::memcpy(dst, x, sizeof(double) * static_cast<std::size_t>(n_));
  check(CVodeReInit(s_->cvode, t_s, s_->x), "CVodeReInit", t_s);
  t_s_ = t_s;
}

const double* CvodeIntegrator::state() const { return N_VGetArrayPointer(s_->x); }

IntegratorStats CvodeIntegrator::stats() const {
  long steps = 0, rhs = 0, error_tests = 0, nonlinear = 0;
  CVodeGetNumSteps(s_->cvode, &steps);
  CVodeGetNumRhsEvals(s_->cvode, &rhs);
  CVodeGetNumErrTestFails(s_->cvode, &error_tests);
  CVodeGetNumNonlinSolvConvFails(s_->cvode, &nonlinear);
  IntegratorStats st = before_reinits_;
  st.steps += steps;
  st.rhs_evaluations += rhs;
  st.error_test_failures += error_tests;
  st.nonlinear_failures += nonlinear;
  return st;
}

}  // namespace b747::app
