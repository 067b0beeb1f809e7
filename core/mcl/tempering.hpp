// Step sizes of the tempered (annealed) correction: how much of a scan's evidence to apply before the next
// resample-move stage.
#pragma once

#include <span>

namespace lineloc {

// Conditional effective sample size (Zhou, Johansen & Aston 2016) of applying `scale` * ll as an
// increment to particles with normalized `weights`: n (sum W u)^2 / sum W u^2 with u = exp(scale * ll).
// With uniform weights it is the ESS of the increments; unlike the ESS of the new weights it does not count
// the current weights' own spread (particles injected behind the others, prior-weighted start particles).
double conditional_ess(std::span<const double> weights, std::span<const double> ll, double scale);

// The largest step in (0, remaining] of the tempering exponent whose conditional ESS, for log-weight
// increments step * increment, stays at or above target_fraction * n (bisection; the CESS does not increase
// with the step). Returns `remaining` when the whole of it keeps the target, and at least min_step otherwise.
double tempering_step(std::span<const double> weights, std::span<const double> increment, double remaining,
                      double target_fraction, double min_step = 1e-4);

}  // namespace lineloc
