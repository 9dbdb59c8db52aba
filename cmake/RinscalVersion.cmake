# The git revision is read at configure time and baked into version.h.
find_package(Git QUIET)
set(RINSCAL_GIT_REVISION "unknown")
if(GIT_FOUND AND EXISTS "${CMAKE_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE RINSCAL_GIT_REVISION
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT RINSCAL_GIT_REVISION)
    set(RINSCAL_GIT_REVISION "unknown")
  endif()
endif()
