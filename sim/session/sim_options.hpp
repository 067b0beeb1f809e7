// Everything `lineloc sim` can vary, with the defaults of a realistic session (DESIGN.md §4: six views at
// tilt 20 deg, ~20k rays per scan, stereo noise, trees, an imperfect classifier, a map a little off).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/camera/camera_description.hpp"

#include "core/common/result.hpp"
#include "sim/map_errors/map_errors.hpp"
#include "sim/render/world_renderer.hpp"
#include "sim/route/route_planner.hpp"
#include "sim/scan/classifier_model.hpp"
#include "sim/scan/scan_simulator.hpp"
#include "sim/session/drive_run.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

// Rendered raw frames (`lineloc sim --frames`): per scan one view per pan stop of ScanOptions at its tilt,
// from the true pose, with the pan-tilt's measured angles (true + encoder noise) in frames.txt.
struct FrameOptions {
  bool enabled = false;
  std::optional<CameraDescription> camera;    // required when enabled
  std::string camera_source = "camera.yaml";  // names the description in messages
  bool labels = false;                        // labels/NNNN_V.png: CamVid classes of camera 1
  bool debug_images = false;                  // images/NNNN_V.png: the clean BGR image of camera 1
  double encoder_sigma_deg = 0.02;            // measured = true + N(0, sigma) per axis and view
  RenderOptions render;
};

struct SimOptions {
  std::uint64_t seed = 1;
  WorldOptions world;
  RouteOptions route;
  DriveOptions drive;
  ScanOptions scan;
  ClassifierOptions classifier;
  MapErrorOptions map_errors;
  bool global = false;           // no initial_pose in session.yaml (global localization)
  double initial_sigma = 5.0;    // metres: the initial pose is the true start plus N(0, sigma) per axis
  bool write_classifier = true;  // false: PLYs without the building field
  FrameOptions frames;
};

Status check_sim_options(const SimOptions& options);

}  // namespace lineloc::sim
