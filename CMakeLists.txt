cmake_minimum_required(VERSION 3.25)
project(lineloc VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
include(GNUInstallDirs)  # the installed layout (cmake/install_rules.cmake) and the installed data folder

option(LINELOC_WERROR "Treat warnings as errors" OFF)
set(LINELOC_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
option(LINELOC_BUILD_BENCH "Build Google Benchmark programs" ON)
# Unity build: each target compiles its sources in batches of 8, so the heavy headers (OpenCV, Eigen,
# libosmium, nlohmann-json, CLI11) are parsed and their templates instantiated once per batch, not once per
# file: about a third of the compile time from clean, and CI builds the tree three times. Sources therefore
# keep file-local names unique (tools/exit_codes.hpp, tests/unit/support/). Turn it off for a tight
# edit-compile loop on one file.
option(LINELOC_UNITY_BUILD "Compile each target's sources in batches of 8" ON)
if(LINELOC_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Wnon-virtual-dtor)
# -Wshadow=local is GCC's spelling; clang (the fuzz build) has no local-only variant, so it gets -Wshadow.
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> $<$<CXX_COMPILER_ID:Clang>:-Wshadow>)
if(LINELOC_WERROR)
  add_compile_options(-Werror)
endif()
if(LINELOC_SANITIZE)
  add_compile_options(-fsanitize=${LINELOC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${LINELOC_SANITIZE})
  # GCC 12's -Wmaybe-uninitialized misfires on instrumented code (inside std::regex's std::function at -O1
  # under ASan); the plain optimized build keeps the warning.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
if(CMAKE_BUILD_TYPE MATCHES "Rel")
  add_compile_options(-O2)
endif()
# Debug information in the optimized builds: line tables and function names (-g1) are what a backtrace, perf
# and a sanitizer report need, and cost a third less compile time than full -g (measured on estimate.cpp,
# suite_command.cpp and osm_import.cpp). -DLINELOC_DEBUG_INFO=2 gives gdb the local variables too.
set(LINELOC_DEBUG_INFO "1" CACHE STRING "Debug information level (-gN) of the RelWithDebInfo build")
if(CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
  add_compile_options(-g${LINELOC_DEBUG_INFO})
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d ml ximgproc)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(BZip2 REQUIRED)
find_package(EXPAT REQUIRED)
find_package(Threads REQUIRED)
find_path(OSMIUM_INCLUDE_DIR osmium/osm.hpp REQUIRED)
# Device libraries for drivers/ only (DESIGN.md §1: core/ never sees them).
find_package(PkgConfig REQUIRED)
pkg_check_modules(DC1394 REQUIRED IMPORTED_TARGET libdc1394-2)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
# cpp-httplib for `lineloc ui` (tools/ui/) only. Debian builds it as a small shared library whose flags
# (OpenSSL, zlib, brotli support) change the header's types, so its pkg-config flags are used as they are.
find_path(HTTPLIB_INCLUDE_DIR httplib.h REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

include_directories(${PROJECT_SOURCE_DIR})

# core/: pure algorithms and data types (DESIGN.md §1).
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(lineloc_core STATIC ${CORE_SOURCES})
target_include_directories(lineloc_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS} ${OSMIUM_INCLUDE_DIR})
target_link_libraries(lineloc_core PUBLIC Eigen3::Eigen ${OpenCV_LIBS} yaml-cpp nlohmann_json::nlohmann_json
                      ZLIB::ZLIB BZip2::BZip2 EXPAT::EXPAT)

# sim/: the simulated world. Depends on core only.
file(GLOB_RECURSE SIM_SOURCES CONFIGURE_DEPENDS sim/*.cpp)
add_library(lineloc_sim STATIC ${SIM_SOURCES})
target_link_libraries(lineloc_sim PUBLIC lineloc_core)

# drivers/: device drivers, each a pure codec plus a thin I/O shell. Depends on core only.
file(GLOB_RECURSE DRIVER_SOURCES CONFIGURE_DEPENDS drivers/*.cpp)
list(FILTER DRIVER_SOURCES EXCLUDE REGEX ".*/drivers/sim/.*")
add_library(lineloc_drivers STATIC ${DRIVER_SOURCES})
target_link_libraries(lineloc_drivers PUBLIC lineloc_core PkgConfig::DC1394 PkgConfig::LIBUSB Threads::Threads)

# drivers/sim/: simulated devices that speak the real protocols (pty, unix sockets). Depends on sim and core.
file(GLOB_RECURSE DRIVER_SIM_SOURCES CONFIGURE_DEPENDS drivers/sim/*.cpp)
if(DRIVER_SIM_SOURCES)
  add_library(lineloc_drivers_sim STATIC ${DRIVER_SIM_SOURCES})
  target_link_libraries(lineloc_drivers_sim PUBLIC lineloc_drivers lineloc_sim lineloc_core Threads::Threads)
else()
  add_library(lineloc_drivers_sim INTERFACE)
  target_link_libraries(lineloc_drivers_sim INTERFACE lineloc_drivers lineloc_sim lineloc_core)
endif()

# tools/: the `lineloc` command. Everything but main.cpp goes in a library the tests link too.
file(GLOB_RECURSE TOOLS_SOURCES CONFIGURE_DEPENDS tools/*.cpp)
list(FILTER TOOLS_SOURCES EXCLUDE REGEX ".*/tools/main\\.cpp$")
add_library(lineloc_tools STATIC ${TOOLS_SOURCES})
target_link_libraries(lineloc_tools PUBLIC lineloc_drivers_sim lineloc_drivers lineloc_sim lineloc_core CLI11::CLI11
                      Threads::Threads)
target_link_libraries(lineloc_tools PRIVATE PkgConfig::HTTPLIB)
target_compile_definitions(lineloc_tools PUBLIC LINELOC_VERSION="${PROJECT_VERSION}"
                           LINELOC_SOURCE_CONFIG="${PROJECT_SOURCE_DIR}/config"
                           LINELOC_SOURCE_UI="${PROJECT_SOURCE_DIR}/ui")
# The installed data folder, for binaries run away from this source tree (tools/default_paths.hpp). On this one
# file only, so that a change of CMAKE_INSTALL_PREFIX recompiles one file.
set_property(SOURCE tools/default_paths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             LINELOC_INSTALLED_DATA="${CMAKE_INSTALL_FULL_DATADIR}/lineloc")
add_executable(lineloc tools/main.cpp)
target_link_libraries(lineloc PRIVATE lineloc_tools)

# daemon/: linelocd, the only place with threads, queues, sockets, signals and systemd (DESIGN.md §1, §2).
# Everything but main.cpp goes in a library the daemon tests link too.
pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
find_package(spdlog REQUIRED)
file(GLOB_RECURSE DAEMON_SOURCES CONFIGURE_DEPENDS daemon/*.cpp)
list(FILTER DAEMON_SOURCES EXCLUDE REGEX ".*/daemon/main\\.cpp$")
if(DAEMON_SOURCES)
  add_library(lineloc_daemon STATIC ${DAEMON_SOURCES})
  target_link_libraries(lineloc_daemon PUBLIC lineloc_drivers_sim lineloc_drivers lineloc_sim lineloc_core
                        spdlog::spdlog PkgConfig::SYSTEMD Threads::Threads)
  target_compile_definitions(lineloc_daemon PUBLIC LINELOC_DAEMON_VERSION="${PROJECT_VERSION}"
                             LINELOC_DAEMON_SOURCE_CONFIG="${PROJECT_SOURCE_DIR}/config")
  # Where relative config paths resolve once installed (after the config file's folder).
  target_compile_definitions(lineloc_daemon PRIVATE
                             LINELOC_DAEMON_INSTALLED_DATA="${CMAKE_INSTALL_FULL_DATADIR}/lineloc")
  if(EXISTS ${PROJECT_SOURCE_DIR}/daemon/main.cpp)
    add_executable(linelocd daemon/main.cpp)
    target_link_libraries(linelocd PRIVATE lineloc_daemon)
  endif()
endif()

# Install rules and the .deb (`cpack` in the build folder; scripts/package.sh builds and checks it).
include(cmake/install_rules.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# libFuzzer targets (tests/fuzz/): a separate clang build, `cmake -DLINELOC_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++`;
# scripts/fuzz.sh builds and runs each for a time budget.
option(LINELOC_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(LINELOC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(LINELOC_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
