#include <bit>

#include "app/fgfs.h"

namespace b747::app::fgfs {
namespace {

constexpr double kFoot_m = 0.3048;
constexpr double kKnot_mps = 1852.0 / 3600.0;

// Writes big-endian whatever the host order is: shifts work on values, not on memory.
class BigEndianWriter {
 public:
  explicit BigEndianWriter(NativeFdmPacket& packet) : packet_(packet) {}

  void u32(std::size_t at, std::uint32_t v) {
    for (std::size_t i = 0; i < 4; ++i) packet_[at + i] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
  }
  void i32(std::size_t at, std::int32_t v) { u32(at, static_cast<std::uint32_t>(v)); }
  void f32(std::size_t at, double v) { u32(at, std::bit_cast<std::uint32_t>(static_cast<float>(v))); }
  void f64(std::size_t at, double v) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    for (std::size_t i = 0; i < 8; ++i) packet_[at + i] = static_cast<std::uint8_t>(bits >> (56 - 8 * i));
  }

 private:
  NativeFdmPacket& packet_;
};

}  // namespace

NativeFdmPacket encode_native_fdm(const NativeFdmFrame& f) noexcept {
  NativeFdmPacket packet{};
  BigEndianWriter w(packet);
  w.u32(offset::version, kNativeFdmVersion);
  w.f64(offset::longitude, f.longitude_rad);
  w.f64(offset::latitude, f.latitude_rad);
  w.f64(offset::altitude, f.altitude_m);
  w.f32(offset::agl, f.agl_m);
  w.f32(offset::phi, f.phi_rad);
  w.f32(offset::theta, f.theta_rad);
  w.f32(offset::psi, f.psi_rad);
  w.f32(offset::alpha, f.alpha_rad);
  w.f32(offset::beta, f.beta_rad);
  w.f32(offset::phidot, f.phidot_radps);
  w.f32(offset::thetadot, f.thetadot_radps);
  w.f32(offset::psidot, f.psidot_radps);
  w.f32(offset::vcas, f.vcas_mps / kKnot_mps);
  w.f32(offset::climb_rate, f.climb_rate_mps / kFoot_m);
  w.f32(offset::v_north, f.velocity_n_mps[0] / kFoot_m);
  w.f32(offset::v_east, f.velocity_n_mps[1] / kFoot_m);
  w.f32(offset::v_down, f.velocity_n_mps[2] / kFoot_m);
  w.f32(offset::v_body_u, f.velocity_b_mps[0] / kFoot_m);
  w.f32(offset::v_body_v, f.velocity_b_mps[1] / kFoot_m);
  w.f32(offset::v_body_w, f.velocity_b_mps[2] / kFoot_m);
  w.f32(offset::A_X_pilot, f.accel_pilot_b_mps2[0] / kFoot_m);
  w.f32(offset::A_Y_pilot, f.accel_pilot_b_mps2[1] / kFoot_m);
  w.f32(offset::A_Z_pilot, f.accel_pilot_b_mps2[2] / kFoot_m);
  w.f32(offset::stall_warning, f.stall_warning);
  w.f32(offset::slip_deg, f.slip_deg);
  w.u32(offset::num_engines, f.num_engines);
  for (std::size_t e = 0; e < kMaxEngines; ++e)
    w.u32(offset::eng_state + 4 * e, static_cast<std::uint32_t>(f.engine_state[e]));
  w.u32(offset::num_wheels, f.num_wheels);
  for (std::size_t g = 0; g < kMaxWheels; ++g) {
    w.u32(offset::wow + 4 * g, f.weight_on_wheels[g] ? 1U : 0U);
    w.f32(offset::gear_pos + 4 * g, f.gear_position[g]);
  }
  w.u32(offset::cur_time, f.unix_time_s);
  w.i32(offset::warp, 0);
  w.f32(offset::visibility, f.visibility_m);
  w.f32(offset::elevator, f.elevator);
  w.f32(offset::left_flap, f.left_flap);
  w.f32(offset::right_flap, f.right_flap);
  w.f32(offset::left_aileron, f.left_aileron);
  w.f32(offset::right_aileron, f.right_aileron);
  w.f32(offset::rudder, f.rudder);
  w.f32(offset::speedbrake, f.speedbrake);
  w.f32(offset::spoilers, f.spoilers);
  return packet;
}

}  // namespace b747::app::fgfs
