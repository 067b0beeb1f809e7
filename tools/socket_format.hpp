// Human-readable renderings of protocol v1 messages for the `lineloc` socket commands: positions in metres,
// angles and their sigmas in degrees, position sigmas in centimetres.
#pragma once

#include <string>

#include "core/protocol/messages.hpp"

namespace lineloc::tools {

// One line, e.g. "x 12.345 m  y -3.210 m  theta 45.0 deg  sigma 12.0 cm, 8.0 cm, 1.5 deg  scan  converged
// seq 42  particles 1000  neff 500".
std::string format_pose(const protocol::PoseMessage& pose);
// v1.1, one line each, e.g. "particles scan 12: 2000 of 5000 sent  mean x 1.234 m  y 2.345 m  spread 0.120 m"
// and "grid scan 12: 201 x 201 px, 0.40 m/px, png 3456 bytes  at x 1.234 m  y 2.345 m  theta 45.0 deg".
std::string format_particles(const protocol::ParticlesMessage& particles);
std::string format_grid(const protocol::GridMessage& grid);
// A few lines: the overall state, a table of drivers, then the queues, the server counters and notes.
std::string format_status(const protocol::StatusMessage& status);

}  // namespace lineloc::tools
