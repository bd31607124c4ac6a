// Statistics of the generated turbulence against the analytic MIL-F-8785C Dryden model:
// standard deviations, autocorrelations and Welch spectra over long runs, and seeding.
#include "aircraft/dryden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>
#include <unsupported/Eigen/FFT>
#include <vector>

namespace b747::aircraft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt = 0.01;
constexpr double kWingspan = 59.643;
constexpr double kV = 92.6;

// Raw moments about the known zero mean, lagged products, and a Welch PSD (Hann, 50 %
// overlap), accumulated sample by sample so long runs need no storage.
class ChannelStats {
 public:
  ChannelStats(const std::vector<int>& lags, int segment)
      : lags_(lags.begin(), lags.end()), lag_sums_(lags_.size(), 0.0), history_(max_lag() + 1, 0.0),
        segment_(segment), window_(segment), psd_(segment / 2 + 1, 0.0) {
    for (int n = 0; n < segment; ++n) window_[n] = 0.5 * (1 - std::cos(2 * kPi * n / segment));
    buffer_.reserve(segment);
  }
  void add(double x) {
    sum_sq_ += x * x;
    for (std::size_t j = 0; j < lags_.size(); ++j) {
      if (n_ >= lags_[j]) lag_sums_[j] += x * history_[(n_ - lags_[j]) % history_.size()];
    }
    history_[n_ % history_.size()] = x;
    ++n_;
    ++count_;
    if (segment_ > 0) {
      buffer_.push_back(x);
      if (static_cast<int>(buffer_.size()) == segment_) {
        add_segment();
        buffer_.erase(buffer_.begin(), buffer_.begin() + segment_ / 2);
      }
    }
  }
  double sigma() const { return std::sqrt(sum_sq_ / count_); }
  double rho(std::size_t j) const {
    return lag_sums_[j] / (count_ - static_cast<double>(lags_[j])) / (sum_sq_ / count_);
  }
  // One-sided PSD per Hz at bin k (frequency k / (segment dt)).
  double psd(int k) const { return psd_[k] / segments_; }
  int segment() const { return segment_; }

 private:
  std::size_t max_lag() const {
    std::size_t m = 0;
    for (std::size_t l : lags_) m = std::max(m, l);
    return m;
  }
  void add_segment() {
    std::vector<double> xw(segment_);
    double w2 = 0;
    for (int n = 0; n < segment_; ++n) {
      xw[n] = buffer_[n] * window_[n];
      w2 += window_[n] * window_[n];
    }
    std::vector<std::complex<double>> X;
    fft_.fwd(X, xw);
    for (int k = 0; k <= segment_ / 2; ++k) {
      const double one_sided = (k == 0 || k == segment_ / 2) ? 1.0 : 2.0;
      psd_[k] += one_sided * std::norm(X[k]) * kDt / w2;
    }
    ++segments_;
  }
  std::vector<std::size_t> lags_;
  std::vector<double> lag_sums_, history_;
  std::size_t n_ = 0;
  double count_ = 0;  // n_ as a double
  double sum_sq_ = 0;
  int segment_;
  std::vector<double> window_, buffer_, psd_;
  int segments_ = 0;
  Eigen::FFT<double> fft_;
};

// Two-sided spectra in omega (variance = (1/2pi) integral S d omega) of the continuous filters.
double S_u(double w, double sigma, double tau) {
  return sigma * sigma * 2 * tau / (1 + tau * tau * w * w);
}
double S_vw(double w, double sigma, double tau) {
  const double x2 = tau * tau * w * w;
  return sigma * sigma * tau * (1 + 3 * x2) / ((1 + x2) * (1 + x2));
}
// |(s/V) / (1 + tau_rate s)|^2 applied to S_vw: q_g from w_g, r_g from v_g.
double S_rate(double w, double sigma, double tau, double tau_rate) {
  return w * w / (kV * kV) / (1 + tau_rate * tau_rate * w * w) * S_vw(w, sigma, tau);
}
// Variance (1/pi) int_0^inf S d omega by the midpoint rule on omega = tan(theta)/tau_ref.
double variance(const std::function<double(double)>& S, double tau_ref) {
  const int n = 20000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double th = (k + 0.5) * (kPi / 2) / n;
    const double t = std::tan(th);
    sum += S(t / tau_ref) * (1 + t * t) / tau_ref * (kPi / 2) / n;
  }
  return sum / kPi;
}
// One-sided per-Hz PSD of the 100 Hz samples of a process with spectrum S: aliased sum.
double sampled_psd(const std::function<double(double)>& S, double f_hz) {
  const double fs = 1 / kDt;
  double sum = 0;
  for (int k = -2000; k <= 2000; ++k) sum += S(2 * kPi * (f_hz + k * fs));
  return 2 * sum;
}

TurbulenceParams moderate() { return TurbulenceParams{TurbulenceIntensity::moderate}; }

TEST(DrydenTurbulence, StandardDeviationsAtThePaperCondition) {
  // 980 m, moderate: tau_u = tau_v = tau_w = 5.76 s; 10^4 tau_u of flight.
  DrydenTurbulence turb(moderate(), kWingspan, kDt, 42);
  std::array<ChannelStats, 6> st{ChannelStats({}, 0), ChannelStats({}, 0), ChannelStats({}, 0),
                                 ChannelStats({}, 0), ChannelStats({}, 0), ChannelStats({}, 0)};
  const long n = 5'760'000;
  for (long k = 0; k < n; ++k) {
    const Gust g = turb.step(kV, 980.0);
    for (int c = 0; c < 3; ++c) st[c].add(g.velocity_b_mps[c]);
    for (int c = 0; c < 3; ++c) st[3 + c].add(g.rates_b_radps[c]);
  }
  const DrydenScales s = turb.scales();
  const double tau = s.L_w_m / kV, tau_q = 4 * kWingspan / (kPi * kV),
               tau_r = 3 * kWingspan / (kPi * kV);
  const double sigma_q = std::sqrt(variance(
      [&](double w) { return S_rate(w, s.sigma_w_mps, tau, tau_q); }, tau_q));
  const double sigma_r = std::sqrt(variance(
      [&](double w) { return S_rate(w, s.sigma_v_mps, tau, tau_r); }, tau_r));
  const std::array<double, 6> expected = {s.sigma_u_mps, s.sigma_v_mps, s.sigma_w_mps,
                                          turb.sigma_p_radps(), sigma_q, sigma_r};
  const char* names[6] = {"u", "v", "w", "p", "q", "r"};
  for (int c = 0; c < 6; ++c) {
    std::printf("980 m moderate %s: sigma %.5g expected %.5g ratio %.4f\n", names[c],
                st[c].sigma(), expected[c], st[c].sigma() / expected[c]);
    EXPECT_NEAR(st[c].sigma() / expected[c], 1.0, 0.03) << names[c];
  }
}

// Low altitude (30 m): shorter time constants, so the correlation and the spectra are
// resolved well in a few hours of flight. tau_u = 1.64 s, tau_w = 0.32 s.
class LowAltitudeRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const DrydenScales s = dryden_scales(TurbulenceIntensity::moderate, kH);
    tau_u_ = s.L_u_m / kV;
    tau_w_ = s.L_w_m / kV;
    auto lags = [](double tau, std::vector<double> xi_over_L) {
      std::vector<int> out;
      for (double x : xi_over_L) out.push_back(static_cast<int>(std::lround(x * tau / kDt)));
      return out;
    };
    u_ = new ChannelStats(lags(tau_u_, {0.5, 1.0, 2.0}), kSegment);
    w_ = new ChannelStats(lags(tau_w_, {0.5, 1.0, 3.0}), kSegment);
    q_ = new ChannelStats({}, kSegment);
    DrydenTurbulence turb(moderate(), kWingspan, kDt, 7);
    for (long k = 0; k < kSteps; ++k) {
      const Gust g = turb.step(kV, kH);
      u_->add(g.velocity_b_mps[0]);
      w_->add(g.velocity_b_mps[2]);
      q_->add(g.rates_b_radps[1]);
    }
    scales_ = turb.scales();
  }
  static void TearDownTestSuite() {
    delete u_;
    delete w_;
    delete q_;
  }
  // Welch estimate over the sampled analytic PSD, averaged bin by bin in bands of >= 24 bins
  // from f_lo to 20 Hz (0.2 f_s). With ~490 half-overlapping Hann segments one bin's ratio has
  // a relative standard deviation of ~5 %, a band's ~1.3 %: tol = 0.05 is ~4 of those.
  static void expect_psd_matches(const ChannelStats& st, const std::function<double(double)>& S,
                                 double f_lo_hz, double tol, const char* name) {
    const double df = 1 / (kSegment * kDt);
    int k = static_cast<int>(std::ceil(f_lo_hz / df));
    const int k_end = static_cast<int>(20.0 / df);
    while (k < k_end) {
      const int k_next = std::min(k_end, std::max(k + 24, static_cast<int>(k * 1.5)));
      double ratio = 0;
      for (int j = k; j < k_next; ++j) ratio += st.psd(j) / sampled_psd(S, j * df);
      ratio /= k_next - k;
      std::printf("%s PSD %.3f-%.3f Hz: ratio %.4f\n", name, k * df, k_next * df, ratio);
      EXPECT_NEAR(ratio, 1.0, tol) << name << " band from " << k * df << " Hz";
      k = k_next;
    }
  }
  // Four standard errors of the sample autocorrelation at lag k of a sampled first-order
  // process with a = exp(-dt/tau) (Bartlett): var = ((1 + a^2)(1 - a^2k)/(1 - a^2) - 2k a^2k)/N.
  static double rho_tolerance(double tau, double lag_steps) {
    const double a2 = std::exp(-2 * kDt / tau), a2k = std::pow(a2, lag_steps);
    const double var = ((1 + a2) * (1 - a2k) / (1 - a2) - 2 * lag_steps * a2k) / kSteps;
    return 4 * std::sqrt(var);
  }
  static constexpr double kH = 30.0;
  static constexpr long kSteps = 4'000'000;  // 11.1 h
  static constexpr int kSegment = 1 << 14;   // 164 s, 0.0061 Hz bins
  static inline ChannelStats *u_ = nullptr, *w_ = nullptr, *q_ = nullptr;
  static inline double tau_u_ = 0, tau_w_ = 0;
  static inline DrydenScales scales_;
};

TEST_F(LowAltitudeRun, StandardDeviations) {
  EXPECT_NEAR(u_->sigma() / scales_.sigma_u_mps, 1.0, 0.03);
  EXPECT_NEAR(w_->sigma() / scales_.sigma_w_mps, 1.0, 0.03);
  const double tau_q = 4 * kWingspan / (kPi * kV);
  const double sigma_q = std::sqrt(variance(
      [&](double w) { return S_rate(w, scales_.sigma_w_mps, tau_w_, tau_q); }, tau_w_));
  std::printf("30 m: u %.4f w %.4f q %.4f (ratios)\n", u_->sigma() / scales_.sigma_u_mps,
              w_->sigma() / scales_.sigma_w_mps, q_->sigma() / sigma_q);
  EXPECT_NEAR(q_->sigma() / sigma_q, 1.0, 0.03);
}

TEST_F(LowAltitudeRun, LongitudinalAutocorrelationIsExponential) {
  const std::vector<double> xi_over_L = {0.5, 1.0, 2.0};
  for (std::size_t j = 0; j < xi_over_L.size(); ++j) {
    const double lag_steps = std::round(xi_over_L[j] * tau_u_ / kDt);
    const double expected = std::exp(-lag_steps * kDt / tau_u_);  // exp(-V lag / L_u)
    const double tol = rho_tolerance(tau_u_, lag_steps);
    std::printf("u rho(%.2f s) = %.4f expected %.4f tol %.4f\n", lag_steps * kDt, u_->rho(j),
                expected, tol);
    EXPECT_NEAR(u_->rho(j), expected, tol);
  }
}

TEST_F(LowAltitudeRun, VerticalAutocorrelationHasTheDrydenTransverseForm) {
  const std::vector<double> xi_over_L = {0.5, 1.0, 3.0};
  for (std::size_t j = 0; j < xi_over_L.size(); ++j) {
    const double x = std::round(xi_over_L[j] * tau_w_ / kDt) * kDt / tau_w_;  // xi / L_w
    const double expected = (1 - x / 2) * std::exp(-x);
    // The first-order bound at tau_w / 2 (the integral scale of the transverse form) is
    // larger than this process's error, so it serves as a conservative tolerance.
    const double tol = rho_tolerance(tau_w_, x * tau_w_ / kDt);
    std::printf("w rho(xi/L=%.3f) = %.4f expected %.4f tol %.4f\n", x, w_->rho(j), expected, tol);
    EXPECT_NEAR(w_->rho(j), expected, tol);
  }
}

TEST_F(LowAltitudeRun, WelchSpectraMatchTheAnalyticSpectra) {
  const double su = scales_.sigma_u_mps, sw = scales_.sigma_w_mps;
  const double tu = tau_u_, tw = tau_w_, tq = 4 * kWingspan / (kPi * kV);
  expect_psd_matches(*u_, [&](double w) { return S_u(w, su, tu); }, 0.5 / (2 * kPi * tu), 0.05,
                     "u");
  expect_psd_matches(*w_, [&](double w) { return S_vw(w, sw, tw); }, 0.5 / (2 * kPi * tw), 0.05,
                     "w");
  expect_psd_matches(*q_, [&](double w) { return S_rate(w, sw, tw, tq); }, 0.5 / (2 * kPi * tq),
                     0.05, "q");
}

TEST(DrydenTurbulence, SameSeedIsBitIdenticalAndResetReplays) {
  DrydenTurbulence a(moderate(), kWingspan, kDt, 123), b(moderate(), kWingspan, kDt, 123);
  std::vector<Gust> first;
  for (int k = 0; k < 2000; ++k) {
    const double V = 80 + 0.01 * k, h = 200 + 0.5 * k;  // sweeps through 1000-2000 ft
    const Gust ga = a.step(V, h), gb = b.step(V, h);
    ASSERT_EQ(ga.velocity_b_mps, gb.velocity_b_mps);
    ASSERT_EQ(ga.rates_b_radps, gb.rates_b_radps);
    first.push_back(ga);
  }
  a.reset();
  for (int k = 0; k < 2000; ++k) {
    const Gust g = a.step(80 + 0.01 * k, 200 + 0.5 * k);
    ASSERT_EQ(g.velocity_b_mps, first[k].velocity_b_mps);
    ASSERT_EQ(g.rates_b_radps, first[k].rates_b_radps);
  }
}

TEST(DrydenTurbulence, DifferentSeedsGiveUncorrelatedSequences) {
  DrydenTurbulence a(moderate(), kWingspan, kDt, 1), b(moderate(), kWingspan, kDt, 2);
  // w at 30 m: tau 0.32 s, so 200 000 steps hold ~6000 correlation times.
  double sab = 0, saa = 0, sbb = 0;
  for (int k = 0; k < 200'000; ++k) {
    const double wa = a.step(kV, 30.0).velocity_b_mps[2], wb = b.step(kV, 30.0).velocity_b_mps[2];
    sab += wa * wb;
    saa += wa * wa;
    sbb += wb * wb;
  }
  EXPECT_GT(saa, 0.0);
  EXPECT_NE(saa, sbb);
  EXPECT_LT(std::abs(sab / std::sqrt(saa * sbb)), 0.05);  // ~4 standard errors
}

TEST(DrydenTurbulence, OffGivesExactlyZeroAndScalesFollowAltitude) {
  DrydenTurbulence off(TurbulenceParams{TurbulenceIntensity::off}, kWingspan, kDt, 5);
  for (int k = 0; k < 100; ++k) {
    const Gust g = off.step(kV, 980.0);
    EXPECT_EQ(g.velocity_b_mps, Eigen::Vector3d::Zero());
    EXPECT_EQ(g.rates_b_radps, Eigen::Vector3d::Zero());
  }
  DrydenTurbulence on(moderate(), kWingspan, kDt, 5);
  on.step(kV, 980.0);
  EXPECT_DOUBLE_EQ(on.scales().L_u_m, 533.4);
  on.step(kV, 100.0);
  EXPECT_DOUBLE_EQ(on.scales().L_w_m, 100.0);
  EXPECT_DOUBLE_EQ(on.scales().sigma_w_mps,
                   dryden_scales(TurbulenceIntensity::moderate, 100.0).sigma_w_mps);
}

}  // namespace
}  // namespace b747::aircraft
