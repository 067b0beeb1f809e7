find_package(GTest REQUIRED)
include(GoogleTest)

# The driver tests (tests/unit/drivers/, plus tests/unit/support/) compile once, into an object library that
# two binaries link: unit_tests (every unit test, label unit) and driver_tests (only these, label drivers,
# names prefixed "drivers."), which needs no tools/ and so is what the TSan build compiles (.ci/run).
file(GLOB DRIVER_TEST_SOURCES CONFIGURE_DEPENDS unit/drivers/*_test.cpp)
file(GLOB UNIT_SUPPORT_SOURCES CONFIGURE_DEPENDS unit/support/*.cpp)  # e.g. the one counting operator new
add_library(driver_test_objects OBJECT ${DRIVER_TEST_SOURCES} ${UNIT_SUPPORT_SOURCES})
target_link_libraries(driver_test_objects PUBLIC lineloc_drivers_sim lineloc_drivers GTest::gtest)
# The simulated robot's tests render with the shipped simulated camera (config/cameras/xb3_sim.yaml).
target_compile_definitions(driver_test_objects PRIVATE LINELOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
add_executable(driver_tests $<TARGET_OBJECTS:driver_test_objects>)
target_link_libraries(driver_tests PRIVATE lineloc_drivers_sim lineloc_drivers GTest::gtest GTest::gtest_main)
gtest_discover_tests(driver_tests TEST_PREFIX "drivers." PROPERTIES LABELS drivers DISCOVERY_TIMEOUT 120)

# The daemon's tests (tests/unit/daemon/): threads, queues and sockets, so a binary of their own (label
# daemon, names prefixed "daemon.") that the ASan and TSan builds compile without tools/.
file(GLOB_RECURSE DAEMON_TEST_SOURCES CONFIGURE_DEPENDS unit/daemon/*_test.cpp)
if(DAEMON_TEST_SOURCES AND TARGET lineloc_daemon)
  add_executable(daemon_tests ${DAEMON_TEST_SOURCES} ${UNIT_SUPPORT_SOURCES})
  target_link_libraries(daemon_tests PRIVATE lineloc_daemon GTest::gtest GTest::gtest_main)
  target_compile_definitions(daemon_tests PRIVATE LINELOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                             LINELOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(daemon_tests TEST_PREFIX "daemon." PROPERTIES LABELS daemon DISCOVERY_TIMEOUT 120)
endif()

# One unit-test binary: every tests/unit/**/*_test.cpp.
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*_test.cpp)
list(REMOVE_ITEM UNIT_TEST_SOURCES ${DRIVER_TEST_SOURCES})  # they come from driver_test_objects
list(FILTER UNIT_TEST_SOURCES EXCLUDE REGEX "/unit/daemon/")  # daemon_tests has them (they need lineloc_daemon)
add_executable(unit_tests ${UNIT_TEST_SOURCES} $<TARGET_OBJECTS:driver_test_objects>)
target_link_libraries(unit_tests PRIVATE lineloc_tools GTest::gtest GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE LINELOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                           LINELOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)

# CLI-level tests: shell scripts that drive the real `lineloc` binary (bad inputs, end-to-end runs).
file(GLOB CLI_TEST_SCRIPTS CONFIGURE_DEPENDS cli/*.sh)
foreach(script ${CLI_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:lineloc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
endforeach()

# Integration tests (tests/integration/*.sh): the real linelocd and lineloc binaries with the simulated
# devices over real fds and the real socket. Arguments: linelocd, lineloc, the source folder.
file(GLOB INTEGRATION_TEST_SCRIPTS CONFIGURE_DEPENDS integration/*.sh)
foreach(script ${INTEGRATION_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME integration.${name} COMMAND bash ${script} $<TARGET_FILE:linelocd> $<TARGET_FILE:lineloc>
           ${PROJECT_SOURCE_DIR})
  set_tests_properties(integration.${name} PROPERTIES LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 900)
endforeach()
if(TEST integration.replay_soak)
  # The suite's soak is a guard (3 loops of a 50-scan session: the first after the warm-up against the
  # last); the 1000-scan acceptance run is
  # `bash tests/integration/replay_soak.sh build/linelocd build/lineloc .` (BENCHMARKS.md).
  set_tests_properties(integration.replay_soak PROPERTIES ENVIRONMENT "SCANS=150")
endif()
foreach(real_time integration.sim_route integration.sim_faults integration.record_replay integration.socket_service)
  if(TEST ${real_time})
    # Real time: the route's stand times must hold a six-view sweep with renders, and socket_service judges
    # every POSE's delay against a 10 ms bound, so nothing runs beside them (a CI run with replay_soak and
    # record_replay beside socket_service saw 36 of 13868 POSE lines 10-12 ms late).
    set_tests_properties(${real_time} PROPERTIES RUN_SERIAL TRUE)
  endif()
endforeach()

# Acceptance runs (many simulated sessions): label "replay"; slow, run by the README's test command too.
file(GLOB ACCEPT_SCRIPTS CONFIGURE_DEPENDS replay/*.sh)
foreach(script ${ACCEPT_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME replay.${name} COMMAND bash ${script} $<TARGET_FILE:lineloc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(replay.${name} PROPERTIES LABELS replay SKIP_RETURN_CODE 77 TIMEOUT 3000)
endforeach()

# End-to-end tests of the browser UI (tests/e2e/run.sh): headless Debian chromium driven by playwright-core
# (npm, tests/e2e/package-lock.json) against the real `lineloc ui`, and a simulated linelocd for the live view.
# Label e2e; skipped (77) without chromium or node. Writes docs/ui_editor.png, docs/ui_live.png and
# build/e2e/frame_times.json.
add_test(NAME e2e.ui COMMAND bash ${PROJECT_SOURCE_DIR}/tests/e2e/run.sh $<TARGET_FILE:linelocd> $<TARGET_FILE:lineloc>
         ${PROJECT_SOURCE_DIR})
set_tests_properties(e2e.ui PROPERTIES LABELS e2e SKIP_RETURN_CODE 77 TIMEOUT 1200 RUN_SERIAL TRUE)
