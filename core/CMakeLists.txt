# Libraries along the layers (docs/architecture.md). Sources are globbed per folder so
# that adding a file pair in a stage folder needs no CMake edit.
#  * gaitapp_core: model, muscle, dynamics, SO, plan, kinematics, gait, objective, optimize,
#    study, sweep, io, signal, plugin (Simbody, SUNDIALS, tinyxml2). No GL, libav,
#    PLplot, FreeType or MPI: tests/CMakeLists.txt's layers.core_links_no_heavy_library fails
#    if it does.
#  * gaitapp_report: render + report (OSMesa, FreeType, libav, libpng, PLplot), dlopen'ed by
#    core/plugin/module_loader.cpp when a command writes a video, a figure or a report.
#  * gaitapp_mpi: the MPI sweep (core/sweep/sweep_mpi.cpp), dlopen'ed under mpirun.
#  * gaitapp_optimize: the Ipopt driver (core/optimize/ipopt_optimizer.cpp), dlopen'ed by the
#    first optimizeGait call.
file(GLOB_RECURSE GAITAPP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER GAITAPP_CORE_SOURCES EXCLUDE REGEX "/core/(render|report)/")
list(FILTER GAITAPP_CORE_SOURCES EXCLUDE REGEX "/sweep/sweep_mpi\\.cpp$")
list(FILTER GAITAPP_CORE_SOURCES EXCLUDE REGEX "/optimize/ipopt_optimizer\\.cpp$")
file(GLOB GAITAPP_REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/report/*.cpp)
# Sweeps across machines (core/sweep/sweep_mpi.cpp) only when MPI is found (Debian:
# libopenmpi-dev); without it `gaitapp sweep` runs on one machine.
option(GAITAPP_MPI "Build MPI support for gaitapp sweep (when MPI is found)" ON)
if(GAITAPP_MPI)
  find_package(MPI COMPONENTS C)
endif()
add_library(gaitapp_core SHARED ${GAITAPP_CORE_SOURCES})
include(${PROJECT_SOURCE_DIR}/cmake/version.cmake)  # core/common/version.cpp's stamp
add_library(gaitapp::core ALIAS gaitapp_core)
target_include_directories(gaitapp_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/gaitapp>)
target_compile_features(gaitapp_core PUBLIC cxx_std_17)
target_link_options(gaitapp_core PRIVATE "LINKER:-Bsymbolic-functions")
target_link_libraries(gaitapp_core PUBLIC gaitapp_simbody Eigen3::Eigen
  PRIVATE tinyxml2::tinyxml2 Threads::Threads LAPACK::LAPACK ${CMAKE_DL_LIBS})
# Where the bundled model and examples are found (core/study/bundled_model.cpp): installed,
# <libdir>/GAITAPP_DATA_FROM_LIBDIR (../share/gaitapp) from libgaitapp_core.so's folder, so that
# the prefix may move; else the source tree, an absolute path, so it is defined for the one file
# that uses it (on every source it made each worktree's objects differ for ccache).
file(RELATIVE_PATH GAITAPP_DATA_FROM_LIBDIR ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_DATADIR}/gaitapp)
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/study/bundled_model.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GAITAPP_SOURCE_DIR_FOR_MODELS="${PROJECT_SOURCE_DIR}" GAITAPP_DATA_FROM_LIBDIR="${GAITAPP_DATA_FROM_LIBDIR}")

if(GAITAPP_MPI AND MPI_C_FOUND)
  add_library(gaitapp_mpi SHARED ${CMAKE_CURRENT_SOURCE_DIR}/sweep/sweep_mpi.cpp)
  target_link_libraries(gaitapp_mpi PRIVATE gaitapp_core MPI::MPI_C)
  set(GAITAPP_HAVE_MPI ON PARENT_SCOPE)
  message(STATUS "gaitapp: MPI sweeps enabled (${MPI_C_LIBRARIES})")
else()
  message(STATUS "gaitapp: MPI not found or GAITAPP_MPI=OFF: sweeps run on one machine")
endif()

# Rendering (core/render): OSMesa offscreen GL, FreeType text, libav* H.264 MP4, libpng.
# Link libOSMesa only, never libGL as well: with libGL first, every GL call silently
# resolves to the GLX dispatch and does nothing in an OSMesa context.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FREETYPE REQUIRED IMPORTED_TARGET freetype2)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
add_library(gaitapp_report SHARED ${GAITAPP_REPORT_SOURCES})
target_link_libraries(gaitapp_report PUBLIC gaitapp_core PRIVATE PkgConfig::OSMESA PkgConfig::FREETYPE PkgConfig::LIBAV
  PkgConfig::LIBPNG ZLIB::ZLIB Threads::Threads)
# Whole-body motion integration (core/kinematics): SUNDIALS CVODE, linked statically with its
# symbols kept local. libSimTKmath exports its own SUNDIALS-2-era N_V* functions (for CPodes);
# with the shared libsundials_cvode, whichever of the two the loader meets first serves both,
# so CVODE 6 called SimTK's N_VScale on a 6.x N_Vector (SEGV in cvRescale whenever
# libSimTKmath loaded first, e.g. in the ASan build) or CPodes called CVODE 6's. The archive
# holds CVODE, NVECTOR_SERIAL, the fixed-point solver and SUNContext; --exclude-libs binds
# our calls and CVODE's internal ones to this copy at link time.
target_link_libraries(gaitapp_core PRIVATE SUNDIALS::cvode_static)
target_link_options(gaitapp_core PRIVATE "LINKER:--exclude-libs,libsundials_cvode.a")
# Outer optimization (core/optimize/ipopt_optimizer.cpp): Ipopt through its TNLP interface, in
# a library of its own that optimizeGait dlopens on first use (core/optimize/optimizer_module.h):
# the commands that do not optimize do not load Ipopt, MUMPS and SCOTCH.
add_library(gaitapp_optimize SHARED ${CMAKE_CURRENT_SOURCE_DIR}/optimize/ipopt_optimizer.cpp)
target_link_libraries(gaitapp_optimize PRIVATE gaitapp_core PkgConfig::IPOPT)
# Report plots (core/report): PLplot with its cairo driver (memcairo, svgcairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
target_link_libraries(gaitapp_report PRIVATE PkgConfig::PLPLOT)
