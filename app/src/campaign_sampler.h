// The campaign sampler's random streams: one per (campaign seed, sample index, axis key), so a
// draw depends on nothing else. Only std::mt19937_64 (specified bit for bit) and our own
// transforms are used, so manifests are identical across standard libraries.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace b747::app::campaign_detail {

class SampleStream {
 public:
  SampleStream(std::uint64_t campaign_seed, std::uint64_t sample_index, std::string_view axis_key);

  /// A double in [min, max) (min when min == max).
  double uniform(double min, double max);
  /// An integer in [min, max], both included, without modulo bias.
  std::int64_t integer(std::int64_t min, std::int64_t max);

 private:
  std::mt19937_64 engine_;
};

}  // namespace b747::app::campaign_detail
