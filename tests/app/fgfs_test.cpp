// The FlightGear live stream: the native-fdm v24 datagram decoded independently (byte by byte,
// big-endian) against FGNetFDM's published offsets and units, a real UDP round trip on the
// loopback, the flat-Earth geodesy against the standard series for degree lengths, Euler rates
// against differenced quaternion kinematics, and the real-time pacer's timing.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <sstream>
#include <thread>
#include <vector>

#include "aircraft/aircraft_params.h"
#include "aircraft/atmosphere.h"
#include "aircraft/model.h"
#include "aircraft/plant.h"
#include "aircraft/state.h"
#include "aircraft/trim.h"
#include "app/config_reader.h"
#include "app/fgfs.h"
#include "app/fgfs_live.h"
#include "app/fgfs_pacer.h"
#include "app/fgfs_udp.h"
#include "paper_condition.h"
#include "paper_model.h"

namespace b747::app::fgfs {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kFt = 0.3048;
constexpr double kKt = 1852.0 / 3600.0;

// Decoding written the other way round from the encoder: ntohl on memcpy'd words.
std::uint32_t u32_at(const std::uint8_t* p, std::size_t at) {
  std::uint32_t net;
  std::memcpy(&net, p + at, 4);
  return ntohl(net);
}
float f32_at(const std::uint8_t* p, std::size_t at) {
  const std::uint32_t host = u32_at(p, at);
  float f;
  std::memcpy(&f, &host, 4);
  return f;
}
double f64_at(const std::uint8_t* p, std::size_t at) {
  const std::uint64_t host = (std::uint64_t{u32_at(p, at)} << 32) | u32_at(p, at + 4);
  double d;
  std::memcpy(&d, &host, 8);
  return d;
}

NativeFdmFrame distinct_frame() {
  NativeFdmFrame f;
  f.longitude_rad = 0.0831458;
  f.latitude_rad = 0.9129517;
  f.altitude_m = 980.25;
  f.agl_m = 979.5;
  f.phi_rad = 0.11, f.theta_rad = -0.05, f.psi_rad = 3.1, f.alpha_rad = 0.07, f.beta_rad = -0.02;
  f.phidot_radps = 0.01, f.thetadot_radps = -0.02, f.psidot_radps = 0.03;
  f.vcas_mps = 100.0 * kKt;
  f.climb_rate_mps = -5.0 * kFt;
  f.velocity_n_mps = {10.0 * kFt, -20.0 * kFt, 5.0 * kFt};
  f.velocity_b_mps = {300.0 * kFt, 2.0 * kFt, 15.0 * kFt};
  f.accel_pilot_b_mps2 = {1.0 * kFt, -0.5 * kFt, -32.0 * kFt};
  f.stall_warning = 0.25, f.slip_deg = -1.5;
  f.num_engines = 4;
  f.engine_state = {EngineState::running, EngineState::off, EngineState::running, EngineState::cranking};
  f.num_wheels = 3;
  f.weight_on_wheels = {true, false, true};
  f.gear_position = {1.0, 0.5, 0.0};
  f.unix_time_s = 1214049600;
  f.visibility_m = 20000.0;
  f.elevator = -0.3, f.left_flap = 0.6, f.right_flap = 0.65, f.left_aileron = 0.2;
  f.right_aileron = -0.2, f.rudder = 0.4, f.speedbrake = 0.1, f.spoilers = 0.7;
  return f;
}

TEST(NativeFdmPacket, HasTheVersion24SizeAndHeaderBytes) {
  const NativeFdmPacket p = encode_native_fdm(distinct_frame());
  static_assert(sizeof(NativeFdmPacket) == 408);
  EXPECT_EQ(p.size(), 408u);
  // version 24 = 0x18 in network order, then 4 bytes of zero padding
  const std::vector<std::uint8_t> head(p.begin(), p.begin() + 8);
  EXPECT_EQ(head, (std::vector<std::uint8_t>{0, 0, 0, 0x18, 0, 0, 0, 0}));
  // a double goes out as one 64-bit big-endian word: 1.0 is 3F F0 00 .. 00
  NativeFdmFrame one;
  one.longitude_rad = 1.0;
  const NativeFdmPacket q = encode_native_fdm(one);
  EXPECT_EQ(q[8], 0x3F);
  EXPECT_EQ(q[9], 0xF0);
  for (std::size_t i = 10; i < 16; ++i) EXPECT_EQ(q[i], 0) << i;
  // a float as one 32-bit word: 1.0f at agl is 3F 80 00 00
  one.agl_m = 1.0;
  const NativeFdmPacket r = encode_native_fdm(one);
  EXPECT_EQ((std::vector<std::uint8_t>(r.begin() + 32, r.begin() + 36)),
            (std::vector<std::uint8_t>{0x3F, 0x80, 0, 0}));
}

TEST(NativeFdmPacket, OffsetsMatchTheReferenceLayout) {
  // FGNetFDM v24 measured with GCC on x86-64 (style-ecosystem B2)
  EXPECT_EQ(offset::longitude, 8u);
  EXPECT_EQ(offset::agl, 32u);
  EXPECT_EQ(offset::num_engines, 120u);
  EXPECT_EQ(offset::cur_time, 356u);
  EXPECT_EQ(offset::spoilers, 404u);
  EXPECT_EQ(offset::spoilers + 4, kNativeFdmBytes);
  // the arrays between: 4 engines x (1 + 9) words, 1 + 4 tank words, 1 + 4 x 3 gear words
  EXPECT_EQ(offset::num_tanks, offset::num_engines + 4 * (1 + 4 + 9 * 4));
  EXPECT_EQ(offset::num_wheels, offset::num_tanks + 4 * (1 + 4));
  EXPECT_EQ(offset::cur_time, offset::num_wheels + 4 * (1 + 3 * 4));
}

TEST(NativeFdmPacket, FieldsDecodeToTheFrameInProtocolUnits) {
  const NativeFdmFrame f = distinct_frame();
  const NativeFdmPacket packet = encode_native_fdm(f);
  const std::uint8_t* p = packet.data();
  EXPECT_EQ(u32_at(p, offset::version), 24u);
  EXPECT_EQ(f64_at(p, offset::longitude), f.longitude_rad);  // doubles are exact
  EXPECT_EQ(f64_at(p, offset::latitude), f.latitude_rad);
  EXPECT_EQ(f64_at(p, offset::altitude), f.altitude_m);
  EXPECT_FLOAT_EQ(f32_at(p, offset::agl), 979.5f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::phi), 0.11f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::theta), -0.05f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::psi), 3.1f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::alpha), 0.07f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::beta), -0.02f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::phidot), 0.01f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::thetadot), -0.02f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::psidot), 0.03f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::vcas), 100.0f);  // knots
  EXPECT_FLOAT_EQ(f32_at(p, offset::climb_rate), -5.0f);  // ft/s
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_north), 10.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_east), -20.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_down), 5.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_body_u), 300.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_body_v), 2.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::v_body_w), 15.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::A_X_pilot), 1.0f);  // ft/s^2
  EXPECT_FLOAT_EQ(f32_at(p, offset::A_Y_pilot), -0.5f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::A_Z_pilot), -32.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::stall_warning), 0.25f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::slip_deg), -1.5f);
  EXPECT_EQ(u32_at(p, offset::num_engines), 4u);
  EXPECT_EQ(u32_at(p, offset::eng_state + 0), 2u);
  EXPECT_EQ(u32_at(p, offset::eng_state + 4), 0u);
  EXPECT_EQ(u32_at(p, offset::eng_state + 12), 1u);
  EXPECT_EQ(u32_at(p, offset::num_tanks), 0u);
  EXPECT_EQ(u32_at(p, offset::num_wheels), 3u);
  EXPECT_EQ(u32_at(p, offset::wow + 0), 1u);
  EXPECT_EQ(u32_at(p, offset::wow + 4), 0u);
  EXPECT_FLOAT_EQ(f32_at(p, offset::gear_pos + 0), 1.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::gear_pos + 4), 0.5f);
  EXPECT_EQ(u32_at(p, offset::cur_time), 1214049600u);
  EXPECT_EQ(u32_at(p, offset::warp), 0u);
  EXPECT_FLOAT_EQ(f32_at(p, offset::visibility), 20000.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::elevator), -0.3f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::elevator_trim_tab), 0.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::left_flap), 0.6f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::right_flap), 0.65f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::left_aileron), 0.2f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::right_aileron), -0.2f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::rudder), 0.4f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::nose_wheel), 0.0f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::speedbrake), 0.1f);
  EXPECT_FLOAT_EQ(f32_at(p, offset::spoilers), 0.7f);
  // the unmodelled engine, tank and steering fields stay zero
  for (std::size_t at = offset::rpm; at < offset::num_tanks; at += 4) EXPECT_EQ(u32_at(p, at), 0u) << at;
  for (std::size_t at = offset::gear_steer; at < offset::cur_time; at += 4) EXPECT_EQ(u32_at(p, at), 0u) << at;
}

// A UDP socket bound to an ephemeral port on the loopback.
class Receiver {
 public:
  Receiver() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) throw std::runtime_error("bind");
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    timeval timeout{.tv_sec = 2, .tv_usec = 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  }
  ~Receiver() { ::close(fd_); }
  std::string endpoint() const { return "127.0.0.1:" + std::to_string(port_); }
  // The next datagram, up to 2 s; empty on timeout. The buffer is larger than a packet so that
  // a wrong length would show.
  std::vector<std::uint8_t> receive() {
    std::vector<std::uint8_t> buffer(2048);
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), 0);
    buffer.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    return buffer;
  }

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

TEST(UdpSender, DeliversWholePacketsOverTheLoopback) {
  Receiver receiver;
  std::ostringstream warnings;
  UdpSender sender(parse_endpoint(receiver.endpoint()), warnings);
  const NativeFdmFrame f = distinct_frame();
  ASSERT_TRUE(sender.send(encode_native_fdm(f)));
  const std::vector<std::uint8_t> got = receiver.receive();
  ASSERT_EQ(got.size(), 408u);
  EXPECT_EQ(u32_at(got.data(), offset::version), 24u);
  EXPECT_EQ(f64_at(got.data(), offset::latitude), f.latitude_rad);
  EXPECT_FLOAT_EQ(f32_at(got.data(), offset::vcas), 100.0f);
  EXPECT_EQ(sender.sent(), 1u);
  EXPECT_EQ(sender.failures(), 0u);
  EXPECT_TRUE(warnings.str().empty());
}

TEST(UdpSender, WarnsOnceThenCountsFailures) {
  Receiver receiver;
  std::ostringstream warnings;
  UdpSender sender(parse_endpoint(receiver.endpoint()), warnings);
  const std::vector<std::uint8_t> too_big(70000, 0);  // over the 65507-byte UDP limit: EMSGSIZE
  EXPECT_FALSE(sender.send(too_big));
  EXPECT_FALSE(sender.send(too_big));
  EXPECT_FALSE(sender.send(too_big));
  EXPECT_EQ(sender.failures(), 3u);
  EXPECT_EQ(sender.sent(), 0u);
  const std::string text = warnings.str();
  EXPECT_NE(text.find("cannot send to FlightGear at 127.0.0.1:"), std::string::npos) << text;
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "one warning line only: " << text;
  // and the socket still works afterwards
  EXPECT_TRUE(sender.send(encode_native_fdm(distinct_frame())));
  EXPECT_EQ(receiver.receive().size(), 408u);
}

TEST(Endpoint, ParsesHostAndPortAndRejectsTheRest) {
  const Endpoint a = parse_endpoint("localhost:5550");
  EXPECT_EQ(a.host, "localhost");
  EXPECT_EQ(a.port, 5550);
  const Endpoint b = parse_endpoint("[::1]:65535");
  EXPECT_EQ(b.host, "::1");
  EXPECT_EQ(b.port, 65535);
  for (const char* bad : {"localhost", "localhost:", ":5550", "host:0", "host:65536", "host:55x",
                          "::1:5550", "host:-1"})
    EXPECT_THROW(parse_endpoint(bad), EndpointError) << bad;
  EXPECT_THROW(UdpSender(parse_endpoint("no-such-host.invalid:5550"), std::cerr), EndpointError);
}

TEST(Geodesy, FlatEarthOffsetsMatchTheStandardDegreeLengths) {
  const GeoOrigin origin;  // Schiphol
  const double phi = origin.latitude_deg * kDeg;
  // lengths of one degree on WGS-84 (the usual series, good to a centimetre)
  const double lat_degree_m = 111132.954 - 559.822 * std::cos(2 * phi) + 1.175 * std::cos(4 * phi);
  const double lon_degree_m = 111412.84 * std::cos(phi) - 93.5 * std::cos(3 * phi) + 0.118 * std::cos(5 * phi);
  const Geodetic g = flat_earth_geodetic(origin, 10000.0, -5000.0);
  EXPECT_NEAR((g.latitude_rad / kDeg - origin.latitude_deg) * lat_degree_m, 10000.0, 0.01);
  EXPECT_NEAR((g.longitude_rad / kDeg - origin.longitude_deg) * lon_degree_m, -5000.0, 0.01);
  const Geodetic zero = flat_earth_geodetic(origin, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(zero.latitude_rad, origin.latitude_deg * kDeg);
  EXPECT_DOUBLE_EQ(zero.longitude_rad, origin.longitude_deg * kDeg);
}

TEST(Airspeed, CalibratedEqualsTrueAtSeaLevelAndLiesJustAboveEquivalentAloft) {
  const aircraft::AirState sl = aircraft::isa(0.0);
  EXPECT_NEAR(calibrated_airspeed_mps(0.3, sl.pressure_Pa), 0.3 * sl.speed_of_sound_mps, 1e-9);
  // aloft, CAS = EAS plus a compressibility correction below 1 % at this Mach
  const aircraft::AirState air = aircraft::isa(3048.0);
  const double mach = 0.45, tas = mach * air.speed_of_sound_mps;
  const double eas = tas * std::sqrt(air.density_kgpm3 / sl.density_kgpm3);
  const double cas = calibrated_airspeed_mps(mach, air.pressure_Pa);
  EXPECT_GT(cas, eas);
  EXPECT_LT(cas, 1.01 * eas);
}

const aircraft::Model& model() { return test::paper_model(); }

TEST(FrameBuilder, EulerRatesMatchDifferencedQuaternionKinematics) {
  aircraft::State x{};
  const aircraft::EulerAngles e{.phi_rad = 0.5, .theta_rad = 0.3, .psi_rad = 2.0};
  const Eigen::Vector4d q = aircraft::quaternion_from_euler(e);
  for (std::size_t i = 0; i < 4; ++i) x[aircraft::kQuatW + i] = q[static_cast<Eigen::Index>(i)];
  aircraft::FlightState s;
  s.phi_rad = e.phi_rad, s.theta_rad = e.theta_rad, s.psi_rad = e.psi_rad;
  s.p_radps = 0.05, s.q_radps = -0.03, s.r_radps = 0.08;
  FrameBuilder builder(model(), GeoOrigin{});
  const NativeFdmFrame f = builder.frame(0.0, s, x.data());
  // q' = q * (0, p, q, r) / 2, stepped both ways by dt and turned back into Euler angles
  const double dt = 1e-6;
  const Eigen::Quaterniond q0(q[0], q[1], q[2], q[3]);
  const Eigen::Quaterniond omega(0.0, s.p_radps, s.q_radps, s.r_radps);
  auto stepped = [&](double h) {
    Eigen::Quaterniond d = q0 * omega;
    Eigen::Quaterniond qh(q0.coeffs() + 0.5 * h * d.coeffs());
    qh.normalize();
    return aircraft::euler_from_quaternion(Eigen::Vector4d(qh.w(), qh.x(), qh.y(), qh.z()));
  };
  const aircraft::EulerAngles plus = stepped(dt), minus = stepped(-dt);
  EXPECT_NEAR(f.phidot_radps, (plus.phi_rad - minus.phi_rad) / (2 * dt), 1e-6);
  EXPECT_NEAR(f.thetadot_radps, (plus.theta_rad - minus.theta_rad) / (2 * dt), 1e-6);
  EXPECT_NEAR(f.psidot_radps, (plus.psi_rad - minus.psi_rad) / (2 * dt), 1e-6);
}

TEST(FrameBuilder, AccelerationIsTheDifferencedVelocityMinusGravityInBodyAxes) {
  aircraft::State x{};
  x[aircraft::kQuatW] = 1.0;  // level, heading north: body = NED
  x[aircraft::kU] = 100.0;
  aircraft::FlightState s;
  FrameBuilder builder(model(), GeoOrigin{});
  const NativeFdmFrame first = builder.frame(0.0, s, x.data());
  EXPECT_NEAR(first.accel_pilot_b_mps2[2], -aircraft::kGravity_mps2, 1e-12);  // 1 g, unaccelerated
  x[aircraft::kU] = 101.0;
  x[aircraft::kW] = -0.5;
  const NativeFdmFrame second = builder.frame(0.5, s, x.data());
  EXPECT_NEAR(second.accel_pilot_b_mps2[0], 2.0, 1e-12);
  EXPECT_NEAR(second.accel_pilot_b_mps2[1], 0.0, 1e-12);
  EXPECT_NEAR(second.accel_pilot_b_mps2[2], -1.0 - aircraft::kGravity_mps2, 1e-12);
  EXPECT_NEAR(second.climb_rate_mps, 0.5, 1e-12);
}

TEST(LiveOutput, StreamsTheTrimmedAircraftAsFlightGearSeesIt) {
  aircraft::TrimSpec spec = test::paper_condition();
  spec.heading_deg = 270.0;
  const aircraft::Data data = aircraft::make_data(model());
  const aircraft::TrimResult trimmed = aircraft::trim(model(), data, spec);
  aircraft::State x = trimmed.x;
  x[aircraft::kXNorth] = 1500.0;
  x[aircraft::kYEast] = -2500.0;
  aircraft::FlightState s = aircraft::observe(model(), data, x.data());

  Receiver receiver;
  LiveOptions options{.fgfs = receiver.endpoint(), .fgfs_rate_hz = 50.0};
  LiveOutput live(options, model());
  ASSERT_TRUE(live.enabled());
  EXPECT_EQ(live.every_n_ticks(0.01), 2);
  live.send(0.0, s, x.data());
  const std::vector<std::uint8_t> got = receiver.receive();
  ASSERT_EQ(got.size(), 408u);
  const std::uint8_t* p = got.data();
  const Geodetic where = flat_earth_geodetic(GeoOrigin{}, 1500.0, -2500.0);
  EXPECT_EQ(f64_at(p, offset::latitude), where.latitude_rad);
  EXPECT_EQ(f64_at(p, offset::longitude), where.longitude_rad);
  EXPECT_NEAR(f64_at(p, offset::altitude), 980.0, 1e-6);
  EXPECT_NEAR(f32_at(p, offset::psi), 270.0 * kDeg, 1e-5);  // wrapped to [0, 2 pi)
  EXPECT_NEAR(f32_at(p, offset::theta), trimmed.theta_rad, 1e-6);
  EXPECT_NEAR(f32_at(p, offset::alpha), trimmed.alpha_rad, 1e-6);
  const double cas_kt = calibrated_airspeed_mps(s.mach, aircraft::isa(980.0).pressure_Pa) / kKt;
  EXPECT_NEAR(f32_at(p, offset::vcas), cas_kt, 1e-3);
  EXPECT_LT(f32_at(p, offset::vcas), 92.6 / kKt);  // CAS below TAS at 980 m
  EXPECT_NEAR(f32_at(p, offset::v_east), -92.6 / kFt, 1e-2);  // flying west, level
  EXPECT_NEAR(f32_at(p, offset::v_north), 0.0, 1e-2);
  EXPECT_NEAR(f32_at(p, offset::climb_rate), 0.0, 1e-4);
  EXPECT_EQ(u32_at(p, offset::num_engines), 4u);
  for (std::size_t e = 0; e < 4; ++e) EXPECT_EQ(u32_at(p, offset::eng_state + 4 * e), 2u);
  EXPECT_NEAR(f32_at(p, offset::left_flap), 20.0 * kDeg / model().servos[aircraft::Control::inner_flaps].max, 1e-5);
  EXPECT_EQ(live.frames_sent(), 1u);
  EXPECT_EQ(live.send_failures(), 0u);
}

TEST(LiveOutput, RejectsBadOptionsBeforeTheRun) {
  EXPECT_THROW(LiveOutput(LiveOptions{.fgfs = "nowhere"}, model()), EndpointError);
  EXPECT_THROW(LiveOutput(LiveOptions{.fgfs_rate_hz = 0.0}, model()), std::invalid_argument);
  EXPECT_THROW(LiveOutput(LiveOptions{.realtime_factor = -1.0}, model()), std::invalid_argument);
  EXPECT_FALSE(LiveOutput(LiveOptions{}, model()).enabled());
  EXPECT_TRUE(LiveOutput(LiveOptions{.realtime_factor = 4.0}, model()).enabled());
  EXPECT_EQ(LiveOutput(LiveOptions{.fgfs_rate_hz = 30.0}, model()).every_n_ticks(0.01), 3);
  EXPECT_EQ(LiveOutput(LiveOptions{.fgfs_rate_hz = 1000.0}, model()).every_n_ticks(0.01), 1);
}

TEST(RealtimePacer, HoldsSimulatedTimeToTheWallClockByTheFactor) {
  using Clock = std::chrono::steady_clock;
  RealtimePacer pacer(10.0);  // 0.5 s simulated in 50 ms
  const Clock::time_point start = Clock::now();
  for (int k = 0; k <= 50; ++k) pacer.wait_until(0.01 * k);
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  EXPECT_GE(elapsed_s, 0.049);
  EXPECT_LT(elapsed_s, 0.25);  // coarse: a loaded machine may oversleep
  EXPECT_EQ(pacer.resyncs(), 0u);
  EXPECT_THROW(RealtimePacer(0.0), std::invalid_argument);
}

TEST(RealtimePacer, RestartsItsScheduleInsteadOfRacingAfterAStall) {
  using Clock = std::chrono::steady_clock;
  RealtimePacer pacer(1.0, 0.1);
  pacer.wait_until(0.0);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the run stalls
  const Clock::time_point resumed = Clock::now();
  pacer.wait_until(0.01);  // 0.29 s late: no sleep, new anchor
  EXPECT_EQ(pacer.resyncs(), 1u);
  pacer.wait_until(0.06);  // due 50 ms after the new anchor
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - resumed).count();
  EXPECT_GE(elapsed_s, 0.049);
  EXPECT_LT(elapsed_s, 0.25);
}

}  // namespace
}  // namespace b747::app::fgfs
