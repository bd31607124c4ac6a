#include "aircraft/mass_properties.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace b747::aircraft {
namespace {

MassProperties body() {
  MassParams p;
  p.mass_kg = 255841;
  p.Ixx_kgm2 = 1.9253e7;
  p.Iyy_kgm2 = 4.3793e7;
  p.Izz_kgm2 = 6.1554e7;
  p.Ixz_kgm2 = 1.1796e6;
  return mass_properties(p);
}

Eigen::Matrix3d point(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

TEST(MassProperties, TensorHasTheProductOfInertiaNegated) {
  const MassProperties b = body();
  EXPECT_EQ(b.inertia_kgm2(0, 2), -1.1796e6);
  EXPECT_EQ(b.inertia_kgm2(2, 0), -1.1796e6);
  EXPECT_LT((b.inertia_kgm2 * b.inverse_inertia_kgm2 - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

// Putting the removed mass back (parallel-axis theorem, from first principles) gives the body.
TEST(MassProperties, RemovedEngineAndRemainderReassembleTheBody) {
  const MassProperties b = body();
  const Eigen::Vector3d r(8.41, 12.07, 2.684);
  const double m = 5000;
  const MassProperties left = remove_point_mass(b, m, r);
  EXPECT_NEAR(left.mass_kg + m, b.mass_kg, 1e-9);
  EXPECT_LT(((left.mass_kg * left.cg_b_m + m * r) / b.mass_kg - b.cg_b_m).norm(), 1e-12);
  const Eigen::Matrix3d about_original =
      left.inertia_kgm2 + point(left.mass_kg, left.cg_b_m - b.cg_b_m) + point(m, r - b.cg_b_m);
  EXPECT_LT((about_original - b.inertia_kgm2).norm() / b.inertia_kgm2.norm(), 1e-12);
  EXPECT_LT(left.inertia_kgm2(2, 2), b.inertia_kgm2(2, 2));  // lighter about the yaw axis
  EXPECT_LT((left.inertia_kgm2 * left.inverse_inertia_kgm2 - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(MassProperties, RemovingEverythingThrows) {
  EXPECT_THROW(remove_point_mass(body(), 255841, Eigen::Vector3d::Zero()), std::invalid_argument);
}

}  // namespace
}  // namespace b747::aircraft
