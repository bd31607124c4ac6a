// Seeded normal deviates that are bit-identical across standard libraries: std::mt19937_64 is
// specified output-for-output by the C++ standard, std::normal_distribution is not, so the
// normal transform is done here (Marsaglia's polar method, which needs only sqrt and log).
#pragma once

#include <array>
#include <cstdint>
#include <random>

namespace b747::aircraft {

// Independent streams drawn from one run seed. Values are part of the reproducibility contract
// (docs/turbulence-sensors.md): changing one changes every logged run.
enum class RandomStream : std::uint64_t { turbulence = 1, sensor_noise = 2 };

// splitmix64 finaliser of (run_seed + stream * golden-ratio increment): nearby run seeds and
// different streams give unrelated engine seeds.
std::uint64_t derive_seed(std::uint64_t run_seed, RandomStream stream);

// Two independent N(0, 1) deviates. Stateless apart from the engine, so a component's draw
// sequence depends only on its seed and the number of calls.
std::array<double, 2> normal_pair(std::mt19937_64& engine);

}  // namespace b747::aircraft
