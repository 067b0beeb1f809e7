#include "sim/scan/scan_simulator.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace lineloc::sim {
namespace {

// Camera optical frame (x right, y down, z forward) to the head frame (x forward, y left, z up).
Eigen::Matrix3d head_from_optical() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d(0, -1, 0);
  r.col(1) = Eigen::Vector3d(0, 0, -1);
  r.col(2) = Eigen::Vector3d(1, 0, 0);
  return r;
}

// DESIGN.md §5: a view at (pan, tilt) is Rz(pan) * Ry(-tilt) * T_head_camera (positive tilt looks up).
Eigen::Matrix3d base_from_optical(double pan_deg, double tilt_deg) {
  const Eigen::Matrix3d pan =
      Eigen::AngleAxisd(deg2rad(pan_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d tilt =
      Eigen::AngleAxisd(-deg2rad(tilt_deg), Eigen::Vector3d::UnitY()).toRotationMatrix();
  return pan * tilt * head_from_optical();
}

}  // namespace

Status check_scan_options(const ScanOptions& o) {
  if (o.rays < 1) return Error{"scan: the number of rays must be >= 1"};
  if (o.pans_deg.empty()) return Error{"scan: at least one view is needed"};
  if (!(o.stereo.sigma_d >= 0)) return Error{"scan: sigma_d must be >= 0"};
  if (!(o.stereo.max_depth > 0)) return Error{"scan: the range limit must be > 0"};
  if (!(o.stereo.max_disparity > 0)) return Error{"scan: the disparity search range must be > 0"};
  if (!(o.stereo.dropout >= 0 && o.stereo.dropout <= 1)) return Error{"scan: dropout must be in [0, 1]"};
  if (!(o.stereo.outlier_rate >= 0 && o.stereo.outlier_rate <= 1)) {
    return Error{"scan: the outlier rate must be in [0, 1]"};
  }
  if (!(o.head_height > 0)) return Error{"scan: the camera height must be > 0"};
  return ok_status();
}

std::vector<SimulatedPoint> simulate_scan(const RayCaster& world, const Pose2& true_pose,
                                          const ScanOptions& options, const ClassifierModel& classifier,
                                          Rng& noise, Rng& labels) {
  const CameraModel& cam = options.camera;
  const StereoOptions& stereo = options.stereo;
  const double fb = cam.focal_px * cam.baseline;
  const double min_disparity = fb / stereo.max_depth;

  // A 4:3 grid of ray cells per view, one jittered ray per cell.
  const int per_view = std::max(1, options.rays / static_cast<int>(options.pans_deg.size()));
  const int rows = std::max(1, static_cast<int>(std::lround(std::sqrt(per_view * 3.0 / 4.0))));
  const int cols = std::max(1, static_cast<int>(std::lround(static_cast<double>(per_view) / rows)));
  const double cell_u = static_cast<double>(cam.width) / cols,
               cell_v = static_cast<double>(cam.height) / rows;

  const Eigen::Vector3d origin_base(0, 0, options.head_height);
  const Eigen::Matrix3d world_from_base =
      Eigen::AngleAxisd(true_pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d origin_world(true_pose.x, true_pose.y, options.head_height);
  // Rays reaching beyond the depth limit can still come back nearer through noise: cast a little farther.
  const double cast_range = 1.5 * stereo.max_depth / std::cos(std::atan(0.5 * cam.width / cam.focal_px));

  std::vector<SimulatedPoint> out;
  out.reserve(static_cast<std::size_t>(per_view) * options.pans_deg.size());
  for (const double pan : options.pans_deg) {
    const Eigen::Matrix3d base_from_cam = base_from_optical(pan, options.tilt_deg);
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        // Every ray draws the same amount from `noise`, so one ray's fate never shifts another's.
        const double u = (c + uniform(noise, 0, 1)) * cell_u;
        const double v = (r + uniform(noise, 0, 1)) * cell_v;
        const bool dropped = bernoulli(noise, stereo.dropout);
        const bool outlier = bernoulli(noise, stereo.outlier_rate);
        const double outlier_disparity = uniform(noise, min_disparity, stereo.max_disparity);
        const double disparity_noise = gaussian(noise, stereo.sigma_d);

        const Eigen::Vector3d ray_cam =
            Eigen::Vector3d((u - cam.cx) / cam.focal_px, (v - cam.cy) / cam.focal_px, 1);
        const double depth_per_range = 1.0 / ray_cam.norm();  // optical-axis depth per metre along the ray
        const Eigen::Vector3d dir_base = base_from_cam * ray_cam.normalized();
        const WorldHit hit = world.cast(origin_world, world_from_base * dir_base, cast_range);

        double disparity = 0;
        Surface truth = hit.surface;
        int object = hit.object;
        if (outlier) {
          disparity = outlier_disparity;
          truth = Surface::kSky;  // a mismatch lies on nothing
          object = -1;
        } else {
          if (hit.surface == Surface::kSky || dropped) continue;
          disparity = fb / (hit.range * depth_per_range) + disparity_noise;
        }
        if (disparity < min_disparity || disparity > stereo.max_disparity) continue;
        const double range = fb / disparity / depth_per_range;
        const Eigen::Vector3d p = origin_base + range * dir_base;
        SimulatedPoint sp;
        sp.point = {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                    classifier.building_probability(truth, object, labels)};
        sp.truth = truth;
        sp.object = object;
        out.push_back(sp);
      }
    }
  }
  return out;
}

}  // namespace lineloc::sim
