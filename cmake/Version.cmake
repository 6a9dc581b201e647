# glim's version as `glim --version` prints it, captured at configure time:
# the project version, plus `git describe` when the sources are a git checkout
# of glim itself (not a tarball unpacked inside some other repository).
find_package(Git QUIET)

set(GLIM_GIT_DESCRIBE "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} rev-parse --show-toplevel
    OUTPUT_VARIABLE glim_git_toplevel OUTPUT_STRIP_TRAILING_WHITESPACE
    RESULT_VARIABLE glim_git_status ERROR_QUIET)
  if(glim_git_status EQUAL 0)
    file(REAL_PATH "${glim_git_toplevel}" glim_git_toplevel)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" glim_source_dir)
    if(glim_git_toplevel STREQUAL glim_source_dir)
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --tags --always --dirty
        OUTPUT_VARIABLE GLIM_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    endif()
  endif()
endif()
if(GLIM_GIT_DESCRIBE)
  message(STATUS "glim version: ${PROJECT_VERSION} (git ${GLIM_GIT_DESCRIBE})")
else()
  message(STATUS "glim version: ${PROJECT_VERSION}")
endif()
