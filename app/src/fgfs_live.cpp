#include <cmath>
#include <stdexcept>

#include "app/fgfs_live.h"

namespace b747::app::fgfs {
namespace {

std::optional<RealtimePacer> make_pacer(double factor) {
  if (factor == 0.0) return std::nullopt;
  return RealtimePacer(factor);
}

}  // namespace

LiveOutput::LiveOutput(const LiveOptions& options, const aircraft::Model& model, std::ostream& warnings)
    : rate_hz_(options.fgfs_rate_hz), pacer_(make_pacer(options.realtime_factor)),
      builder_(model, options.origin) {
  if (!(options.fgfs_rate_hz > 0.0 && options.fgfs_rate_hz <= 1000.0))
    throw std::invalid_argument("--fgfs-rate must be in (0, 1000] Hz");
  if (!options.fgfs.empty()) sender_ = std::make_unique<UdpSender>(parse_endpoint(options.fgfs), warnings);
}

int LiveOutput::every_n_ticks(double tick_s) const {
  return std::max(1, static_cast<int>(std::lround(1.0 / (rate_hz_ * tick_s))));
}

void LiveOutput::send(double t_s, const aircraft::FlightState& flight, const double* x) noexcept {
  if (pacer_) pacer_->wait_until(t_s);
  if (sender_) sender_->send(encode_native_fdm(builder_.frame(t_s, flight, x)));
}

}  // namespace b747::app::fgfs
