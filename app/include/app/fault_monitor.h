// The multiple-model classifier (fdi/, paper Sec. II.B) in the flight: built from the plant's
// trim and linearisation, stepped at 10 Hz on the Table 2 sensor outputs and the 30 commands
// held over the last interval, logged under /fdi. It runs before the controller in the same
// control tick (sensors → classifier → outer loop → inner loop), so the SPC reconfigures on the
// declaration of this tick. Any controller may fly under it; only the SPC acts on its mode. An
// unanticipated declaration is final, so the bank stops there: /fdi then logs only the mode.
//
// Scheduling: while the models explain the data (the nominal one, or the declared anticipated
// fault's) and nothing unanticipated is declared, when the averaged bank, airspeed or altitude has moved
// a step (FdiConfig::scheduling) from the condition the set was built at, the aircraft is
// re-trimmed there (a steady coordinated turn at that bank and flight path; the stabilizer held where it is
// commanded, the elevators trimming) and the set rebuilt, so the bank is linearised about, not
// in, the deviations. The classifier then restarts its windows; a declaration stays latched
// here (after an elevator lock the re-trim holds the elevators at the estimated lock angle and
// trims the stabilizer). A steady turn's heading drifts at the turn rate, a steady descent's
// altitude at its rate: those drifts are taken out of the measurements.
#pragma once

#include <memory>

#include "aircraft/dryden.h"
#include "aircraft/model.h"
#include "aircraft/outputs.h"
#include "aircraft/plant.h"
#include "aircraft/trim.h"
#include "app/flight_controller.h"
#include "app/run_log.h"
#include "fdi/classifier.h"
#include "fdi/fdi_config.h"

namespace b747::app {

class FaultMonitor {
 public:
  // `initial` is the run's trim specification (flaps, gear); `turbulence` the run's, which
  // scales the bank's gust model (config/fdi.yaml models light turbulence); `log` may be null.
  FaultMonitor(const fdi::FdiConfig& config, const aircraft::TurbulenceParams& turbulence,
               const aircraft::Model& model, const aircraft::TrimSpec& initial,
               const aircraft::TrimResult& trim, RunLog* log);
  ~FaultMonitor();

  void step(double t_s, const aircraft::Outputs& measured, const aircraft::Commands& held);

  // The latched declaration: it holds across rebuilds of the model set.
  fdi::FaultMode mode() const { return latched_; }
  // The label of an anticipated mode (k > 0), as the model set names it.
  const std::string& fault_label(fdi::FaultMode mode) const;

 private:
  struct Channels;
  struct OperatingPoint {
    double t_s = 0, bank_rad = 0, V_tas_mps = 0, h_m = 0, turn_rate_radps = 0, climb_rate_mps = 0;
  };
  void reschedule(double t_s, const aircraft::Outputs& measured, const aircraft::Commands& held);
  void latch(double t_s);
  Eigen::Index explaining_model() const;
  double lock_estimate() const;
  fdi::FdiConfig config_;
  const aircraft::Model& model_;
  aircraft::TrimSpec initial_;
  std::unique_ptr<fdi::Classifier> classifier_;
  OperatingPoint op_;
  double bank_avg_rad_ = 0, V_avg_mps_ = 0, h_avg_m_ = 0, sin_gamma_avg_ = 0;
  Eigen::VectorXd y_, u_;
  fdi::FaultMode latched_{};
  double elevator_lock_rad_ = 0;  // the lock angle the elevator-lock model estimates
  RunLog* log_;
  std::unique_ptr<Channels> channels_;
};

// Runs the monitor, then the controller it wraps (none: open loop).
class MonitoredController : public FlightController {
 public:
  MonitoredController(FaultMonitor& monitor, FlightController* controller)
      : monitor_(monitor), controller_(controller) {}
  void step(double t_s, const aircraft::Outputs& measured, const Setpoints& references,
            aircraft::Commands& commands) override {
    monitor_.step(t_s, measured, commands);
    if (controller_) controller_->step(t_s, measured, references, commands);
  }

 private:
  FaultMonitor& monitor_;
  FlightController* controller_;
};

}  // namespace b747::app
