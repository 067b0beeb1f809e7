find_package(GTest REQUIRED)
include(GoogleTest)

# One unit-test binary: every tests/unit/**/*_test.cpp.
file(GLOB_RECURSE UNIT_TEST_SOURCES CONFIGURE_DEPENDS unit/*_test.cpp)
file(GLOB UNIT_SUPPORT_SOURCES CONFIGURE_DEPENDS unit/support/*.cpp)  # e.g. the one counting operator new
if(UNIT_TEST_SOURCES)
  add_executable(unit_tests ${UNIT_TEST_SOURCES} ${UNIT_SUPPORT_SOURCES})
  target_link_libraries(unit_tests PRIVATE lineloc_tools GTest::gtest GTest::gtest_main)
  target_compile_definitions(unit_tests PRIVATE LINELOC_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data"
                             LINELOC_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  gtest_discover_tests(unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)
endif()

# CLI-level tests: shell scripts that drive the real `lineloc` binary (bad inputs, end-to-end runs).
file(GLOB CLI_TEST_SCRIPTS CONFIGURE_DEPENDS cli/*.sh)
foreach(script ${CLI_TEST_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:lineloc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${name} PROPERTIES LABELS integration SKIP_RETURN_CODE 77)
endforeach()

# Acceptance runs (many simulated sessions): label "replay"; slow, run by the README's test command too.
file(GLOB ACCEPT_SCRIPTS CONFIGURE_DEPENDS replay/*.sh)
foreach(script ${ACCEPT_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME replay.${name} COMMAND bash ${script} $<TARGET_FILE:lineloc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(replay.${name} PROPERTIES LABELS replay SKIP_RETURN_CODE 77 TIMEOUT 3000)
endforeach()
