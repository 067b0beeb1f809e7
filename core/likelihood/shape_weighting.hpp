// Walls are lines in the 2D projection of a scan; tree crowns are blobs. Each sample's weight is scaled by
// how thin its neighbourhood is across its main direction (the smaller principal spread of the samples within
// a radius), compared with what a wall at that range would give: stereo depth error grows as range squared,
// so a far wall is allowed to look thicker. This removes most of the clutter that the building classifier
// lets through (foliage the classifier calls facade comes in blobs the size of a crown), at the cost of
// down-weighting wall corners a little.
#pragma once

#include <vector>

#include "core/common/result.hpp"
#include "core/likelihood/scan_samples.hpp"

namespace lineloc {

Status validate(const ShapeWeightOptions& options);

// Scales samples[i].weight by the shape factor in [0, 1]; returns the factors (for inspection and tests).
std::vector<float> apply_shape_weights(std::vector<ScanSample>& samples, const ShapeWeightOptions& options);

}  // namespace lineloc
