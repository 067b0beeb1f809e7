// Synthetic maps for tests and experiments: a regular grid of rectangular building blocks separated by
// streets, the simplest city there is (and, through its repetition, a hard one to localize in).
#pragma once

#include "core/map/line_map.hpp"

namespace lineloc::sim {

struct BlockMapSpec {
  int blocks_x = 4;
  int blocks_y = 4;
  double block_width = 30.0;   // metres along x
  double block_depth = 20.0;   // metres along y
  double street_width = 15.0;  // metres between blocks, and around the grid
  double height = 0;           // > 0: every block has this height; 0: none given (the simulator draws one)
};

// Blocks with ids "block/<ix>,<iy>", counter-clockwise rings, the lower-left block's corner at
// (street_width, street_width); a street's width of free space surrounds the grid, closed by four
// free segments along the outer edge so the map's extent includes that street.
LineMap make_block_map(const BlockMapSpec& spec);

}  // namespace lineloc::sim
