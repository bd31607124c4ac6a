// Steady wind: direction convention, body-axis rotation, MIL-F-8785C logarithmic profile.
#include "aircraft/wind.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace b747::aircraft {
namespace {

constexpr double kPi = std::numbers::pi;

WindParams wind(double speed, double from_deg, WindProfile p = WindProfile::constant) {
  WindParams w;
  w.speed_mps = speed;
  w.from_deg = from_deg;
  w.profile = p;
  return w;
}

Eigen::Quaterniond heading(double psi_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(psi_rad, Eigen::Vector3d::UnitZ()));
}

TEST(SteadyWind, BlowsAwayFromTheFromDirection) {
  EXPECT_LT((SteadyWind(wind(10, 0)).velocity_n_mps(500) - Eigen::Vector3d(-10, 0, 0)).norm(),
            1e-12);  // from the north: air moves south
  EXPECT_LT((SteadyWind(wind(10, 90)).velocity_n_mps(500) - Eigen::Vector3d(0, -10, 0)).norm(),
            1e-12);  // from the east: air moves west
  EXPECT_LT((SteadyWind(wind(10, 225)).velocity_n_mps(500) -
             Eigen::Vector3d(10 / std::sqrt(2), 10 / std::sqrt(2), 0)).norm(),
            1e-12);
}

TEST(SteadyWind, BodyAxesForSimpleAttitudes) {
  const SteadyWind north(wind(10, 0));
  // Heading north into a north wind: a pure headwind, air comes at the nose (-x).
  EXPECT_LT((north.velocity_b_mps(heading(0), 500) - Eigen::Vector3d(-10, 0, 0)).norm(), 1e-12);
  // Heading east: the north wind comes from the left and moves towards the right wing (+y).
  EXPECT_LT((north.velocity_b_mps(heading(kPi / 2), 500) - Eigen::Vector3d(0, 10, 0)).norm(),
            1e-12);
  // Pitched 90 deg nose up from heading north: x_b points up and z_b north, so air moving
  // south is along -z_b.
  const Eigen::Quaterniond up(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
  EXPECT_LT((north.velocity_b_mps(up, 500) - Eigen::Vector3d(0, 0, -10)).norm(), 1e-12);
}

TEST(SteadyWind, QuaternionAndMatrixAgreeForAGeneralAttitude) {
  const SteadyWind w(wind(12, 300));
  const Eigen::Quaterniond q = Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(-0.4, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d vq = w.velocity_b_mps(q, 100), vm = w.velocity_b_mps(q.toRotationMatrix(), 100);
  EXPECT_LT((vq - vm).norm(), 1e-12);
  EXPECT_NEAR(vq.norm(), 12.0, 1e-12);
  EXPECT_LT((q * vq - w.velocity_n_mps(100)).norm(), 1e-12);  // back to NED
}

TEST(SteadyWind, LogarithmicProfileFollowsMilF8785C) {
  WindParams p = wind(10, 0, WindProfile::logarithmic);  // 10 m/s at 20 ft, z0 = 0.15 ft
  const SteadyWind w(p);
  const double z0 = 0.15 * 0.3048;
  EXPECT_NEAR(w.velocity_n_mps(20 * 0.3048).norm(), 10.0, 1e-12);
  EXPECT_NEAR(w.velocity_n_mps(100).norm(), 10 * std::log(100 / z0) / std::log(20 * 0.3048 / z0),
              1e-12);
  // Clamped to its range, 3 ft .. 1000 ft.
  EXPECT_EQ(w.velocity_n_mps(0.1).norm(), w.velocity_n_mps(3 * 0.3048).norm());
  EXPECT_EQ(w.velocity_n_mps(980).norm(), w.velocity_n_mps(1000 * 0.3048).norm());
  EXPECT_EQ(SteadyWind(wind(10, 0)).velocity_n_mps(980).norm(), 10.0);
}

}  // namespace
}  // namespace b747::aircraft
