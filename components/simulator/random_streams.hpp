#pragma once
// The simulator's three random generators, all from the one `seed`, each of its own so that
// turning one effect on leaves the others' numbers as they were:
//
//   noise      std::mt19937_64(seed): every configured noise and dropout, sample by sample (as
//              before the sensor profiles, so a clean run repeats bit for bit)
//   run draws  what is drawn once per run (run_draws.hpp): offsets, tilt, hard iron, motors
//   chip noise the accelerometer chip's noise density, sample by sample
//
// The last two are seeded with a fixed mix of `seed` (SplitMix64 of seed xor a constant per
// stream), so the same seed gives the same run and another seed another run.

#include <cstdint>

namespace diddy::simulator {

constexpr uint64_t mixed_seed(uint64_t seed, uint64_t stream) {
    uint64_t x = seed ^ stream;
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

constexpr uint64_t run_draws_seed(uint64_t seed) { return mixed_seed(seed, 0x72756e5f64726177ull); }   // "run_draw"
constexpr uint64_t chip_noise_seed(uint64_t seed) { return mixed_seed(seed, 0x636869705f6e6f69ull); }  // "chip_noi"

}  // namespace diddy::simulator
