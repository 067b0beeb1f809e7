// PARTICLES content (protocol v1.1): at most N samples that represent a weighted particle set. When the set
// is larger than N, N low-variance (systematic) draws are taken and repeated draws of one particle merged
// into one sample weighted by its share of the draws, so every region keeps its weight mass to within 1/N and
// the weights sent sum to 1. Deterministic for a given seed.
#pragma once

#include <cstdint>

#include "core/mcl/particle_set.hpp"
#include "core/protocol/messages.hpp"

namespace lineloc::protocol {

// Fills total, x, y, theta and w from `set` (its log-weights); t, t_mono and scan are left to the caller.
// max_samples <= 0 gives no samples (total is still filled in).
ParticlesMessage sample_particles(const ParticleSet& set, int max_samples, uint64_t seed = 1);

// The same selection over an already sampled message (its w as the weights), for a client that asked for
// fewer samples than the message has; the other fields are copied.
ParticlesMessage thin_particles(const ParticlesMessage& message, int max_samples, uint64_t seed = 1);

}  // namespace lineloc::protocol
