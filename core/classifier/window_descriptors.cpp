#include "core/classifier/window_descriptors.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <opencv2/core/utility.hpp>

namespace lineloc {
namespace {

// Uniform LBP(8,1) bin of an 8-bit code: the number of set bits when the circular pattern has at most two
// 0/1 transitions (edges, corners, spots, flat), 9 otherwise (noise-like texture such as foliage).
std::array<std::uint8_t, 256> make_lbp_bins() {
  std::array<std::uint8_t, 256> bins{};
  for (int code = 0; code < 256; ++code) {
    const auto c = static_cast<std::uint8_t>(code);
    const auto rotated = static_cast<std::uint8_t>((c >> 1) | (c << 7));
    const int transitions = std::popcount(static_cast<unsigned>(c ^ rotated));
    bins[code] = static_cast<std::uint8_t>(transitions <= 2 ? std::popcount(static_cast<unsigned>(c)) : 9);
  }
  return bins;
}

struct HoughTable {
  std::vector<float> cos, sin;
  explicit HoughTable(int angles) {
    for (int k = 0; k < angles; ++k) {
      const double t = CV_PI * k / angles;
      cos.push_back(static_cast<float>(std::cos(t)));
      sin.push_back(static_cast<float>(std::sin(t)));
    }
  }
};

// Scratch of one parallel stripe: edge points of the current window and the Hough accumulator.
struct Scratch {
  std::vector<cv::Point2f> points;
  std::vector<int> votes;
};

float hough_peak(const std::vector<cv::Point2f>& points, const HoughTable& table, int w, int h,
                 std::vector<int>& votes) {
  if (points.empty()) return 0.f;
  // Points are relative to the window centre, so |rho| <= half the diagonal; 1-pixel rho bins.
  const int half = static_cast<int>(std::ceil(0.5 * std::hypot(w, h))) + 1;
  const int bins = 2 * half + 1;
  const int angles = static_cast<int>(table.cos.size());
  votes.assign(static_cast<std::size_t>(angles) * bins, 0);
  int peak = 0;
  for (int k = 0; k < angles; ++k) {
    int* row = votes.data() + static_cast<std::size_t>(k) * bins;
    for (const cv::Point2f& p : points) {
      const int bin = static_cast<int>(std::lround(p.x * table.cos[k] + p.y * table.sin[k])) + half;
      peak = std::max(peak, ++row[bin]);
    }
  }
  return static_cast<float>(peak) / static_cast<float>(std::max(w, h));
}

}  // namespace

std::vector<std::string> descriptor_names() {
  std::vector<std::string> n = {"chroma_r", "chroma_g",   "chroma_b",  "edge_density", "hough_peak",
                                "edge_dir_variance", "lab_l", "lab_a", "lab_b", "lab_l_std",
                                "lab_a_std", "lab_b_std", "gradient_mean"};
  for (int i = 0; i < 8; ++i) n.push_back("orientation_" + std::to_string(i));
  for (int i = 0; i < 10; ++i) n.push_back("lbp_" + std::to_string(i));
  return n;
}

void compute_descriptors(const ImagePlanes& p, const FeatureOptions& options, cv::Mat& out) {
  static const std::array<std::uint8_t, 256> kLbpBins = make_lbp_bins();
  const int win = options.window;
  const cv::Size grid = window_grid(p.bgr.size(), win);
  const bool texture = !p.lab.empty();
  const HoughTable table(options.hough_angles);
  const int lbp_t = options.lbp_threshold;
  out.setTo(0);

  cv::parallel_for_(cv::Range(0, grid.height), [&](const cv::Range& rows) {
    Scratch scratch;
    scratch.points.reserve(static_cast<std::size_t>(win) * win);
    for (int gr = rows.start; gr < rows.end; ++gr) {
      const int y0 = gr * win, y1 = std::min(p.bgr.rows, y0 + win);
      for (int gc = 0; gc < grid.width; ++gc) {
        const int x0 = gc * win, x1 = std::min(p.bgr.cols, x0 + win);
        const int w = x1 - x0, h = y1 - y0;
        const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1);
        double sum_bgr[3] = {0, 0, 0}, sum_lab[3] = {0, 0, 0}, sq_lab[3] = {0, 0, 0};
        double c2 = 0, s2 = 0, magnitude = 0;
        double orientation[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        int lbp[10] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
        int edges = 0;
        scratch.points.clear();
        for (int y = y0; y < y1; ++y) {
          const cv::Vec3b* bgr = p.bgr.ptr<cv::Vec3b>(y);
          const std::int16_t* dx = p.dx.ptr<std::int16_t>(y);
          const std::int16_t* dy = p.dy.ptr<std::int16_t>(y);
          const std::uint8_t* edge = p.edges.ptr<std::uint8_t>(y);
          for (int x = x0; x < x1; ++x) {
            for (int k = 0; k < 3; ++k) sum_bgr[k] += bgr[x][k];
            const double gx = dx[x], gy = dy[x];
            if (edge[x]) {
              ++edges;
              const double m2 = gx * gx + gy * gy;
              if (m2 > 0) {
                c2 += (gx * gx - gy * gy) / m2;
                s2 += 2 * gx * gy / m2;
              }
              scratch.points.emplace_back(static_cast<float>(x - x0 - cx), static_cast<float>(y - y0 - cy));
            }
            if (!texture) continue;
            const float m = static_cast<float>(std::abs(gx) + std::abs(gy));
            if (m > 0) {
              float angle = cv::fastAtan2(static_cast<float>(gy), static_cast<float>(gx));  // [0, 360)
              if (angle >= 180.f) angle -= 180.f;
              orientation[std::min(7, static_cast<int>(angle / 22.5f))] += m;
              magnitude += m;
            }
          }
        }
        float* f = out.ptr<float>(gr * grid.width + gc);
        const double n = static_cast<double>(w) * h;
        const double total = sum_bgr[0] + sum_bgr[1] + sum_bgr[2];
        for (int k = 0; k < 3; ++k) f[kChromaR + k] = total > 0 ? static_cast<float>(sum_bgr[2 - k] / total) : 1 / 3.f;
        f[kEdgeDensity] = static_cast<float>(edges / n);
        f[kHoughPeak] = hough_peak(scratch.points, table, w, h, scratch.votes);
        // No or one edge pixel: the direction is undefined; call it fully spread (1) rather than aligned.
        f[kEdgeDirVariance] = edges >= 2 ? static_cast<float>(1.0 - std::hypot(c2, s2) / edges) : 1.f;
        if (!texture) continue;

        for (int y = y0; y < y1; ++y) {
          const cv::Vec3b* lab = p.lab.ptr<cv::Vec3b>(y);
          // LBP neighbours clamp at the image border.
          const std::uint8_t* up = p.grey.ptr<std::uint8_t>(std::max(0, y - 1));
          const std::uint8_t* mid = p.grey.ptr<std::uint8_t>(y);
          const std::uint8_t* down = p.grey.ptr<std::uint8_t>(std::min(p.grey.rows - 1, y + 1));
          for (int x = x0; x < x1; ++x) {
            for (int k = 0; k < 3; ++k) {
              const double v = lab[x][k];
              sum_lab[k] += v;
              sq_lab[k] += v * v;
            }
            const int xl = std::max(0, x - 1), xr = std::min(p.grey.cols - 1, x + 1);
            const int c = mid[x] + lbp_t;
            // Neighbours in circular order starting top-left.
            const int code = (up[xl] > c) | (up[x] > c) << 1 | (up[xr] > c) << 2 | (mid[xr] > c) << 3 |
                             (down[xr] > c) << 4 | (down[x] > c) << 5 | (down[xl] > c) << 6 | (mid[xl] > c) << 7;
            ++lbp[kLbpBins[code]];
          }
        }
        for (int k = 0; k < 3; ++k) {
          const double mean = sum_lab[k] / n;
          const double var = std::max(0.0, sq_lab[k] / n - mean * mean);
          // OpenCV's 8-bit Lab: L in 0..255, a and b offset by 128.
          f[kLabL + k] = static_cast<float>(k == 0 ? mean / 255.0 : (mean - 128.0) / 128.0);
          f[kLabLStd + k] = static_cast<float>(std::sqrt(var) / 128.0);
        }
        f[kGradientMean] = static_cast<float>(std::log1p(magnitude / n));
        for (int k = 0; k < 8; ++k) f[kOrientation0 + k] = magnitude > 0 ? static_cast<float>(orientation[k] / magnitude) : 0.125f;
        for (int k = 0; k < 10; ++k) f[kLbp0 + k] = static_cast<float>(lbp[k] / n);
      }
    }
  });
}

}  // namespace lineloc
