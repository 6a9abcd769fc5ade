cmake_minimum_required(VERSION 3.20)
project(gaitapp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITAPP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GAITAPP_BUILD_BENCH "Build the benchmarks" ON)
option(GAITAPP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; ASan + UBSan everywhere)" OFF)
option(GAITAPP_SANITIZE "Instrument gaitapp's own code with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh)" OFF)
if(GAITAPP_FUZZ)
  include(tests/fuzz/flags.cmake)
elseif(GAITAPP_SANITIZE)
  # The whole test suite under ASan + UBSan (gcc or clang); Debian's libraries stay uninstrumented.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Third-party packages (all Debian 12 packages; see scripts/setup.sh) ---
find_package(Simbody REQUIRED CONFIG)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # compressed .vtp meshes (core/render/vtp_reader.cpp)
find_package(SUNDIALS REQUIRED CONFIG COMPONENTS cvode nvecserial sunnonlinsolfixedpoint)
# The banded LU of a table's splines (core/signal/gcv_spline.cpp); libSimTKmath loads it anyway.
find_package(LAPACK REQUIRED)

# Simbody's exported targets carry no link dependencies between them: link all three.
add_library(gaitapp_simbody INTERFACE)
target_link_libraries(gaitapp_simbody INTERFACE SimTKsimbody SimTKmath SimTKcommon)
target_include_directories(gaitapp_simbody SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
# Whoever includes Simbody headers must not define NDEBUG. Debian's libSimTKcommon 3.7 is
# built without it, and SimTKcommon/internal/StateImpl.h gives CacheEntryInfo three more
# members (the q/u/z, discrete and cache versions it checks prerequisites with) and inline
# code that uses them under #ifndef NDEBUG: a translation unit with NDEBUG lays out and
# updates Simbody's State differently from the library (heap corruption, crash in
# realizeTopology). The build type's flags (CMake's Release: -O3 -DNDEBUG, or the user's
# CMAKE_CXX_FLAGS_RELEASE) stay as they are for everything else; this -UNDEBUG comes after
# them on the command line of every target that links gaitapp_simbody (gaitapp_core and all
# that link it, plugin projects that link the installed gaitapp::core included).
# layers.simbody_units_without_ndebug (tests/layers/check_simbody_flags.py) checks every
# compiled file that includes a Simbody header.
target_compile_options(gaitapp_simbody INTERFACE -UNDEBUG)

add_compile_definitions($<$<CONFIG:Release>:EIGEN_NO_DEBUG>)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

include(GNUInstallDirs)  # the install layout, also compiled into core (bundled data folder)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
include(cmake/install.cmake)

if(GAITAPP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(python)  # `import gaitapp` (docs/python.md), when pybind11 is found
if(GAITAPP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GAITAPP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
