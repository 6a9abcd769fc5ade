find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(plugin_fixtures)
file(GLOB_RECURSE GAITAPP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(gaitapp_tests ${GAITAPP_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp
  ${PROJECT_SOURCE_DIR}/app/plugins_command.cpp)
target_link_libraries(gaitapp_tests PRIVATE gaitapp_builtins gaitapp_core GTest::gtest GTest::gtest_main
  tinyxml2::tinyxml2)
target_include_directories(gaitapp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gaitapp_tests PRIVATE
  GAITAPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITAPP_BINARY_DIR="${PROJECT_BINARY_DIR}"
  GAITAPP_FIXTURE_GOOD_DIR="${GAITAPP_FIXTURE_GOOD_DIR}"
  GAITAPP_FIXTURE_BAD_DIR="${GAITAPP_FIXTURE_BAD_DIR}")
add_dependencies(gaitapp_tests ${GAITAPP_PLUGIN_FIXTURES} gaitapp)
gtest_discover_tests(gaitapp_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "GAITAPP_EXE=$<TARGET_FILE:gaitapp>")

# SUNDIALS isolation (core/CMakeLists.txt): CVODE must keep working when libSimTKmath, which
# exports SUNDIALS-2-era N_V* functions of its own, is first in the loader's search order.
add_test(NAME WholeBodyIk.CvodeIsolatedFromSimTKmathNVector
  COMMAND gaitapp_tests --gtest_filter=WholeBodyIkTest.FollowsSyntheticWalkingTargets)
set_tests_properties(WholeBodyIk.CvodeIsolatedFromSimTKmathNVector PROPERTIES
  ENVIRONMENT "LD_PRELOAD=$<TARGET_FILE:SimTKmath>;ASAN_OPTIONS=verify_asan_link_order=0"
  PASS_REGULAR_EXPRESSION "\\[  PASSED  \\] 1 test")

# The plugin SDK end to end: install into a temporary prefix, build examples/plugins out
# of tree against it, then load the result (unit tests and the installed gaitapp).
add_test(NAME sdk.example_plugin_out_of_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk/example_plugin_out_of_tree.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:gaitapp_tests>)
set_tests_properties(sdk.example_plugin_out_of_tree PROPERTIES TIMEOUT 120)
