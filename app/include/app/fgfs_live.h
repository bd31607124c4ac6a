// The live view of a run: the aircraft state as FlightGear native-fdm frames over UDP, and the
// pacing that holds the run to the wall clock. Both are optional and independent.
#pragma once

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "aircraft/model.h"
#include "aircraft/plant.h"
#include "app/fgfs.h"
#include "app/fgfs_pacer.h"
#include "app/fgfs_udp.h"

namespace b747::app::fgfs {

// Where x_north = y_east = 0 sits on the Earth. Default: Amsterdam Schiphol (EHAM aerodrome
// reference point), flat polder land near sea level, a few km from TU Delft where the paper was
// written; the paper's flight stays within 30 km of it and above the ground.
struct GeoOrigin {
  double latitude_deg = 52.308601;
  double longitude_deg = 4.763889;
};

struct Geodetic {
  double latitude_rad = 0, longitude_rad = 0;
};

// Flat-Earth offsets from the origin with the WGS-84 meridian and prime-vertical radii of
// curvature there (errors below 1 m over the paper's 30 km). tools/b747log.py uses the same.
Geodetic flat_earth_geodetic(const GeoOrigin& origin, double x_north_m, double y_east_m) noexcept;

// Calibrated airspeed from Mach and static pressure (ISA, subsonic isentropic flow).
double calibrated_airspeed_mps(double mach, double pressure_Pa) noexcept;

// Turns the plant's state into frames. Keeps the previous frame's velocity to difference the
// acceleration (the state holds no acceleration), so it sees every frame in order.
class FrameBuilder {
 public:
  FrameBuilder(const aircraft::Model& model, const GeoOrigin& origin);
  // x: the plant state at t_s (aircraft/state.h), for the body velocity.
  NativeFdmFrame frame(double t_s, const aircraft::FlightState& flight, const double* x) noexcept;

 private:
  aircraft::PerControl<double> full_scale_;  // |stop| per control, for normalised surfaces
  GeoOrigin origin_;
  bool have_previous_ = false;
  double previous_t_s_ = 0.0;
  std::array<double, 3> previous_velocity_n_mps_{};
};

// FlightGear's clock: noon UTC on the summer solstice of 2008 (the paper's year), daylight at the
// default origin. Fixed, so the scenery's time of day does not depend on when a run is flown.
inline constexpr std::uint32_t kSceneUnixTime_s = 1214049600;

struct LiveOptions {
  std::string fgfs;             // "HOST:PORT" to stream to; empty: no stream
  double fgfs_rate_hz = 50.0;   // frames per simulated second (FlightGear wants 30..60)
  double realtime_factor = 0.0;  // > 0: hold the run to the wall clock (1 = real time)
  GeoOrigin origin;
};

class LiveOutput {
 public:
  // Throws EndpointError for a bad or unresolvable --fgfs, std::invalid_argument for a rate or
  // factor out of range: before the run starts.
  LiveOutput(const LiveOptions& options, const aircraft::Model& model,
             std::ostream& warnings = std::cerr);

  bool enabled() const { return sender_ != nullptr || pacer_.has_value(); }
  // The stage's period in ticks: the stream rate rounded to whole ticks (at least 1).
  int every_n_ticks(double tick_s) const;

  // Waits for the wall clock (when pacing), then sends a frame (when streaming). Never throws.
  void send(double t_s, const aircraft::FlightState& flight, const double* x) noexcept;

  std::uint64_t frames_sent() const { return sender_ ? sender_->sent() : 0; }
  std::uint64_t send_failures() const { return sender_ ? sender_->failures() : 0; }

 private:
  double rate_hz_;
  std::unique_ptr<UdpSender> sender_;
  std::optional<RealtimePacer> pacer_;
  FrameBuilder builder_;
};

}  // namespace b747::app::fgfs
