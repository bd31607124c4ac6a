#include "campaign_sampler.h"

#include <limits>

namespace b747::app::campaign_detail {
namespace {

// SplitMix64's finaliser: nearby inputs (sample 0, 1, 2, ...) give unrelated engine seeds.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

SampleStream::SampleStream(std::uint64_t campaign_seed, std::uint64_t sample_index,
                           std::string_view axis_key)
    : engine_(mix(mix(mix(campaign_seed) ^ sample_index) ^ fnv1a(axis_key))) {}

double SampleStream::uniform(double min, double max) {
  // 53 random bits: every double of [0, 1) on a 2^-53 grid
  const double unit = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  const double value = min + (max - min) * unit;
  return value < max ? value : min;  // rounding can reach max when the range is wide
}

std::int64_t SampleStream::integer(std::int64_t min, std::int64_t max) {
  const std::uint64_t span = static_cast<std::uint64_t>(max) - static_cast<std::uint64_t>(min);
  if (span == std::numeric_limits<std::uint64_t>::max()) return static_cast<std::int64_t>(engine_());
  const std::uint64_t count = span + 1;
  // reject the top partial block of 2^64 so every value is equally likely
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() -
                              std::numeric_limits<std::uint64_t>::max() % count;
  std::uint64_t x = engine_();
  while (x >= limit) x = engine_();
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(min) + x % count);
}

}  // namespace b747::app::campaign_detail
