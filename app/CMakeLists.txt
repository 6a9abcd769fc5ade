# `gaitapp` is a small launcher (app/main.cpp + app/help.cpp) that links no gaitapp library;
# the commands are libgaitapp_commands.so (the rest of app/, the builtin plugins and
# gaitapp_core), dlopen'ed when a command runs. The report library and the MPI sweep are loaded
# at run time in turn by the commands that need them (core/plugin/module_loader.h), so all of
# them are built with gaitapp.
file(GLOB GAITAPP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM GAITAPP_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(gaitapp_commands SHARED ${GAITAPP_APP_SOURCES})
# Simbody's three libraries first in the commands library's DT_NEEDED, in dependency order: a
# dlopen'ed library's dependencies are searched in that order, and most of Simbody's 24,000
# load-time symbol relocations name Simbody's own symbols, which the loader then meets at the
# second to fourth object of the list instead of the ninth to twelfth (gaitapp inspect 70.4 M ->
# 66.5 M instructions, so 195.1 M -> 191.0 M; docs/architecture.md, "Session 8"). --no-as-needed:
# the commands reference SimTKmath and SimTKsimbody only through libgaitapp_core.
# (Link options come before the libraries on the link line, which CMake would reorder.)
target_link_options(gaitapp_commands PRIVATE "LINKER:--no-as-needed" $<TARGET_FILE:SimTKsimbody>
  $<TARGET_FILE:SimTKmath> $<TARGET_FILE:SimTKcommon> "LINKER:--as-needed")
target_link_libraries(gaitapp_commands PRIVATE gaitapp_builtins gaitapp_core)
set_target_properties(gaitapp_commands PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/core)
# --version is answered here too: the launcher compiles core/common/version.cpp itself.
add_executable(gaitapp main.cpp help.cpp ${PROJECT_SOURCE_DIR}/core/common/version.cpp)
include(${PROJECT_SOURCE_DIR}/cmake/version.cmake)
target_include_directories(gaitapp PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(gaitapp PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(gaitapp PROPERTIES BUILD_RPATH "${PROJECT_BINARY_DIR}/core")
add_dependencies(gaitapp gaitapp_commands gaitapp_report gaitapp_optimize)
if(TARGET gaitapp_mpi)
  add_dependencies(gaitapp gaitapp_mpi)
endif()
