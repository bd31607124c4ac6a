// MIL-F-8785C scale lengths and intensities against values computed here from the published
// fits and table (ft, ft/s), and against reference figures in b747-data.md / ftc-anchors.md.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aircraft/dryden_scales.h"

namespace b747::aircraft {
namespace {

constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;

TEST(DrydenScales, PaperAltitude980mMatchesFig7Interpolation) {
  const double h_ft = 980.0 / kFt;  // 3215.2 ft, between the 1750 and 3750 ft breakpoints
  const double f = (h_ft - 1750.0) / 2000.0;
  struct Case { TurbulenceIntensity i; double s1750, s3750, reference_mps; };
  for (const Case c : {Case{TurbulenceIntensity::light, 6.9, 7.4, 2.22},
                       Case{TurbulenceIntensity::moderate, 9.6, 10.6, 3.15},
                       Case{TurbulenceIntensity::severe, 17.6, 23.0, 6.57}}) {
    const DrydenScales s = dryden_scales(c.i, 980.0);
    const double expected = (c.s1750 + f * (c.s3750 - c.s1750)) * kFt;
    EXPECT_NEAR(s.L_u_m, 533.4, 1e-9);
    EXPECT_NEAR(s.L_v_m, 533.4, 1e-9);
    EXPECT_NEAR(s.L_w_m, 533.4, 1e-9);
    EXPECT_NEAR(s.sigma_u_mps, expected, 1e-12);
    EXPECT_EQ(s.sigma_v_mps, s.sigma_u_mps);
    EXPECT_EQ(s.sigma_w_mps, s.sigma_u_mps);
    EXPECT_NEAR(s.sigma_u_mps, c.reference_mps, 0.006);  // the reference notes' rounded figures
  }
}

TEST(DrydenScales, LowAltitude100mMatchesFits) {
  const double h_ft = 100.0 / kFt;
  const double k = 0.177 + 0.000823 * h_ft;
  struct Case { TurbulenceIntensity i; double w20_kt, ref_sigma_u, ref_sigma_w; };
  for (const Case c : {Case{TurbulenceIntensity::light, 15, 1.07, 0.77},
                       Case{TurbulenceIntensity::moderate, 30, 2.13, 1.54},
                       Case{TurbulenceIntensity::severe, 45, 3.19, 2.32}}) {
    const DrydenScales s = dryden_scales(c.i, 100.0);
    EXPECT_NEAR(s.L_w_m, 100.0, 1e-9);
    EXPECT_NEAR(s.L_u_m, h_ft / std::pow(k, 1.2) * kFt, 1e-9);
    EXPECT_NEAR(s.L_u_m, 262.8, 0.05);
    EXPECT_EQ(s.L_v_m, s.L_u_m);
    EXPECT_NEAR(s.sigma_w_mps, 0.1 * c.w20_kt * kKt, 1e-12);
    EXPECT_NEAR(s.sigma_u_mps, s.sigma_w_mps / std::pow(k, 0.4), 1e-12);
    EXPECT_EQ(s.sigma_v_mps, s.sigma_u_mps);
    EXPECT_NEAR(s.sigma_u_mps, c.ref_sigma_u, 0.006);
    EXPECT_NEAR(s.sigma_w_mps, c.ref_sigma_w, 0.006);
  }
}

TEST(DrydenScales, TransitionIsLinearAndContinuousBetween1000And2000ft) {
  for (auto i : {TurbulenceIntensity::light, TurbulenceIntensity::moderate,
                 TurbulenceIntensity::severe}) {
    const DrydenScales lo = dryden_scales(i, 1000.0 * kFt);
    const DrydenScales hi = dryden_scales(i, 2000.0 * kFt);
    const DrydenScales mid = dryden_scales(i, 1500.0 * kFt);
    const DrydenScales just_above_lo = dryden_scales(i, 1000.0 * kFt + 1e-6);
    const DrydenScales just_below_hi = dryden_scales(i, 2000.0 * kFt - 1e-6);
    // At 1000 ft the low-altitude fits meet: L_u = L_w = 1000 ft, sigma_u = sigma_w.
    EXPECT_NEAR(lo.L_u_m, 1000.0 * kFt, 1e-9);
    EXPECT_NEAR(lo.L_w_m, 1000.0 * kFt, 1e-9);
    EXPECT_NEAR(lo.sigma_u_mps, lo.sigma_w_mps, 1e-12);
    EXPECT_NEAR(hi.L_u_m, 1750.0 * kFt, 1e-9);
    EXPECT_NEAR(mid.L_w_m, 1375.0 * kFt, 1e-9);  // 1000 + 0.75 (h - 1000)
    EXPECT_NEAR(mid.sigma_w_mps, 0.5 * (lo.sigma_w_mps + hi.sigma_w_mps), 1e-12);
    EXPECT_NEAR(just_above_lo.sigma_u_mps, lo.sigma_u_mps, 1e-7);  // slope 0.01 / m
    EXPECT_NEAR(just_above_lo.L_u_m, lo.L_u_m, 1e-6);
    EXPECT_NEAR(just_below_hi.sigma_u_mps, hi.sigma_u_mps, 1e-7);
    EXPECT_NEAR(just_below_hi.L_v_m, hi.L_v_m, 1e-6);
  }
  // 2000 ft light: Fig. 7 between 1750 ft (6.9) and 3750 ft (7.4 ft/s).
  EXPECT_NEAR(dryden_scales(TurbulenceIntensity::light, 2000.0 * kFt).sigma_u_mps,
              (6.9 + 0.125 * 0.5) * kFt, 1e-12);
}

TEST(DrydenScales, ClampsAndOff) {
  const DrydenScales ground = dryden_scales(TurbulenceIntensity::moderate, 0.0);
  EXPECT_NEAR(ground.L_w_m, 10.0 * kFt, 1e-12);
  const DrydenScales top = dryden_scales(TurbulenceIntensity::severe, 40000.0);
  EXPECT_NEAR(top.sigma_u_mps, 5.1 * kFt, 1e-12);
  EXPECT_EQ(dryden_scales(TurbulenceIntensity::light, 15000.0).sigma_w_mps, 0.0);  // > 45000 ft
  const DrydenScales off = dryden_scales(TurbulenceIntensity::off, 980.0);
  EXPECT_EQ(off.sigma_u_mps, 0.0);
  EXPECT_EQ(off.L_u_m, 0.0);
}

// sigma_p against a quadrature of Phi_p(Omega) over Omega in [0, inf).
TEST(DrydenScales, RollGustSigmaIntegratesItsSpectrum) {
  constexpr double pi = std::numbers::pi;
  const double b = 59.643;
  for (const double L_w : {30.0, 100.0, 533.4}) {
    const double sigma_w = 1.7;
    const double c = sigma_w * sigma_w / L_w * 0.8 * std::cbrt(pi * L_w / (4 * b));
    // Omega = tan(theta) pi / (4 b): integrand becomes c pi / (4 b) d theta, integrated with
    // the midpoint rule (the transformed integrand is constant: a sharp check of the algebra).
    const int n = 1000;
    double sum = 0;
    for (int k = 0; k < n; ++k) {
      const double theta = (k + 0.5) * (pi / 2) / n;
      const double Omega = std::tan(theta) * pi / (4 * b);
      const double dOmega = (1 + std::tan(theta) * std::tan(theta)) * pi / (4 * b) * (pi / 2) / n;
      sum += c / (1 + std::pow(4 * b * Omega / pi, 2)) * dOmega;
    }
    EXPECT_NEAR(dryden_sigma_p_radps(sigma_w, L_w, b), std::sqrt(sum), 1e-9);
  }
}

}  // namespace
}  // namespace b747::aircraft
