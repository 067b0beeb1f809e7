# Each fuzzer compiles only the pure codec sources it exercises (no I/O, no libraries beyond core headers),
# so the fuzz build stays small: lineloc_add_fuzzer(NAME SOURCES...) with sources relative to the repo root.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LINELOC_FUZZ needs clang++ (libFuzzer)")
endif()
function(lineloc_add_fuzzer name)
  list(TRANSFORM ARGN PREPEND "${PROJECT_SOURCE_DIR}/")
  add_executable(${name} ${name}.cpp ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen)
endfunction()

lineloc_add_fuzzer(biclops_reply_fuzz drivers/biclops/reply_parser.cpp drivers/biclops/packet.cpp
                   drivers/biclops/protocol.cpp)
lineloc_add_fuzzer(can_decoder_fuzz drivers/can_odometry/can_frame_layout.cpp drivers/can_odometry/can_error_frame.cpp
                   drivers/can_odometry/tick_integrator.cpp core/geometry/arc_odometry.cpp)
lineloc_add_fuzzer(protocol_request_fuzz core/protocol/request_parser.cpp core/protocol/json_fields.cpp
                   core/protocol/encode.cpp core/protocol/server_line_parser.cpp)
target_link_libraries(protocol_request_fuzz PRIVATE nlohmann_json::nlohmann_json)
