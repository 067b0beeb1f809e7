// `lineloc sim --frames` at the library level: frames/, frames.txt and camera.yaml are written and load
// back through load_session; labels pair with the frames; bad camera descriptions are clear errors.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/camera/raw_frame_file.hpp"
#include "core/session/session.hpp"
#include "sim/session/session_output.hpp"
#include "sim/session/simulated_session.hpp"
#include "sim/world/block_map.hpp"
#include "tests/unit/sim/render_test_support.hpp"

namespace lineloc::sim {
namespace {
namespace fs = std::filesystem;

fs::path temp_path(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("lineloc_render_" + name + "_" + std::to_string(::getpid()));
}

SimOptions frame_options() {
  SimOptions o;
  o.seed = 4;
  o.drive.scans = 2;
  o.scan.rays = 600;
  o.frames.enabled = true;
  o.frames.camera = render_test::sim_camera(0.125);  // 160 x 120: the layout, not the detail, is under test
  o.frames.labels = true;
  return o;
}

TEST(RenderSession, FramesIndexAndCameraAreWrittenAndLoad) {
  const fs::path out = temp_path("frames");
  fs::remove_all(out);
  const SimOptions o = frame_options();
  auto session = plan_session(make_block_map({}), o);
  ASSERT_TRUE(session) << session.error().message;
  auto written = write_simulated_session(*session, out, false);
  ASSERT_TRUE(written) << written.error().message;
  EXPECT_EQ(written->frames, 12u);

  auto loaded = load_session(out);
  ASSERT_TRUE(loaded) << loaded.error().message;
  ASSERT_EQ(loaded->frames.size(), 12u);
  ASSERT_TRUE(loaded->camera_yaml);
  auto camera = read_camera_description(*loaded->camera_yaml);
  ASSERT_TRUE(camera) << camera.error().message;
  EXPECT_EQ(camera->image_size, o.frames.camera->image_size);
  EXPECT_TRUE(camera->T_head_camera && camera->T_base_head);

  for (std::size_t i = 0; i < loaded->frames.size(); ++i) {
    const FrameEntry& f = loaded->frames[i];
    EXPECT_EQ(f.scan, static_cast<int>(i / 6));
    EXPECT_EQ(f.view, static_cast<int>(i % 6));
    // Measured angles: the pan stop and the tilt plus a little encoder noise, not exactly them.
    EXPECT_NEAR(f.pan_deg, 60.0 * f.view, 0.2);
    EXPECT_NEAR(f.tilt_deg, 20.0, 0.2);
    EXPECT_NE(f.pan_deg, 60.0 * f.view);
    // The views lie within the scan's standing time around its stamp.
    EXPECT_NEAR(f.t, loaded->scans[static_cast<std::size_t>(f.scan)].t, 0.5 * o.drive.stand_time);
    auto raw = read_raw_frame_file(f.image);
    ASSERT_TRUE(raw) << raw.error().message;
    EXPECT_EQ(raw->header.coding, ColourCoding::kRgb8);
    EXPECT_EQ(raw->header.width, 160);
    EXPECT_EQ(raw->header.height, 120);
    const fs::path label = out / "labels" / (f.image.stem().string() + ".png");
    const cv::Mat l = cv::imread(label.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(l.empty()) << label;
    EXPECT_EQ(l.type(), CV_8UC1);
    EXPECT_EQ(l.size(), cv::Size(160, 120));
  }
  // Scans keep their point clouds (DESIGN.md §5: --from frames|scans chooses).
  EXPECT_TRUE(loaded->scans[0].ply);
  fs::remove_all(out);
}

TEST(RenderSession, CameraWithoutExtrinsicsIsAClearError) {
  CameraDescription camera = render_test::sim_camera(0.125);
  camera.T_head_camera.reset();
  const World world = render_test::wall_world(10.0);
  auto r = WorldRenderer::create(world, camera, {}, 1, "calib_only.yaml");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("calib_only.yaml"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("T_head_camera"), std::string::npos) << r.error().message;

  SimOptions o = frame_options();
  o.frames.camera = camera;
  o.frames.camera_source = "calib_only.yaml";
  auto session = plan_session(make_block_map({}), o);
  ASSERT_TRUE(session);
  const fs::path out = temp_path("no_extrinsics");
  fs::remove_all(out);
  auto written = write_simulated_session(*session, out, false);
  ASSERT_FALSE(written);
  EXPECT_NE(written.error().message.find("T_head_camera"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));  // nothing half-written left behind
}

TEST(RenderSession, MissingCameraIsAClearError) {
  auto camera = read_camera_description("/no/such/camera.yaml");
  ASSERT_FALSE(camera);
  EXPECT_NE(camera.error().message.find("/no/such/camera.yaml"), std::string::npos);
  SimOptions o = frame_options();
  o.frames.camera.reset();
  const Status s = check_sim_options(o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("camera"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::sim
