// FlightGear's native-fdm protocol, version 24 (the FGNetFDM struct of JSBSim's net_fdm.hxx):
// one 408-byte datagram per frame, every field in network (big-endian) byte order. FlightGear
// drops a datagram whose length or version differs, so both are fixed here. The encoder is a
// pure function of NativeFdmFrame, which holds the quantities in SI; unit conversions to the
// protocol's (knots, ft/s, ft/s^2) happen only in the encoder.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace b747::app::fgfs {

inline constexpr std::uint32_t kNativeFdmVersion = 24;
inline constexpr std::size_t kNativeFdmBytes = 408;
inline constexpr std::size_t kMaxEngines = 4, kMaxWheels = 3, kMaxTanks = 4;

// Byte offsets of the fields in the datagram (FGNetFDM v24 as laid out by GCC on x86-64).
namespace offset {
inline constexpr std::size_t version = 0, longitude = 8, latitude = 16, altitude = 24;
inline constexpr std::size_t agl = 32, phi = 36, theta = 40, psi = 44, alpha = 48, beta = 52;
inline constexpr std::size_t phidot = 56, thetadot = 60, psidot = 64, vcas = 68, climb_rate = 72;
inline constexpr std::size_t v_north = 76, v_east = 80, v_down = 84;
inline constexpr std::size_t v_body_u = 88, v_body_v = 92, v_body_w = 96;
inline constexpr std::size_t A_X_pilot = 100, A_Y_pilot = 104, A_Z_pilot = 108;
inline constexpr std::size_t stall_warning = 112, slip_deg = 116;
inline constexpr std::size_t num_engines = 120, eng_state = 124, rpm = 140, fuel_flow = 156;
inline constexpr std::size_t fuel_px = 172, egt = 188, cht = 204, mp_osi = 220, tit = 236;
inline constexpr std::size_t oil_temp = 252, oil_px = 268;
inline constexpr std::size_t num_tanks = 284, fuel_quantity = 288;
inline constexpr std::size_t num_wheels = 304, wow = 308, gear_pos = 320, gear_steer = 332;
inline constexpr std::size_t gear_compression = 344;
inline constexpr std::size_t cur_time = 356, warp = 360, visibility = 364;
inline constexpr std::size_t elevator = 368, elevator_trim_tab = 372, left_flap = 376;
inline constexpr std::size_t right_flap = 380, left_aileron = 384, right_aileron = 388;
inline constexpr std::size_t rudder = 392, nose_wheel = 396, speedbrake = 400, spoilers = 404;
}  // namespace offset

enum class EngineState : std::uint32_t { off = 0, cranking = 1, running = 2 };

// One frame in SI and radians. Surfaces are normalised (-1..1, 0..1 for flaps and spoilers).
struct NativeFdmFrame {
  double longitude_rad = 0, latitude_rad = 0, altitude_m = 0;  // geodetic, above sea level
  double agl_m = 0;
  double phi_rad = 0, theta_rad = 0, psi_rad = 0, alpha_rad = 0, beta_rad = 0;
  double phidot_radps = 0, thetadot_radps = 0, psidot_radps = 0;  // Euler-angle rates
  double vcas_mps = 0, climb_rate_mps = 0;
  std::array<double, 3> velocity_n_mps{};  // north, east, down
  std::array<double, 3> velocity_b_mps{};  // u, v, w (ground-relative, body axes)
  std::array<double, 3> accel_pilot_b_mps2{};  // specific force at the pilot, body axes
  double stall_warning = 0, slip_deg = 0;
  std::uint32_t num_engines = 0;
  std::array<EngineState, kMaxEngines> engine_state{};
  std::uint32_t num_wheels = 0;
  std::array<bool, kMaxWheels> weight_on_wheels{};
  std::array<double, kMaxWheels> gear_position{};  // 0 up .. 1 down
  std::uint32_t unix_time_s = 0;  // FlightGear's clock (time of day); 0 leaves it alone
  double visibility_m = 0;
  double elevator = 0, left_flap = 0, right_flap = 0, left_aileron = 0, right_aileron = 0;
  double rudder = 0, speedbrake = 0, spoilers = 0;
};

using NativeFdmPacket = std::array<std::uint8_t, kNativeFdmBytes>;

// Fields not in NativeFdmFrame (padding, rpm, temperatures, tanks, steering, ...) are zero.
NativeFdmPacket encode_native_fdm(const NativeFdmFrame& frame) noexcept;

}  // namespace b747::app::fgfs
