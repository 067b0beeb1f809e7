// A known stereo rig and chessboard poses for the calibration tests: corners projected through the rig
// (with pixel noise) and rendered pictures of the board (supersampled, blurred, noisy), so the calibration
// can be checked against the truth it should recover.
#pragma once

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/calib/calibration_options.hpp"
#include "core/calib/chessboard_detection.hpp"

namespace lineloc::calib::testing {

struct Rig {
  cv::Size image_size;
  cv::Matx33d K1, K2;
  cv::Mat D1 = cv::Mat::zeros(1, 5, CV_64F), D2 = cv::Mat::zeros(1, 5, CV_64F);
  cv::Matx33d R = cv::Matx33d::eye();  // X2 = R X1 + T
  cv::Vec3d T;
};

struct BoardPose {
  cv::Vec3d rvec, tvec;  // board frame -> camera 1
};

inline std::vector<cv::Point2f> project(const std::vector<cv::Point3f>& board, const BoardPose& pose,
                                        const cv::Matx33d& K, const cv::Mat& D, const cv::Matx33d& R,
                                        const cv::Vec3d& T) {
  cv::Matx33d rb;
  cv::Rodrigues(pose.rvec, rb);
  cv::Vec3d rvec;
  cv::Rodrigues(R * rb, rvec);
  const cv::Vec3d tvec = R * pose.tvec + T;
  std::vector<cv::Point2f> out;
  cv::projectPoints(board, rvec, tvec, K, D, out);
  return out;
}

inline std::vector<cv::Point2f> project_left(const Rig& rig, const std::vector<cv::Point3f>& board,
                                             const BoardPose& p) {
  return project(board, p, rig.K1, rig.D1, cv::Matx33d::eye(), cv::Vec3d(0, 0, 0));
}
inline std::vector<cv::Point2f> project_right(const Rig& rig, const std::vector<cv::Point3f>& board,
                                              const BoardPose& p) {
  return project(board, p, rig.K2, rig.D2, rig.R, rig.T);
}

// The board's outline (one square beyond the outer inner corners, where its white margin starts).
inline std::vector<cv::Point3f> board_outline(const CalibrationOptions& o) {
  const auto s = static_cast<float>(o.square_size);
  const float w = s * static_cast<float>(o.board_size.width), h = s * static_cast<float>(o.board_size.height);
  return {{-2 * s, -2 * s, 0}, {w + s, -2 * s, 0}, {w + s, h + s, 0}, {-2 * s, h + s, 0}};
}

// Poses that put the whole board (margin included) inside both images, spread over the view and tilted
// in varied ways; deterministic for a seed.
inline std::vector<BoardPose> board_poses(const Rig& rig, const CalibrationOptions& o, int count, double near,
                                          double far, uint64_t seed) {
  cv::RNG rng(seed);
  const std::vector<cv::Point3f> outline = board_outline(o);
  const double w = o.square_size * o.board_size.width, h = o.square_size * o.board_size.height;
  std::vector<BoardPose> poses;
  for (int attempt = 0; attempt < 10000 && static_cast<int>(poses.size()) < count; ++attempt) {
    const double z = rng.uniform(near, far);
    const double tilt = 0.6;  // up to ~35 deg about x and y: views the focal length can be told from
    cv::Vec3d rvec(rng.uniform(-tilt, tilt), rng.uniform(-tilt, tilt), rng.uniform(-0.3, 0.3));
    cv::Matx33d rb;
    cv::Rodrigues(rvec, rb);
    // Board centre at a random place in the view, at depth z.
    const double u = rng.uniform(0.2, 0.8) * rig.image_size.width,
                 v = rng.uniform(0.2, 0.8) * rig.image_size.height;
    const cv::Vec3d centre((u - rig.K1(0, 2)) / rig.K1(0, 0) * z, (v - rig.K1(1, 2)) / rig.K1(1, 1) * z, z);
    const BoardPose p{rvec, centre - rb * cv::Vec3d(w / 2, h / 2, 0)};
    bool inside = true;
    for (const auto& pts : {project_left(rig, outline, p), project_right(rig, outline, p)}) {
      for (const cv::Point2f& q : pts) {
        inside = inside && q.x > 10 && q.y > 10 && q.x < rig.image_size.width - 10 &&
                 q.y < rig.image_size.height - 10;
      }
    }
    if (inside) poses.push_back(p);
  }
  return poses;
}

inline void add_noise(std::vector<cv::Point2f>& pts, cv::RNG& rng, double sigma) {
  for (cv::Point2f& q : pts) {
    q.x += static_cast<float>(rng.gaussian(sigma));
    q.y += static_cast<float>(rng.gaussian(sigma));
  }
}

// A grey picture of the board seen by an undistorted camera K at (R, T) from camera 1: the board plane maps
// to the image by a homography, drawn at 4x and averaged down (anti-aliased edges), then blurred and noisy.
inline cv::Mat render_board(const Rig& rig, const CalibrationOptions& o, const BoardPose& pose,
                            const cv::Matx33d& K, const cv::Matx33d& R, const cv::Vec3d& T, cv::RNG& rng) {
  constexpr int kSquarePx = 64, kSuper = 4;
  const int cols = o.board_size.width + 1, rows = o.board_size.height + 1;  // squares
  cv::Mat texture((rows + 2) * kSquarePx, (cols + 2) * kSquarePx, CV_8U, cv::Scalar(235));
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      if ((i + j) % 2 == 0)
        texture(cv::Rect((i + 1) * kSquarePx, (j + 1) * kSquarePx, kSquarePx, kSquarePx)) = 25;
  // Texture pixel centre (u, v) -> board metres; inner corner (0, 0) sits at texture edge 2 * kSquarePx.
  const double m = o.square_size / kSquarePx;
  const cv::Matx33d texture_to_board(m, 0, 0.5 * m - 2 * o.square_size, 0, m, 0.5 * m - 2 * o.square_size, 0,
                                     0, 1);
  cv::Matx33d rb;
  cv::Rodrigues(pose.rvec, rb);
  const cv::Matx33d rc = R * rb;
  const cv::Vec3d tc = R * pose.tvec + T;
  const cv::Matx33d board_to_image =
      K * cv::Matx33d(rc(0, 0), rc(0, 1), tc[0], rc(1, 0), rc(1, 1), tc[1], rc(2, 0), rc(2, 1), tc[2]);
  // Output pixel x is the mean of supersampled pixels kSuper x .. kSuper x + kSuper - 1.
  const double c = (kSuper - 1) / 2.0;
  const cv::Matx33d super(kSuper, 0, c, 0, kSuper, c, 0, 0, 1);
  cv::Mat big;
  cv::warpPerspective(texture, big, cv::Mat(super * board_to_image * texture_to_board),
                      rig.image_size * kSuper, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(120));
  cv::Mat image;
  cv::resize(big, image, rig.image_size, 0, 0, cv::INTER_AREA);
  cv::GaussianBlur(image, image, cv::Size(0, 0), 0.7);
  cv::Mat noise(image.size(), CV_16S);
  rng.fill(noise, cv::RNG::NORMAL, 0, 2.0);
  cv::Mat out;
  cv::add(image, noise, out, cv::noArray(), CV_8U);
  return out;
}

}  // namespace lineloc::calib::testing
