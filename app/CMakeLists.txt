file(GLOB GAITAPP_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gaitapp ${GAITAPP_APP_SOURCES})
target_link_libraries(gaitapp PRIVATE gaitapp_builtins gaitapp_core)
# `gaitapp sweep` under mpirun (core/sweep/sweep_mpi.cpp, built when MPI is found).
if(GAITAPP_HAVE_MPI)
  set_property(SOURCE sweep_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS GAITAPP_HAVE_MPI)
endif()
