// The simulated aircraft of one run and the loop that flies it: plant, servos and engines
// (CVODE or Dormand–Prince, integrator.h), faults, Dryden turbulence and wind, Table 2
// sensors, and a FlightController at 10 Hz.
// The tick order is the one of docs/architecture.md:
//   sensors → controller (10 Hz) → faults → turbulence → recorder → integrate to t_{k+1}.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "aircraft/dryden.h"
#include "aircraft/plant.h"
#include "aircraft/sensors.h"
#include "aircraft/trim.h"
#include "aircraft/wind.h"
#include "app/integrator.h"
#include "app/flight_controller.h"
#include "app/references.h"
#include "app/tick_loop.h"

namespace b747::app {

inline constexpr double kTick_s = 0.01;           // the plant and sensor rate, 100 Hz
inline constexpr int kTicksPerControlStep = 10;   // controllers and classifier, 10 Hz

struct TimedFault {
  double t_s = 0.0;
  aircraft::FaultSpec fault;
};

struct FlightSetup {
  const aircraft::Model* model = nullptr;
  aircraft::TrimSpec initial;
  aircraft::TurbulenceParams turbulence;
  aircraft::WindParams wind;
  aircraft::SensorParams sensors;
  IntegratorSettings integrator;
  std::vector<TimedFault> faults;
  std::vector<ReferenceEvent> references;
  std::uint64_t seed = 0;
};

// The state left the region where the model means anything, or hit the ground.
class EnvelopeExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a recorder sees each tick (after the controller and faults of that tick).
struct TickRecord {
  const Tick& tick;
  const aircraft::FlightState& flight;   // ψ unwrapped
  const aircraft::Outputs& measured;
  const aircraft::Commands& commands;
  const Setpoints& references;
  const aircraft::Gust& gust;            // g_k: steady wind plus turbulence, as the sensors saw it
};

class Flight {
 public:
  // Trims at setup.initial (throws aircraft::TrimError) and builds everything.
  explicit Flight(const FlightSetup& setup);
  ~Flight();

  const aircraft::TrimResult& trim() const { return trim_; }
  const aircraft::Model& model() const { return model_; }

  void set_controller(FlightController* controller) { controller_ = controller; }
  // Called every tick (the log); and on every fault onset (an event).
  void set_recorder(std::function<void(const TickRecord&)> recorder) { recorder_ = std::move(recorder); }
  void set_fault_listener(std::function<void(double t_s, const aircraft::FaultSpec&)> f) {
    fault_listener_ = std::move(f);
  }
  // Every 10th tick after the controller: for a progress line.
  void set_progress(std::function<void(double t_s)> progress) { progress_ = std::move(progress); }

  // Flies ticks 0 .. round(duration_s / tick) − 1. IntegrationError and EnvelopeExceeded
  // propagate; the simulated time reached is end_time_s().
  LoopEnd run(double duration_s, const std::atomic<bool>* stop = nullptr);

  double end_time_s() const;
  IntegratorStats integrator_stats() const;

 private:
  void add_stages();

  const aircraft::Model& model_;
  aircraft::Data data_;
  aircraft::TrimResult trim_;
  FlightSetup setup_;
  ReferenceSchedule references_;
  struct Parts;
  std::unique_ptr<Parts> parts_;
  FlightController* controller_ = nullptr;
  std::function<void(const TickRecord&)> recorder_;
  std::function<void(double, const aircraft::FaultSpec&)> fault_listener_;
  std::function<void(double)> progress_;
};

}  // namespace b747::app
