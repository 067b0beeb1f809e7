// Independent, reproducible random streams for the simulator. Every component (route, odometry, each scan's
// noise, the classifier, map errors...) draws from its own stream derived from the session seed and the
// component's name, so switching one feature off (e.g. the classifier) cannot shift the numbers another
// component sees, and the same seed always gives byte-identical sessions.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace lineloc::sim {

using Rng = std::mt19937_64;

// The stream for `component` (and an optional index, e.g. the scan number) of session `seed`.
Rng make_stream(std::uint64_t seed, std::string_view component, std::uint64_t index = 0);

double uniform(Rng& rng, double lo, double hi);
double gaussian(Rng& rng, double sigma);
bool bernoulli(Rng& rng, double p);
// Beta(a, b) through two gamma draws; a, b > 0.
double sample_beta(Rng& rng, double a, double b);

}  // namespace lineloc::sim
