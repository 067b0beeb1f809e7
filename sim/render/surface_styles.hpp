// The look of each object of the world, drawn once per session from the seed: facade materials and window
// grids per building (and per free wall), leaf and bark colours per tree. Styles hold parameters only; the
// albedo functions of surface_albedo.hpp turn them into colours at surface points.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace lineloc::sim {

enum class FacadeMaterial : std::uint8_t { kConcrete, kBrick, kConcretePanels, kPlaster };

struct FacadeStyle {
  FacadeMaterial material = FacadeMaterial::kConcrete;
  cv::Vec3f wall{0.55f, 0.55f, 0.55f};  // albedo, linear BGR
  cv::Vec3f trim{0.3f, 0.3f, 0.3f};     // window frames, panel joints, mortar
  cv::Vec3f glass{0.22f, 0.16f, 0.12f};
  bool windows = true;
  float floor_height = 3.2f;   // metres per storey
  float window_pitch = 2.8f;   // metres between window centres along the wall
  float window_width = 1.4f;   // metres
  float window_height = 1.6f;  // metres
  float sill = 0.9f;           // metres from the storey's floor to the window's bottom
  float lit_fraction = 0.15f;  // windows lit from inside (or bright curtains)
  float stain = 0.15f;         // contrast of the weathering stains
  std::uint32_t seed = 0;      // for per-window and per-brick variety
};

struct TreeStyle {
  cv::Vec3f leaf_light{0.20f, 0.45f, 0.30f};
  cv::Vec3f leaf_dark{0.06f, 0.16f, 0.10f};
  cv::Vec3f bark{0.16f, 0.22f, 0.28f};
  float cluster_frequency = 1.6f;  // leaf clusters per metre
  float gap_threshold = -0.2f;     // noise below this is a gap into the dark crown interior
  std::uint32_t seed = 0;
};

// Stream ("render/facade", building): material, colours and window grid of building `building`.
FacadeStyle make_facade_style(std::uint64_t seed, int building);
// Stream ("render/free_wall", index): a fence or garden wall, without windows.
FacadeStyle make_free_wall_style(std::uint64_t seed, int index);
// Stream ("render/tree", tree): green, olive or autumn-brown foliage and grey-brown bark.
TreeStyle make_tree_style(std::uint64_t seed, int tree);

}  // namespace lineloc::sim
