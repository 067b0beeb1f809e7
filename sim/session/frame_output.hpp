// The rendered image part of a simulated session (DESIGN.md §5): frames/NNNN_V.ppm (raw RGB8 XB3 frames),
// frames.txt ("t scan view pan_deg tilt_deg path"), camera.yaml (the description they were rendered
// with), and on request labels/NNNN_V.png (CamVid classes of camera 1) and images/NNNN_V.png (its clean
// BGR image), named alike so `lineloc train-classifier --images images --labels labels` can pair them.
#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include "core/common/result.hpp"
#include "core/session/session.hpp"
#include "sim/render/world_renderer.hpp"
#include "sim/session/simulated_session.hpp"

namespace lineloc::sim {

class FrameOutput {
 public:
  // Builds the renderer (ray tables, styles, ground grid) for the session's world and camera.
  static Result<FrameOutput> create(const SimulatedSession& session, const std::filesystem::path& dir);

  // Renders and writes the views of `scan`; views are stamped evenly over the scan's standing time.
  Status write_scan(std::size_t scan);

  // frames.txt and camera.yaml, after the last scan.
  Status finish() const;

  std::size_t frames_written() const { return frames_.size(); }

 private:
  FrameOutput(const SimulatedSession& session, std::filesystem::path dir,
              std::unique_ptr<WorldRenderer> renderer)
      : session_(&session), dir_(std::move(dir)), renderer_(std::move(renderer)) {}

  const SimulatedSession* session_;
  std::filesystem::path dir_;
  std::unique_ptr<WorldRenderer> renderer_;
  std::vector<FrameEntry> frames_;
};

}  // namespace lineloc::sim
