#include "core/likelihood/lookup_kernels.hpp"

#if defined(__x86_64__) || defined(__i386__)
#define LINELOC_LOOKUP_AVX2 1
#include <immintrin.h>
#endif

namespace lineloc::lookup {

namespace {

// Cell indices are computed in 32 bits by the vector form; a field this large takes the portable one.
constexpr long kMaxVectorCells = 1L << 30;

// One sample's term: exactly the operations, in the order, of the vector lanes below.
inline float field_term(const FieldSum& a, float wf, float hf, int i) {
  const float gx = (a.px + a.cr * a.x[i]) - a.sr * a.y[i];
  const float gy = (a.py + a.sr * a.x[i]) + a.cr * a.y[i];
  const bool inside = gx >= 0.0f && gy >= 0.0f && gx < wf && gy < hf;
  const std::uint8_t q =
      inside ? a.cells[static_cast<long>(static_cast<int>(gy)) * a.width + static_cast<int>(gx)]
             : a.outside_value;
  return a.weight[i] * a.lut[a.lut_offset[i] + q];
}

// The eight lane sums, combined in one fixed order, then the samples past the last full group of eight.
inline float combine(const float lanes[8], float tail) {
  return (((lanes[0] + lanes[4]) + (lanes[1] + lanes[5])) + ((lanes[2] + lanes[6]) + (lanes[3] + lanes[7]))) +
         tail;
}

inline int mask_term(const MaskCount& a, float limit, int i) {
  const float dx = a.xs[i] - a.tx, dy = a.ys[i] - a.ty;
  const float gx = (a.c * dx + a.s * dy) * a.inv_cell + a.offset;
  const float gy = (-a.s * dx + a.c * dy) * a.inv_cell + a.offset;
  if (!(gx >= 0.0f && gy >= 0.0f && gx < limit && gy < limit)) return 0;
  return a.bits[static_cast<long>(static_cast<int>(gy)) * a.size + static_cast<int>(gx)];
}

#ifdef LINELOC_LOOKUP_AVX2
// All ones in the lanes where 0 <= g < (w, h) on both axes (false for NaN), as the scalar test.
__attribute__((target("avx2"))) inline __m256i inside_grid(__m256 gx, __m256 gy, __m256 w, __m256 h) {
  const __m256 zero = _mm256_setzero_ps();
  return _mm256_castps_si256(
      _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(gx, zero, _CMP_GE_OQ), _mm256_cmp_ps(gy, zero, _CMP_GE_OQ)),
                    _mm256_and_ps(_mm256_cmp_ps(gx, w, _CMP_LT_OQ), _mm256_cmp_ps(gy, h, _CMP_LT_OQ))));
}

__attribute__((target("avx2"))) inline __m256i cell_index(__m256 gx, __m256 gy, __m256i stride) {
  return _mm256_add_epi32(_mm256_mullo_epi32(_mm256_cvttps_epi32(gy), stride), _mm256_cvttps_epi32(gx));
}
#endif

}  // namespace

float field_sum_portable(const FieldSum& a) {
  const auto wf = static_cast<float>(a.width), hf = static_cast<float>(a.height);
  float lanes[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int i = 0;
  for (; i + 8 <= a.n; i += 8)
    for (int l = 0; l < 8; ++l) lanes[l] += field_term(a, wf, hf, i + l);
  float tail = 0;
  for (; i < a.n; ++i) tail += field_term(a, wf, hf, i);
  return combine(lanes, tail);
}

#ifdef LINELOC_LOOKUP_AVX2
__attribute__((target("avx2"))) float field_sum_avx2(const FieldSum& a) {
  const auto wf = static_cast<float>(a.width), hf = static_cast<float>(a.height);
  const __m256 px = _mm256_set1_ps(a.px), py = _mm256_set1_ps(a.py), cr = _mm256_set1_ps(a.cr),
               sr = _mm256_set1_ps(a.sr), w8 = _mm256_set1_ps(wf), h8 = _mm256_set1_ps(hf);
  const __m256i stride = _mm256_set1_epi32(static_cast<int>(a.width)), low_byte = _mm256_set1_epi32(0xFF),
                outside = _mm256_set1_epi32(a.outside_value);
  const int* cells = reinterpret_cast<const int*>(a.cells);
  __m256 acc = _mm256_setzero_ps();
  int i = 0;
  for (; i + 8 <= a.n; i += 8) {
    const __m256 x = _mm256_loadu_ps(a.x + i), y = _mm256_loadu_ps(a.y + i);
    const __m256 gx = _mm256_sub_ps(_mm256_add_ps(px, _mm256_mul_ps(cr, x)), _mm256_mul_ps(sr, y));
    const __m256 gy = _mm256_add_ps(_mm256_add_ps(py, _mm256_mul_ps(sr, x)), _mm256_mul_ps(cr, y));
    const __m256i in = inside_grid(gx, gy, w8, h8);
    const __m256i index = cell_index(gx, gy, stride);
    // A word at each sample's cell (lanes outside the field read nothing); its low byte is the cell.
    const __m256i word = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), cells, index, in, 1);
    const __m256i q = _mm256_blendv_epi8(outside, _mm256_and_si256(word, low_byte), in);
    const __m256i entry =
        _mm256_add_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a.lut_offset + i)), q);
    const __m256 value = _mm256_i32gather_ps(a.lut, entry, 4);
    acc = _mm256_add_ps(acc, _mm256_mul_ps(_mm256_loadu_ps(a.weight + i), value));
  }
  float lanes[8];
  _mm256_storeu_ps(lanes, acc);
  float tail = 0;
  for (; i < a.n; ++i) tail += field_term(a, wf, hf, i);
  return combine(lanes, tail);
}
#else
float field_sum_avx2(const FieldSum& a) { return field_sum_portable(a); }
#endif

int mask_count_portable(const MaskCount& a) {
  const auto limit = static_cast<float>(a.size);
  int seen = 0;
  for (int i = 0; i < a.n; ++i) seen += mask_term(a, limit, i);
  return seen;
}

#ifdef LINELOC_LOOKUP_AVX2
__attribute__((target("avx2"))) int mask_count_avx2(const MaskCount& a) {
  const auto limit = static_cast<float>(a.size);
  const __m256 c = _mm256_set1_ps(a.c), s = _mm256_set1_ps(a.s), ns = _mm256_set1_ps(-a.s),
               tx = _mm256_set1_ps(a.tx), ty = _mm256_set1_ps(a.ty), inv = _mm256_set1_ps(a.inv_cell),
               off = _mm256_set1_ps(a.offset), lim = _mm256_set1_ps(limit);
  const __m256i stride = _mm256_set1_epi32(a.size), low_byte = _mm256_set1_epi32(0xFF);
  const int* bits = reinterpret_cast<const int*>(a.bits);
  __m256i count = _mm256_setzero_si256();
  int i = 0;
  for (; i + 8 <= a.n; i += 8) {
    const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(a.xs + i), tx);
    const __m256 dy = _mm256_sub_ps(_mm256_loadu_ps(a.ys + i), ty);
    const __m256 gx =
        _mm256_add_ps(_mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(c, dx), _mm256_mul_ps(s, dy)), inv), off);
    const __m256 gy =
        _mm256_add_ps(_mm256_mul_ps(_mm256_add_ps(_mm256_mul_ps(ns, dx), _mm256_mul_ps(c, dy)), inv), off);
    const __m256i in = inside_grid(gx, gy, lim, lim);
    const __m256i index = cell_index(gx, gy, stride);
    const __m256i word = _mm256_mask_i32gather_epi32(_mm256_setzero_si256(), bits, index, in, 1);
    count = _mm256_add_epi32(count, _mm256_and_si256(word, low_byte));  // lanes outside gathered 0
  }
  int lanes[8];
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(lanes), count);
  int seen = 0;
  for (int l = 0; l < 8; ++l) seen += lanes[l];
  for (; i < a.n; ++i) seen += mask_term(a, limit, i);
  return seen;
}
#else
int mask_count_avx2(const MaskCount& a) { return mask_count_portable(a); }
#endif

bool avx2_available() {
#ifdef LINELOC_LOOKUP_AVX2
  static const bool available = __builtin_cpu_supports("avx2");
  return available;
#else
  return false;  // not an x86 CPU: the portable forms only
#endif
}

float field_sum(const FieldSum& a) {
  if (avx2_available() && a.width * a.height < kMaxVectorCells) return field_sum_avx2(a);
  return field_sum_portable(a);
}

int mask_count(const MaskCount& a) {
  if (avx2_available() && static_cast<long>(a.size) * a.size < kMaxVectorCells) return mask_count_avx2(a);
  return mask_count_portable(a);
}

}  // namespace lineloc::lookup
