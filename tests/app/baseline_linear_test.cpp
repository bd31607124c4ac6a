// The baseline autopilot against the 747 linearised at the paper's condition (980 m, 92.6 m/s,
// flaps 20): the plant discretised exactly with a zero-order hold at the autopilot's 10 Hz, the
// autopilot's own code measured as a discrete transfer function (impulse responses), and each
// loop broken at its actuator with every other loop closed: gain and phase margins. The linear
// closed loop is also flown in time, so the margins belong to a stable loop.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include "aircraft/aircraft_params.h"
#include "aircraft/linearize.h"
#include "aircraft/model.h"
#include "aircraft/trim.h"
#include "app/baseline_flight.h"
#include "app/config_reader.h"
#include "paper_condition.h"

namespace b747::app {
namespace {

using Complex = std::complex<double>;
using aircraft::Output;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kDt = 0.1;  // the autopilot's sample time
constexpr int kNumLoops = 4;  // elevator, aileron, rudder, EPR
const char* const kLoopNames[kNumLoops] = {"elevator", "aileron", "rudder", "EPR"};

// The grouped command with a unit increment in loop i (spoilers stay out in small signals).
control::BaselineCommands unit_command(int i) {
  control::BaselineCommands c;
  (i == 0 ? c.elevator_rad : i == 1 ? c.aileron_rad : i == 2 ? c.rudder_rad : c.epr) = 1.0;
  return c;
}
double loop_value(const control::BaselineCommands& c, int i) {
  return i == 0 ? c.elevator_rad : i == 1 ? c.aileron_rad : i == 2 ? c.rudder_rad : c.epr;
}

struct Plant {
  aircraft::TrimResult trim;
  aircraft::Outputs y0;           // trim outputs (psi wrapped to pi at heading 180)
  Eigen::MatrixXd Phi, Gamma, C;  // x+ = Phi x + Gamma u30, y = y0 + C x
  Eigen::MatrixXd Gamma_loops;    // Gamma times the grouping, one column per loop
};

const Plant& plant() {
  static const Plant p = [] {
    const auto params = load_config<aircraft::AircraftParams>(std::string(B747SIM_SOURCE_DIR) +
                                                              "/config/b747_100_200.yaml");
    const aircraft::Model model = aircraft::build_model(params);
    const aircraft::Data data = aircraft::make_data(model);
    Plant out;
    out.trim = aircraft::trim(model, data, test::paper_condition());
    out.y0 = aircraft::true_outputs(aircraft::observe(model, data, out.trim.x.data()));
    const aircraft::LinearModel lin = aircraft::linearize(model, data, out.trim.x, out.trim.u);
    // zero-order hold: exp([A B; 0 0] T) = [Phi Gamma; 0 I]
    const Eigen::Index n = lin.A.rows(), m = lin.B.cols();
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
    M.topLeftCorner(n, n) = lin.A * kDt;
    M.topRightCorner(n, m) = lin.B * kDt;
    const Eigen::MatrixXd E = M.exp();
    out.Phi = E.topLeftCorner(n, n);
    out.Gamma = E.topRightCorner(n, m);
    out.C = lin.C;
    out.Gamma_loops.resize(n, kNumLoops);
    const aircraft::Commands zero{};
    for (int i = 0; i < kNumLoops; ++i) {
      const aircraft::Commands u = spread_commands(zero, unit_command(i));
      out.Gamma_loops.col(i) = out.Gamma * Eigen::Map<const Eigen::VectorXd>(u.values.data(), m);
    }
    return out;
  }();
  return p;
}

const control::BaselineParams& gains() {
  static const auto p = load_config<control::BaselineParams>(std::string(B747SIM_SOURCE_DIR) +
                                                             "/config/baseline_autopilot.yaml");
  return p;
}

Setpoints trim_setpoints() {
  const Plant& p = plant();
  return {.h_m = p.y0[Output::h], .psi_rad = p.y0[Output::psi], .V_tas_mps = p.y0[Output::V_tas]};
}

// The autopilot's small-signal transfer matrix K(e^{jwT}) (4 loops x 7 outputs): engaged in trim,
// then an impulse on one output. Its loops hold up to two integrators in series (altitude ->
// vertical speed PI -> pitch PI), so the twice-differenced impulse response decays and
// K = D2(z) / (1 - z^-1)^2 exactly.
std::vector<Eigen::MatrixXcd> controller_response(const std::vector<double>& w) {
  const Plant& p = plant();
  const control::BaselineCommands trim = group_commands(p.trim.u);
  constexpr int kSteps = 4000;
  constexpr double kImpulse = 1e-5;
  std::vector<Eigen::MatrixXcd> K(w.size(), Eigen::MatrixXcd::Zero(kNumLoops, aircraft::kNumOutputs));
  for (std::size_t j = 0; j < aircraft::kNumOutputs; ++j) {
    control::BaselineAutopilot ap(gains(), trim);
    ap.step(baseline_inputs(p.y0, trim_setpoints()), kDt);  // engage
    std::vector<std::array<double, kNumLoops>> h(kSteps);
    for (int k = 0; k < kSteps; ++k) {
      aircraft::Outputs y = p.y0;
      if (k == 0) y.values[j] += kImpulse;
      const control::BaselineCommands u = ap.step(baseline_inputs(y, trim_setpoints()), kDt);
      for (int i = 0; i < kNumLoops; ++i) h[k][i] = loop_value(u, i) / kImpulse;
    }
    for (int i = 0; i < kNumLoops; ++i) {
      // the tail must have died out, or the transform below would be truncated
      const double tail = h[kSteps - 1][i] - 2 * h[kSteps - 2][i] + h[kSteps - 3][i];
      EXPECT_LT(std::abs(tail), 1e-9) << kLoopNames[i] << " from output " << j;
      for (std::size_t f = 0; f < w.size(); ++f) {
        const Complex zinv = std::exp(Complex(0, -w[f] * kDt));
        Complex sum = 0, zk = 1;
        for (int k = 0; k < kSteps; ++k) {
          const double d2 = h[k][i] - (k >= 1 ? 2 * h[k - 1][i] : 0.0) + (k >= 2 ? h[k - 2][i] : 0.0);
          sum += d2 * zk;
          zk *= zinv;
        }
        K[f](i, static_cast<Eigen::Index>(j)) = sum / ((1.0 - zinv) * (1.0 - zinv));
      }
    }
  }
  return K;
}

struct Margins {
  double gain_margin_dB = INFINITY;  // smallest |GM| over all phase crossovers
  double gain_margin_w = 0;
  double phase_margin_deg = INFINITY;
  double crossover_w = 0;
};

// Loop i broken at its actuator, the other three closed: L = -(M_ii + M_io (I - M_oo)^-1 M_oi)
// with M = K P, so that the closed loop is 1 / (1 + L).
std::vector<Margins> loop_margins() {
  const Plant& p = plant();
  std::vector<double> w;
  for (double x = std::log(2e-3); x < std::log(0.999 * std::numbers::pi / kDt); x += 0.01)
    w.push_back(std::exp(x));
  const std::vector<Eigen::MatrixXcd> K = controller_response(w);
  const Eigen::Index n = p.Phi.rows();
  std::vector<std::vector<Complex>> L(kNumLoops, std::vector<Complex>(w.size()));
  for (std::size_t f = 0; f < w.size(); ++f) {
    const Complex z = std::exp(Complex(0, w[f] * kDt));
    const Eigen::MatrixXcd zI_Phi = z * Eigen::MatrixXcd::Identity(n, n) - p.Phi.cast<Complex>();
    const Eigen::MatrixXcd P = p.C.cast<Complex>() * zI_Phi.partialPivLu().solve(p.Gamma_loops.cast<Complex>());
    const Eigen::MatrixXcd M = K[f] * P;
    for (int i = 0; i < kNumLoops; ++i) {
      std::vector<Eigen::Index> o;
      for (int j = 0; j < kNumLoops; ++j)
        if (j != i) o.push_back(j);
      Eigen::MatrixXcd Moo(3, 3), Moi(3, 1), Mio(1, 3);
      for (int a = 0; a < 3; ++a) {
        Moi(a, 0) = M(o[a], i);
        Mio(0, a) = M(i, o[a]);
        for (int b = 0; b < 3; ++b) Moo(a, b) = M(o[a], o[b]);
      }
      const Eigen::MatrixXcd back = Mio * (Eigen::Matrix3cd::Identity() - Moo).partialPivLu().solve(Moi);
      L[i][f] = -(M(i, i) + back(0, 0));
    }
  }
  std::vector<Margins> out(kNumLoops);
  for (int i = 0; i < kNumLoops; ++i) {
    Margins& mg = out[i];
    // crossings located by linear interpolation between neighbouring frequencies
    for (std::size_t f = 1; f < w.size(); ++f) {
      const Complex a = L[i][f - 1], b = L[i][f];
      const double ga = std::log(std::abs(a)), gb = std::log(std::abs(b));
      if (ga * gb <= 0.0 && ga != gb) {
        const Complex c = a + (b - a) * (ga / (ga - gb));
        const double pm = std::abs(std::arg(-c)) / kDeg;  // angle from the -1 point
        if (pm < mg.phase_margin_deg) {
          mg.phase_margin_deg = pm;
          mg.crossover_w = w[f];
        }
      }
      if (a.imag() * b.imag() <= 0.0 && a.imag() != b.imag()) {
        const Complex c = a + (b - a) * (a.imag() / (a.imag() - b.imag()));
        if (c.real() >= 0.0) continue;
        const double gm = -20.0 * std::log10(-c.real());
        if (std::abs(gm) < std::abs(mg.gain_margin_dB)) {
          mg.gain_margin_dB = gm;
          mg.gain_margin_w = w[f];
        }
      }
    }
    std::printf("%-8s loop: gain margin %6.2f dB at %.3f rad/s, phase margin %5.1f deg at %.3f rad/s\n",
                kLoopNames[i], mg.gain_margin_dB, mg.gain_margin_w, mg.phase_margin_deg, mg.crossover_w);
  }
  return out;
}

TEST(BaselineLinear, EveryLoopBrokenAtItsActuatorHasClassicalMargins) {
  const std::vector<Margins> m = loop_margins();
  for (int i = 0; i < kNumLoops; ++i) {
    EXPECT_GE(std::abs(m[i].gain_margin_dB), 6.0) << kLoopNames[i];
    EXPECT_GE(m[i].phase_margin_deg, 45.0) << kLoopNames[i];
  }
}

// The linear closed loop in time: x+ = Phi x + Gamma u(y), the autopilot's real code in the loop.
struct LinearFlight {
  Eigen::VectorXd x;
  control::BaselineAutopilot ap;
  LinearFlight() : x(Eigen::VectorXd::Zero(plant().Phi.rows())), ap(gains(), group_commands(plant().trim.u)) {}
  aircraft::Outputs outputs() const {
    aircraft::Outputs y = plant().y0;
    const Eigen::VectorXd dy = plant().C * x;
    for (std::size_t j = 0; j < aircraft::kNumOutputs; ++j) y.values[j] += dy(static_cast<Eigen::Index>(j));
    return y;
  }
  void step(const control::BaselineInputs& in) {
    const aircraft::Commands zero{};
    const aircraft::Commands du = spread_commands(zero, ap.step(in, kDt));
    x = plant().Phi * x + plant().Gamma * Eigen::Map<const Eigen::VectorXd>(du.values.data(), aircraft::kNumControls);
  }
};

TEST(BaselineLinear, ClosedLoopReturnsToTrimAfterADisturbance) {
  LinearFlight lf;
  // a jolt in every rigid-body velocity and rate
  for (Eigen::Index s = 0; s < 6; ++s) lf.x(s) = (s < 3 ? 2.0 : 2.0 * kDeg);
  // everything but the ground position (north, east: unobservable integrators)
  auto off_trim = [&] {
    Eigen::VectorXd rest(lf.x.size() - 2);
    rest << lf.x.head(9), lf.x.tail(lf.x.size() - 11);
    return rest.norm();
  };
  double peak = 0, at_300 = 0;
  for (int k = 1; k <= 6000; ++k) {
    lf.step(baseline_inputs(lf.outputs(), trim_setpoints()));
    peak = std::max(peak, off_trim());
    if (k == 3000) at_300 = off_trim();
  }
  const double at_600 = off_trim();
  std::printf("disturbance: peak %.3f, %.2e at 300 s, %.2e at 600 s: slowest time constant %.0f s\n", peak,
              at_300, at_600, 300.0 / std::log(at_300 / at_600));
  EXPECT_LT(at_600, 1e-4 * peak);
  EXPECT_LT(at_600, 0.1 * at_300);  // still decaying, at least tenfold per 300 s
}

}  // namespace
}  // namespace b747::app
