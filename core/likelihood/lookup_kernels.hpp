// Internal to the likelihood (not a public API): the two inner loops every particle runs at every scan,
// FieldLikelihood::score (a table lookup per scan sample) and SeenMask::share_seen (a bit per visible wall
// sample). Each has a portable form and an AVX2 form (eight samples at a time, the cell bytes and table
// entries fetched by gathers), chosen once at run time by what the CPU supports. Built for a CPU that is
// not x86, the AVX2 names run the portable forms and avx2_available() is false.
//
// The two forms give bit-identical results, so a replay does not depend on the machine: they run the
// same float operations in the same order (no fused multiply-adds: the AVX2 form is compiled without FMA,
// and the portable one for the baseline x86-64 target has none), the portable form keeps the same eight
// partial sums the vector lanes keep and both combine them in one fixed order; share_seen's result is a
// count, which any order gives exactly. tests/unit/likelihood/lookup_kernels_test.cpp holds them equal.
#pragma once

#include <cstdint>

namespace lineloc::lookup {

// sum_i weight[i] * lut[lut_offset[i] + q_i], q_i the field byte under sample i moved by the pose
// (outside_value beyond the field). The pose is given in cell units: a sample (x, y) lands at
// g = (px + cr x - sr y, py + sr x + cr y).
struct FieldSum {
  const float* x;
  const float* y;
  const float* weight;
  const int* lut_offset;
  const float* lut;
  int n;
  float px, py, cr, sr;
  const std::uint8_t* cells;  // width * height bytes, then at least 3 readable bytes
  long width, height;
  std::uint8_t outside_value;
};
float field_sum_portable(const FieldSum& a);
float field_sum_avx2(const FieldSum& a);  // only where avx2_available()
float field_sum(const FieldSum& a);       // the best form this CPU runs

// The number of points (xs[i], ys[i]) whose mask byte is 1, each point moved into the mask's frame:
// g = ((c dx + s dy) inv_cell + offset, (-s dx + c dy) inv_cell + offset), d = point - (tx, ty), and counted
// when 0 <= g < size on both axes.
struct MaskCount {
  const float* xs;
  const float* ys;
  int n;
  float c, s, tx, ty, inv_cell, offset;
  const std::uint8_t* bits;  // size * size bytes (0 or 1), then at least 3 readable bytes
  int size;
};
int mask_count_portable(const MaskCount& a);
int mask_count_avx2(const MaskCount& a);  // only where avx2_available()
int mask_count(const MaskCount& a);

bool avx2_available();

}  // namespace lineloc::lookup
