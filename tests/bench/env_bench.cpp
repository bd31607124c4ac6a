// Cost per 100 Hz tick of the environment: Dryden turbulence (6 channels, sigma and L
// re-evaluated from h and V), the steady wind in body axes, and the Table 2 sensor model.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include "aircraft/dryden.h"
#include "aircraft/sensors.h"
#include "aircraft/wind.h"

namespace {

using namespace b747::aircraft;

constexpr double kWingspan = 59.643;
constexpr double kDt = 0.01;

// Slowly varying flight condition, so the scale lookups are not constant-folded.
double altitude(long k) { return 980.0 + 1e-3 * static_cast<double>(k % 100000); }

void BM_Turbulence(benchmark::State& state) {
  DrydenTurbulence turb(TurbulenceParams{TurbulenceIntensity::moderate}, kWingspan, kDt, 1);
  long k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(turb.step(92.6, altitude(k++)));
}
BENCHMARK(BM_Turbulence);

void BM_TurbulenceLowAltitude(benchmark::State& state) {  // the pow() fits below 1000 ft
  DrydenTurbulence turb(TurbulenceParams{TurbulenceIntensity::moderate}, kWingspan, kDt, 1);
  long k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(turb.step(92.6, altitude(k++) - 900.0));
}
BENCHMARK(BM_TurbulenceLowAltitude);

void BM_Sensors(benchmark::State& state) {
  SensorModel sensors(SensorParams{true, 1.0}, 1);
  Outputs y;
  y[Output::V_tas] = 92.6;
  long k = 0;
  for (auto _ : state) {
    y[Output::psi] = 1e-3 * static_cast<double>(k++ % 6000) - 3.0;
    benchmark::DoNotOptimize(sensors.measure(y));
  }
}
BENCHMARK(BM_Sensors);

// What the app does every tick: sensors, turbulence plus wind into one Gust.
void BM_EnvironmentTick(benchmark::State& state) {
  DrydenTurbulence turb(TurbulenceParams{TurbulenceIntensity::moderate}, kWingspan, kDt, 1);
  WindParams wp;
  wp.speed_mps = 10;
  wp.from_deg = 270;
  const SteadyWind wind(wp);
  SensorModel sensors(SensorParams{true, 1.0}, 1);
  const Eigen::Quaterniond q_b_to_n(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()));
  Outputs y;
  y[Output::V_tas] = 92.6;
  long k = 0;
  for (auto _ : state) {
    const double h = altitude(k++);
    y[Output::h] = h;
    benchmark::DoNotOptimize(sensors.measure(y));
    Gust g = turb.step(92.6, h);
    g.velocity_b_mps += wind.velocity_b_mps(q_b_to_n, h);
    benchmark::DoNotOptimize(g);
  }
}
BENCHMARK(BM_EnvironmentTick);

}  // namespace

BENCHMARK_MAIN();
