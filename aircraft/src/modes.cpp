#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "aircraft/linearize.h"

namespace b747::aircraft {
namespace {

// Block [u v w p q r phi theta] of the linearisation state.
constexpr Eigen::Index kBlock = 8;
constexpr bool kLateral[kBlock] = {false, true, false, true, false, true, true, false};
constexpr double kComplexTol = 1e-9;

}  // namespace

const char* mode_name(ModeKind k) {
  switch (k) {
    case ModeKind::short_period: return "short period";
    case ModeKind::phugoid: return "phugoid";
    case ModeKind::dutch_roll: return "Dutch roll";
    case ModeKind::roll: return "roll";
    case ModeKind::spiral: return "spiral";
    case ModeKind::other: return "other";
  }
  return "other";
}

std::vector<Mode> rigid_body_modes(const LinearModel& lin) {
  const Eigen::MatrixXd A = lin.A.topLeftCorner(kBlock, kBlock);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A);
  const Eigen::VectorXcd lambda = es.eigenvalues();
  const Eigen::MatrixXcd vectors = es.eigenvectors();
  // Velocities divided by V make them comparable with angles and rates in the eigenvectors.
  const double V = std::max(lin.V_tas_mps, 1.0);

  std::vector<Mode> modes;
  for (Eigen::Index i = 0; i < kBlock; ++i) {
    const std::complex<double> l = lambda(i);
    if (l.imag() < -kComplexTol) continue;  // one of each conjugate pair
    double lat = 0.0, all = 0.0;
    for (Eigen::Index k = 0; k < kBlock; ++k) {
      const double s = k < 3 ? 1.0 / V : 1.0;
      const double e = std::norm(vectors(k, i) * s);
      all += e;
      if (kLateral[k]) lat += e;
    }
    Mode md;
    md.eigenvalue = l;
    md.wn_radps = std::abs(l);
    md.zeta = md.wn_radps > 0 ? -l.real() / md.wn_radps : 0.0;
    md.time_constant_s = std::fabs(l.imag()) <= kComplexTol && l.real() != 0.0 ? -1.0 / l.real() : 0.0;
    md.lateral_fraction = all > 0 ? lat / all : 0.0;
    modes.push_back(md);
  }

  const auto complex_root = [](const Mode& m) { return std::fabs(m.eigenvalue.imag()) > kComplexTol; };
  const auto is_lat = [](const Mode& m) { return m.lateral_fraction > 0.5; };
  std::vector<Mode*> lon_osc, lat_osc, lat_real;
  for (Mode& m : modes) {
    if (complex_root(m)) (is_lat(m) ? lat_osc : lon_osc).push_back(&m);
    else if (is_lat(m)) lat_real.push_back(&m);
  }
  const auto by_wn = [](const Mode* a, const Mode* b) { return a->wn_radps < b->wn_radps; };
  std::sort(lon_osc.begin(), lon_osc.end(), by_wn);
  std::sort(lat_osc.begin(), lat_osc.end(), by_wn);
  std::sort(lat_real.begin(), lat_real.end(), by_wn);
  if (lon_osc.size() == 2) {
    lon_osc[0]->kind = ModeKind::phugoid;
    lon_osc[1]->kind = ModeKind::short_period;
  }
  if (lat_osc.size() == 1) lat_osc[0]->kind = ModeKind::dutch_roll;
  if (lat_real.size() == 2) {
    lat_real[0]->kind = ModeKind::spiral;
    lat_real[1]->kind = ModeKind::roll;
  }
  return modes;
}

}  // namespace b747::aircraft
