#include "sim/render/world_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core/utility.hpp>

#include "sim/render/procedural_noise.hpp"

namespace lineloc::sim {
namespace {

constexpr double kAzimuthMargin = 0.5 * 3.14159265358979323846 / 180.0;  // radians around the border rays

std::vector<Eigen::Vector3f> border_of(const RayTable& t) {
  std::vector<Eigen::Vector3f> rays;
  for (int x = 0; x < t.width; x += 8) {
    rays.push_back(t.at(x, 0));
    rays.push_back(t.at(x, t.height - 1));
  }
  for (int y = 0; y < t.height; y += 8) {
    rays.push_back(t.at(0, y));
    rays.push_back(t.at(t.width - 1, y));
  }
  rays.push_back(t.at(t.width - 1, t.height - 1));
  return rays;
}

Eigen::Isometry3d world_from_base(const Pose2& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.x, pose.y, 0);
  return t;
}

}  // namespace

Status check_render_options(const RenderOptions& o) {
  if (!(o.max_range > 0)) return Error{"render: max_range must be > 0"};
  if (!(o.exposure > 0)) return Error{"render: exposure must be > 0"};
  if (!(o.noise.full_well > 0)) return Error{"render: full_well must be > 0"};
  if (!(o.noise.read_noise_dn >= 0)) return Error{"render: read noise must be >= 0"};
  return ok_status();
}

Status check_renderable(const CameraDescription& camera, const std::string& source) {
  if (Status s = validate_camera_description(camera, source); !s) return s;
  if (!camera.T_head_camera || !camera.T_base_head) {
    return Error{source +
                 ": T_head_camera and T_base_head are needed to place the rendered views (missing: " +
                 (camera.T_head_camera ? "T_base_head"
                  : camera.T_base_head ? "T_head_camera"
                                       : "both") +
                 ")"};
  }
  if (camera.sensor_bytes.size() != 3) {
    return Error{source + ": sensor_bytes: the renderer writes RGB8 frames, which need 3 entries, found " +
                 std::to_string(camera.sensor_bytes.size())};
  }
  if (camera.image_size.width % 2 != 0 || camera.image_size.height % 2 != 0) {
    return Error{source + ": image_size: width and height must be even (a Bayer tile is 2x2)"};
  }
  return ok_status();
}

Result<std::unique_ptr<WorldRenderer>> WorldRenderer::create(const World& world,
                                                             const CameraDescription& camera,
                                                             const RenderOptions& options, std::uint64_t seed,
                                                             const std::string& source) {
  if (Status s = check_render_options(options); !s) return s.error();
  if (Status s = check_renderable(camera, source); !s) return s.error();
  std::unique_ptr<WorldRenderer> r(new WorldRenderer(world, camera, options, seed));
  auto t1 = build_ray_table(camera.image_size, camera.K1, camera.D1);
  if (!t1) return Error{source + ": K1/D1: " + t1.error().message};
  auto t2 = build_ray_table(camera.image_size, camera.K2, camera.D2);
  if (!t2) return Error{source + ": K2/D2: " + t2.error().message};
  r->tables_ = {std::move(*t1), std::move(*t2)};
  for (int i = 0; i < 2; ++i) r->border_rays_[i] = border_of(r->tables_[i]);
  for (int i = 0; i < 3; ++i) {
    const auto byte = std::find(camera.sensor_bytes.begin(), camera.sensor_bytes.end(), r->rig_[i].sensor);
    if (byte == camera.sensor_bytes.end()) {
      return Error{source + ": sensor_bytes does not name the " + std::string(to_string(r->rig_[i].sensor)) +
                   " sensor"};
    }
    r->byte_of_rig_[i] = static_cast<int>(byte - camera.sensor_bytes.begin());
  }
  return r;
}

WorldRenderer::WorldRenderer(const World& world, const CameraDescription& camera,
                             const RenderOptions& options, std::uint64_t seed)
    : camera_(camera), options_(options), seed_(seed), shader_(world, seed), rig_(rig_sensors(camera)) {}

RawFrameLayout WorldRenderer::layout() const {
  RawFrameLayout l;
  l.coding = ColourCoding::kRgb8;
  l.width = camera_.image_size.width;
  l.height = camera_.image_size.height;
  for (int i = 0; i < 3; ++i) l.sensors.byte_to_sensor[i] = camera_.sensor_bytes[i];
  return l;
}

Eigen::Isometry3d WorldRenderer::world_from_camera1(const ViewRequest& request) const {
  return world_from_base(request.pose) * base_from_camera(camera_, request.pan, request.tilt);
}

RenderedView WorldRenderer::render(const ViewRequest& request) const {
  RenderedView view;
  view.raw.assign(expected_frame_bytes(layout()), 0);
  if (request.labels) view.labels = cv::Mat(camera_.image_size, CV_8UC1, cv::Scalar(0));
  if (request.clean_image) view.clean = cv::Mat(camera_.image_size, CV_8UC3, cv::Scalar::all(0));
  render_views(request, view.raw, request.labels ? &view.labels : nullptr,
               request.clean_image ? &view.clean : nullptr);
  return view;
}

void WorldRenderer::render_raw(const ViewRequest& request, std::span<std::uint8_t> raw) const {
  render_views(request, raw.first(expected_frame_bytes(layout())), nullptr, nullptr);
}

void WorldRenderer::render_views(const ViewRequest& request, std::span<std::uint8_t> raw, cv::Mat* labels,
                                 cv::Mat* clean) const {
  const Lighting light = lighting_for_scan(seed_, request.scan);
  const Eigen::Isometry3d camera1 = world_from_camera1(request);
  const auto seed32 = static_cast<std::uint32_t>(seed_ ^ (seed_ >> 32));
  for (int i = 0; i < 3; ++i) {
    SensorTarget target;
    target.byte = byte_of_rig_[i];
    if (i == 0) {
      target.labels = labels;
      target.clean = clean;
    }
    const std::uint32_t stream = hash_ints(static_cast<std::int32_t>(request.scan), request.view, i, seed32);
    render_sensor(rig_[i], camera1 * rig_[i].camera1_from_sensor, light, stream, target, raw);
  }
}

void WorldRenderer::render_sensor(const RigSensor& sensor, const Eigen::Isometry3d& world_from_sensor,
                                  const Lighting& light, std::uint32_t noise_stream,
                                  const SensorTarget& target, std::span<std::uint8_t> raw) const {
  const int table_index = sensor.camera1_intrinsics ? 0 : 1;
  const RayTable& table = tables_[table_index];
  const Eigen::Matrix3f rotation = world_from_sensor.linear().cast<float>();
  const Eigen::Vector3d origin = world_from_sensor.translation();
  const ViewIntersector scene(shader_.walls(), shader_.trees(), origin,
                              azimuth_range(border_rays_[table_index], rotation, kAzimuthMargin),
                              options_.max_range);
  const float scale = static_cast<float>(255.0 * options_.exposure);
  const BayerTile tile = camera_.bayer;
  const int width = table.width;

  cv::parallel_for_(cv::Range(0, table.height), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      std::uint8_t* out = raw.data() + static_cast<std::size_t>(y) * width * 3 + target.byte;
      auto* labels = target.labels ? target.labels->ptr<std::uint8_t>(y) : nullptr;
      auto* clean = target.clean ? target.clean->ptr<cv::Vec3b>(y) : nullptr;
      for (int x = 0; x < width; ++x) {
        const Eigen::Vector3f d = rotation * table.at(x, y);
        const SceneHit hit = scene.intersect(d);
        const cv::Vec3f radiance = shader_.shade(hit, origin, d, table.angular_footprint, light) * scale;
        out[static_cast<std::size_t>(x) * 3] =
            sample_sensor(radiance[bayer_channel(tile, x, y)], options_.noise, x, y, noise_stream);
        if (labels) labels[x] = static_cast<std::uint8_t>(shader_.label(hit));
        if (clean)
          clean[x] = cv::Vec3b(cv::saturate_cast<std::uint8_t>(radiance[0]),
                               cv::saturate_cast<std::uint8_t>(radiance[1]),
                               cv::saturate_cast<std::uint8_t>(radiance[2]));
      }
    }
  });
}

}  // namespace lineloc::sim
