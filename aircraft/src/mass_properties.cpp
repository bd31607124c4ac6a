#include "aircraft/mass_properties.h"

#include <Eigen/LU>
#include <stdexcept>

namespace b747::aircraft {
namespace {

// Inertia of a point mass about an origin it sits at offset d from.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

MassProperties with_inverse(MassProperties mp) {
  mp.inverse_inertia_kgm2 = mp.inertia_kgm2.inverse();
  return mp;
}

}  // namespace

MassProperties mass_properties(const MassParams& p) {
  MassProperties mp;
  mp.mass_kg = p.mass_kg;
  mp.cg_b_m = Eigen::Vector3d(p.cg_b_m[0], p.cg_b_m[1], p.cg_b_m[2]);
  mp.inertia_kgm2 << p.Ixx_kgm2, 0.0, -p.Ixz_kgm2,  //
      0.0, p.Iyy_kgm2, 0.0,                           //
      -p.Ixz_kgm2, 0.0, p.Izz_kgm2;
  return with_inverse(mp);
}

MassProperties remove_point_mass(const MassProperties& body, double mass_kg,
                                 const Eigen::Vector3d& position_b_m) {
  const double m_left = body.mass_kg - mass_kg;
  if (!(m_left > 0.0)) throw std::invalid_argument("remove_point_mass: no mass would be left");
  MassProperties left;
  left.mass_kg = m_left;
  left.cg_b_m = (body.mass_kg * body.cg_b_m - mass_kg * position_b_m) / m_left;
  // Inertia of what remains about the old CG, then moved to the new CG.
  const Eigen::Matrix3d about_old_cg =
      body.inertia_kgm2 - point_inertia(mass_kg, position_b_m - body.cg_b_m);
  left.inertia_kgm2 = about_old_cg - point_inertia(m_left, left.cg_b_m - body.cg_b_m);
  return with_inverse(left);
}

}  // namespace b747::aircraft
