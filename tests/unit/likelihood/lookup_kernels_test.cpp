// The likelihood's inner loops: the AVX2 form equals the portable one bit for bit (a replay must not
// depend on the machine), and the portable one computes what the loops are for, against a plain
// sample-by-sample reference.
#include "core/likelihood/lookup_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace lineloc {
namespace {

struct FieldCase {
  std::vector<std::uint8_t> cells;
  std::vector<float> x, y, weight, lut;
  std::vector<int> lut_offset;
  lookup::FieldSum args{};
};

// A random field, table and scan; a share of the samples lands beyond the field on each side, and the
// sample count is not a multiple of eight.
FieldCase make_field_case(std::mt19937& rng, int n) {
  FieldCase f;
  std::uniform_int_distribution<int> side(20, 300);
  const long width = side(rng), height = side(rng);
  std::uniform_int_distribution<int> byte(0, 255);
  f.cells.resize(static_cast<size_t>(width * height) + 4);
  for (auto& c : f.cells) c = static_cast<std::uint8_t>(byte(rng));
  const int rows = 3;
  std::uniform_real_distribution<float> value(-8.0f, 0.0f);
  for (int k = 0; k < rows * 256; ++k) f.lut.push_back(value(rng));
  std::uniform_real_distribution<float> coord(-0.3f * static_cast<float>(std::max(width, height)),
                                              1.3f * static_cast<float>(std::max(width, height)));
  std::uniform_real_distribution<float> weight(0.0f, 1.0f);
  for (int i = 0; i < n; ++i) {
    f.x.push_back(coord(rng));
    f.y.push_back(coord(rng));
    f.weight.push_back(weight(rng));
    f.lut_offset.push_back(256 * (i % rows));
  }
  std::uniform_real_distribution<float> angle(-3.2f, 3.2f), shift(-20.0f, 20.0f);
  const float theta = angle(rng);
  f.args = {f.x.data(), f.y.data(), f.weight.data(), f.lut_offset.data(), f.lut.data(),   n,
            shift(rng), shift(rng), std::cos(theta), std::sin(theta),     f.cells.data(), width,
            height,     127};
  return f;
}

double reference_field_sum(const lookup::FieldSum& a) {
  double sum = 0;
  for (int i = 0; i < a.n; ++i) {
    const double gx = a.px + a.cr * a.x[i] - a.sr * a.y[i];
    const double gy = a.py + a.sr * a.x[i] + a.cr * a.y[i];
    const bool inside =
        gx >= 0 && gy >= 0 && gx < static_cast<double>(a.width) && gy < static_cast<double>(a.height);
    const int q = inside ? a.cells[static_cast<long>(gy) * a.width + static_cast<long>(gx)] : a.outside_value;
    sum += static_cast<double>(a.weight[i]) * a.lut[a.lut_offset[i] + q];
  }
  return sum;
}

TEST(LookupKernels, FieldSumMatchesASampleBySampleReference) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const FieldCase f = make_field_case(rng, 1 + trial * 7);
    const double want = reference_field_sum(f.args);
    // Float sums of up to 1400 terms of magnitude <= 8, against a double sum; a sample whose cell the
    // float and double transforms put on different sides of a cell edge moves the sum by up to 8.
    const double got = lookup::field_sum_portable(f.args);
    EXPECT_NEAR(got, want, 8.0 * 2 + 1e-4 * std::abs(want)) << "trial " << trial;
  }
}

TEST(LookupKernels, FieldSumAvx2EqualsThePortableFormBitForBit) {
  if (!lookup::avx2_available()) GTEST_SKIP() << "this CPU has no AVX2";
  std::mt19937 rng(8);
  for (int trial = 0; trial < 300; ++trial) {
    const FieldCase f = make_field_case(rng, trial * 5);
    const float portable = lookup::field_sum_portable(f.args), avx2 = lookup::field_sum_avx2(f.args);
    EXPECT_EQ(std::memcmp(&portable, &avx2, sizeof(float)), 0)
        << "trial " << trial << ": " << portable << " vs " << avx2;
  }
}

struct MaskCase {
  std::vector<std::uint8_t> bits;
  std::vector<float> xs, ys;
  lookup::MaskCount args{};
};

MaskCase make_mask_case(std::mt19937& rng, int n) {
  MaskCase m;
  std::uniform_int_distribution<int> side(5, 400), bit(0, 1);
  const int size = side(rng);
  m.bits.resize(static_cast<size_t>(size) * size + 4);
  for (int k = 0; k < size * size; ++k) m.bits[k] = static_cast<std::uint8_t>(bit(rng));
  std::uniform_real_distribution<float> coord(-60.0f, 60.0f), angle(-3.2f, 3.2f);
  for (int i = 0; i < n; ++i) {
    m.xs.push_back(coord(rng));
    m.ys.push_back(coord(rng));
  }
  const float theta = angle(rng);
  const float inv_cell = 4.0f, offset = 0.5f * static_cast<float>(size) + 0.5f;
  m.args = {m.xs.data(),
            m.ys.data(),
            n,
            std::cos(theta),
            std::sin(theta),
            coord(rng) * 0.2f,
            coord(rng) * 0.2f,
            inv_cell,
            offset,
            m.bits.data(),
            size};
  return m;
}

TEST(LookupKernels, MaskCountMatchesAPointByPointReference) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    const MaskCase m = make_mask_case(rng, trial * 3);
    const lookup::MaskCount& a = m.args;
    int want = 0;
    for (int i = 0; i < a.n; ++i) {
      const float dx = a.xs[i] - a.tx, dy = a.ys[i] - a.ty;
      const float gx = (a.c * dx + a.s * dy) * a.inv_cell + a.offset;
      const float gy = (-a.s * dx + a.c * dy) * a.inv_cell + a.offset;
      if (gx >= 0 && gy >= 0 && gx < static_cast<float>(a.size) && gy < static_cast<float>(a.size))
        want += a.bits[static_cast<size_t>(gy) * a.size + static_cast<size_t>(gx)];
    }
    EXPECT_EQ(lookup::mask_count_portable(a), want) << "trial " << trial;
    if (lookup::avx2_available()) {
      EXPECT_EQ(lookup::mask_count_avx2(a), want) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace lineloc
