# evodyn_build_info(TARGET): compiles into TARGET the project version and the commit of the
# source tree (`git describe --always --dirty`, "unknown" outside a git checkout), as read when
# CMake configures: reconfigure to refresh it after a commit.
function(evodyn_build_info target)
  execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                  OUTPUT_VARIABLE EVODYN_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE described ERROR_QUIET)
  if(NOT described EQUAL 0 OR EVODYN_COMMIT STREQUAL "")
    set(EVODYN_COMMIT unknown)
  endif()
  configure_file(${CMAKE_SOURCE_DIR}/cmake/build_info.cpp.in ${CMAKE_BINARY_DIR}/generated/build_info.cpp @ONLY)
  target_sources(${target} PRIVATE ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
endfunction()
