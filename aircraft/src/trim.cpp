#include "aircraft/trim.h"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <sstream>

#include "aircraft/atmosphere.h"
#include "aircraft/servos.h"

namespace b747::aircraft {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kNumUnknowns = 7;
using Vec = Eigen::Matrix<double, kNumUnknowns, 1>;
using Mat = Eigen::Matrix<double, kNumUnknowns, kNumUnknowns>;

// Unknowns: alpha, lateral (bank or sideslip), theta, pitch surface, EPR, aileron, rudder.
enum Unknown { kAlpha, kLateral, kTheta, kPitch, kEpr, kAileron, kRudder };
const char* const kUnknownNames[kNumUnknowns] = {"alpha", "bank/sideslip", "theta", "pitch surface",
                                                 "EPR", "aileron", "rudder"};

struct Candidate {
  State x{};
  Commands u;
  double beta = 0, phi = 0;
};

Candidate build(const Model& m, const TrimSpec& spec, const Vec& z) {
  Candidate c;
  const double alpha = z(kAlpha), theta = z(kTheta);
  c.beta = spec.lateral == LateralTrim::wings_level ? z(kLateral) : 0.0;
  c.phi = spec.lateral == LateralTrim::zero_sideslip ? z(kLateral) : 0.0;
  const double psi = spec.heading_deg * kDeg;
  const double psi_dot = spec.turn_rate_deg_s * kDeg;

  Commands& u = c.u;
  for (double& v : u.values) v = 0.0;
  u[Control::inner_flaps] = u[Control::outer_flaps] = spec.flap_deg * kDeg;
  u[Control::landing_gear] = spec.gear_down ? 1.0 : 0.0;
  const bool stab_trims = spec.pitch_surface == PitchTrimSurface::stabilizer;
  u[Control::stabilizer] = stab_trims ? z(kPitch) : spec.stabilizer_deg * kDeg;
  const double de = stab_trims ? spec.elevator_deg * kDeg : z(kPitch);
  for (Control e : {Control::right_inner_elevator, Control::left_inner_elevator,
                    Control::right_outer_elevator, Control::left_outer_elevator})
    u[e] = de;
  // delta_a = left - right (CR-2144), shared equally by each side.
  u[Control::left_inner_aileron] = u[Control::left_outer_aileron] = 0.5 * z(kAileron);
  u[Control::right_inner_aileron] = u[Control::right_outer_aileron] = -0.5 * z(kAileron);
  u[Control::upper_rudder] = u[Control::lower_rudder] = z(kRudder);
  for (Control e : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4})
    u[e] = z(kEpr);

  State& x = c.x;
  x[kXNorth] = x[kYEast] = 0.0;
  x[kZDown] = -spec.h_m;
  const double V = spec.V_tas_mps;
  x[kU] = V * std::cos(alpha) * std::cos(c.beta);
  x[kV] = V * std::sin(c.beta);
  x[kW] = V * std::sin(alpha) * std::cos(c.beta);
  const Eigen::Vector4d q = quaternion_from_euler({c.phi, theta, psi});
  for (std::size_t i = 0; i < 4; ++i) x[kQuatW + i] = q(static_cast<Eigen::Index>(i));
  x[kP] = -psi_dot * std::sin(theta);
  x[kQ] = psi_dot * std::sin(c.phi) * std::cos(theta);
  x[kR] = psi_dot * std::cos(c.phi) * std::cos(theta);
  // Servos sit at their commands, without stops, so the Newton iteration sees a smooth plant;
  // the stops are checked once converged. The flaps go first: the aileron lockout reads them.
  for (Control k : all_controls()) x[servo_state(k)] = u[k];
  const double gain = outboard_aileron_gain(m, x.data());
  x[servo_state(Control::left_outer_aileron)] *= gain;
  x[servo_state(Control::right_outer_aileron)] *= gain;
  return c;
}

Vec residual(const Model& m, const Data& d, const TrimSpec& spec, const Vec& z, Status* status = nullptr) {
  const Candidate c = build(m, spec, z);
  State xdot{};
  const Status st = derivatives(m, d, 0.0, c.x.data(), c.u, Gust{}, xdot.data());
  if (status) *status = st;
  Vec r;
  r << xdot[kU], xdot[kV], xdot[kW], xdot[kP], xdot[kQ], xdot[kR],
      -xdot[kZDown] - spec.V_tas_mps * std::sin(spec.flight_path_deg * kDeg);
  return r;
}

std::string describe_unknowns(const Vec& z) {
  std::ostringstream os;
  for (int i = 0; i < kNumUnknowns; ++i) {
    const double v = i == kEpr ? z(i) : z(i) / kDeg;
    os << (i ? ", " : "") << kUnknownNames[i] << " " << v << (i == kEpr ? "" : " deg");
  }
  return os.str();
}

void check_within_limits(const Model& m, const Data& d, const TrimSpec& spec, const Candidate& c) {
  const FlightState fs = observe(m, d, c.x.data());
  const ServoAir air{fs.qbar_Pa, fs.alpha_rad, fs.beta_rad};
  for (Control k : all_controls()) {
    if (d.faults[k].active) continue;
    const double target = servo_target(m, d, k, 0.0, c.x.data(), c.u[k], air);
    const bool outer = k == Control::left_outer_aileron || k == Control::right_outer_aileron;
    const double wanted = outer ? c.x[servo_state(k)] : c.u[k];
    if (std::fabs(target - wanted) > 1e-9) {
      std::ostringstream os;
      os << "trim needs " << name(k) << " at " << (is_engine(k) ? wanted : wanted / kDeg)
         << (is_engine(k) ? " EPR" : " deg") << ", beyond what it can reach ("
         << (is_engine(k) ? target : target / kDeg) << ") at h " << spec.h_m << " m, V "
         << spec.V_tas_mps << " m/s";
      throw TrimError(os.str());
    }
  }
  State xdot{};
  if (derivatives(m, d, 0.0, c.x.data(), c.u, Gust{}, xdot.data()) == Status::out_of_envelope) {
    std::ostringstream os;
    os << "the trimmed state (alpha " << fs.alpha_rad / kDeg << " deg, V " << fs.V_tas_mps << " m/s, h "
       << fs.h_m << " m) is outside the model's envelope (the aircraft's aero.envelope)";
    throw TrimError(os.str());
  }
}

}  // namespace

TrimResult trim(const Model& m, const Data& d, const TrimSpec& spec) {
  Vec z;
  const double gamma = spec.flight_path_deg * kDeg;
  const double bank_guess = spec.lateral == LateralTrim::zero_sideslip
                                ? std::atan(spec.V_tas_mps * spec.turn_rate_deg_s * kDeg / kGravity_mps2)
                                : 0.0;
  z << 4.0 * kDeg, bank_guess, 4.0 * kDeg + gamma,
      spec.pitch_surface == PitchTrimSurface::stabilizer ? m.approach[Aero::stabilizer_ref] : 0.0,
      0.5 * (m.epr_idle + m.epr_max), 0.0, 0.0;

  Vec r = residual(m, d, spec, z);
  int it = 0;
  for (; it < spec.max_iterations && !(r.norm() < spec.tolerance); ++it) {
    Mat J;
    for (int j = 0; j < kNumUnknowns; ++j) {
      const double h = 1e-6 * std::max(1.0, std::fabs(z(j)));
      Vec zp = z, zm = z;
      zp(j) += h;
      zm(j) -= h;
      J.col(j) = (residual(m, d, spec, zp) - residual(m, d, spec, zm)) / (2.0 * h);
    }
    const Vec step = J.colPivHouseholderQr().solve(-r);
    if (!step.allFinite())
      throw TrimError("trim: singular Jacobian at " + describe_unknowns(z));
    // Backtracking keeps the iteration inside the region where the residual falls.
    double lambda = 1.0;
    Vec z_new = z + step, r_new = residual(m, d, spec, z_new);
    while (!(r_new.norm() < r.norm()) && lambda > 1e-4) {
      lambda *= 0.5;
      z_new = z + lambda * step;
      r_new = residual(m, d, spec, z_new);
    }
    z = z_new;
    r = r_new;
  }
  if (!(r.norm() < spec.tolerance)) {
    std::ostringstream os;
    os << "trim did not converge in " << it << " iterations: |residual| " << r.norm() << " at "
       << describe_unknowns(z);
    throw TrimError(os.str());
  }
  const Candidate c = build(m, spec, z);
  check_within_limits(m, d, spec, c);

  TrimResult out;
  out.x = c.x;
  // A failed or separated engine winds down to idle; start it there so the run starts steady.
  for (Control k : {Control::engine_1, Control::engine_2, Control::engine_3, Control::engine_4})
    if (d.faults[k].active) out.x[servo_state(k)] = m.servos[k].min;
  out.u = c.u;
  out.alpha_rad = z(kAlpha);
  out.beta_rad = c.beta;
  out.phi_rad = c.phi;
  out.theta_rad = z(kTheta);
  out.epr = z(kEpr);
  out.residual_norm = r.norm();
  out.iterations = it;
  return out;
}

}  // namespace b747::aircraft
