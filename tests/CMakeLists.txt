find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(plugin_fixtures)
file(GLOB_RECURSE GAITAPP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# A developer's subset (e.g. -DGAITAPP_TEST_SOURCES_REGEX="core/study/|app/study"): only the test
# files whose path matches are built. Empty (the default, CI): all of them.
set(GAITAPP_TEST_SOURCES_REGEX "" CACHE STRING "build only the test files whose path matches (empty: all)")
if(GAITAPP_TEST_SOURCES_REGEX)
  list(FILTER GAITAPP_TEST_SOURCES INCLUDE REGEX "${GAITAPP_TEST_SOURCES_REGEX}")
endif()
add_executable(gaitapp_tests ${GAITAPP_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/example_study.cpp
  ${PROJECT_SOURCE_DIR}/app/plugins_command.cpp)
target_link_libraries(gaitapp_tests PRIVATE gaitapp_builtins gaitapp_core gaitapp_report GTest::gtest GTest::gtest_main
  tinyxml2::tinyxml2 ZLIB::ZLIB)  # zlib: the .vtp fixtures (tests/core/render/vtp_fixture.h)
target_include_directories(gaitapp_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The tree's absolute paths, only on the files that use them (on every test source they made
# each worktree's objects differ for ccache). Elsewhere: test::sourceDir() (test_support.h).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/run_tool_command_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/app/gmed_study_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/plugins_command_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/plugin/plugin_loader_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/examples/zajac_rigid_tendon_muscle_test.cpp
  APPEND PROPERTY COMPILE_DEFINITIONS
  GAITAPP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  GAITAPP_BINARY_DIR="${PROJECT_BINARY_DIR}"
  GAITAPP_FIXTURE_GOOD_DIR="${GAITAPP_FIXTURE_GOOD_DIR}"
  GAITAPP_FIXTURE_BAD_DIR="${GAITAPP_FIXTURE_BAD_DIR}")
add_dependencies(gaitapp_tests ${GAITAPP_PLUGIN_FIXTURES} gaitapp gaitapp_optimize)
gtest_discover_tests(gaitapp_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-GmedReport.*"
  PROPERTIES ENVIRONMENT "GAITAPP_EXE=$<TARGET_FILE:gaitapp>")

# The default study's report (the README's main command), made once and checked by the
# GmedReport tests (tests/app/gmed_report_test.cpp), which share its output.
set(GAITAPP_GMED_REPORT_DIR ${PROJECT_BINARY_DIR}/test_out/gmed_report)
add_test(NAME gmed_report.setup
  COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$(dirname \"$1\")\" && { \"$2\" \"$3\" --out \"$1\" --threads 2 >\"$1.log\" 2>&1 || { cat \"$1.log\"; exit 1; }; }"
          _ ${GAITAPP_GMED_REPORT_DIR} $<TARGET_FILE:gaitapp> ${PROJECT_SOURCE_DIR}/examples/gmed_weakness/study.xml)
set_tests_properties(gmed_report.setup PROPERTIES FIXTURES_SETUP gmed_report TIMEOUT 600)
add_test(NAME gmed_report.checks COMMAND gaitapp_tests --gtest_filter=GmedReport.*)
set_tests_properties(gmed_report.checks PROPERTIES FIXTURES_REQUIRED gmed_report TIMEOUT 300
  ENVIRONMENT "GAITAPP_GMED_REPORT_DIR=${GAITAPP_GMED_REPORT_DIR};GAITAPP_EXE=$<TARGET_FILE:gaitapp>")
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

# `cmake --install` into a temporary prefix (then moved) and the installed GMED example run
# from an unrelated folder, with its bundled model and report; its gait must equal the
# gmed_report fixture's build-tree run of the same study.
add_test(NAME install.gmed_study_from_prefix
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/installed_gmed_study.sh ${PROJECT_BINARY_DIR} ${GAITAPP_GMED_REPORT_DIR})
set_tests_properties(install.gmed_study_from_prefix PROPERTIES FIXTURES_REQUIRED gmed_report TIMEOUT 600)

# NDEBUG (CMakeLists.txt, gaitapp_simbody): every compiled file that includes a Simbody header
# has -UNDEBUG after the build type's -DNDEBUG (from Ninja's own deps and commands).
if(CMAKE_GENERATOR MATCHES "Ninja")
  add_test(NAME layers.simbody_units_without_ndebug
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_simbody_flags.py ${PROJECT_BINARY_DIR})
endif()

# Libraries along the layers (docs/architecture.md): fails when libgaitapp_core.so or the
# gaitapp commands library (all that `gaitapp` loads before a command asks for more) loads GL,
# libav, PLplot, FreeType or MPI.
add_test(NAME layers.core_links_no_heavy_library
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_links.sh $<TARGET_FILE:gaitapp_core> $<TARGET_FILE:gaitapp_commands>
          $<TARGET_FILE:gaitapp_report> $<TARGET_FILE:gaitapp>)
