# The version stamp of core/common/version.cpp: the project VERSION and the git revision of
# the source tree at configure time (re-read when the checked-out commit changes).
find_package(Git QUIET)
set(GAITAPP_GIT_REVISION "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --short=10 HEAD
                  OUTPUT_VARIABLE _rev OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND _rev)
    set(GAITAPP_GIT_REVISION "${_rev}")
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE _dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(_dirty)
      string(APPEND GAITAPP_GIT_REVISION "-dirty")
    endif()
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --absolute-git-dir
                    OUTPUT_VARIABLE _gitdir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(EXISTS "${_gitdir}/HEAD")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_gitdir}/HEAD")
    endif()
    if(EXISTS "${_gitdir}/logs/HEAD")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_gitdir}/logs/HEAD")
    endif()
  endif()
endif()
# Source properties are per directory: core/ (gaitapp_core) and app/ (the launcher) include this.
set_property(SOURCE ${PROJECT_SOURCE_DIR}/core/common/version.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  GAITAPP_VERSION_STRING="${PROJECT_VERSION}" GAITAPP_GIT_REVISION="${GAITAPP_GIT_REVISION}")
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL "${PROJECT_SOURCE_DIR}/core")
  message(STATUS "gaitapp: version ${PROJECT_VERSION} (git ${GAITAPP_GIT_REVISION})")
endif()
