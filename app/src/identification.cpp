#include "app/identification.h"

#include <random>
#include <stdexcept>

namespace b747::app {
namespace {

// Holds each input at ±amplitude and flips it with its own fixed probability per step.
class Excitation : public FlightController {
 public:
  Excitation(const InputSet& set, const std::vector<double>& amplitudes, const std::vector<double>& switch_probabilities,
             std::uint64_t seed, IdentificationData& out)
      : set_(set), amplitude_(amplitudes), p_(switch_probabilities), engine_(seed), out_(out),
        u_(amplitudes.size()) {
    for (std::size_t i = 0; i < u_.size(); ++i) u_[i] = (engine_() & 1u) ? amplitude_[i] : -amplitude_[i];
  }

  void step(double, const aircraft::Outputs& measured, const Setpoints&, aircraft::Commands& commands) override {
    if (k_ >= out_.u.cols()) return;
    for (std::size_t i = 0; i < u_.size(); ++i)
      if (uniform(engine_) < p_[i]) u_[i] = -u_[i];
    for (std::size_t i = 0; i < u_.size(); ++i) out_.u(static_cast<Eigen::Index>(i), k_) = u_[i];
    for (std::size_t o = 0; o < aircraft::kNumOutputs; ++o) out_.y(static_cast<Eigen::Index>(o), k_) = measured.values[o];
    set_.apply(u_.data(), commands);
    ++k_;
  }

 private:
  static double uniform(std::mt19937_64& e) { return static_cast<double>(e() >> 11) * 0x1.0p-53; }

  const InputSet& set_;
  std::vector<double> amplitude_;
  std::vector<double> p_;
  std::mt19937_64 engine_;
  IdentificationData& out_;
  std::vector<double> u_;
  Eigen::Index k_ = 0;
};

}  // namespace

IdentificationData identification_flight(const FlightSetup& base, InputSetKind kind,
                                         const std::vector<double>& amplitudes,
                                         const std::vector<double>& switch_probabilities, int samples,
                                         const std::vector<TimedFault>& faults, std::uint64_t seed) {
  FlightSetup setup = base;
  setup.faults = faults;
  setup.references.clear();
  setup.seed = seed;
  Flight flight(setup);
  const InputSet set(kind, flight.trim().u);
  if (static_cast<int>(amplitudes.size()) != set.size() || switch_probabilities.size() != amplitudes.size())
    throw std::invalid_argument("identification: one excitation amplitude and switch probability per input of the '" +
                                std::string(to_string(kind)) + "' set expected");
  IdentificationData data{Eigen::MatrixXd::Zero(set.size(), samples),
                          Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(aircraft::kNumOutputs), samples)};
  Excitation excite(set, amplitudes, switch_probabilities, seed, data);
  flight.set_controller(&excite);
  flight.run(samples * kTicksPerControlStep * kTick_s);
  return data;
}

}  // namespace b747::app
