# evodyn_layer(NAME [DEPENDS layer...] [LIBS target...] [PRIVATE_LIBS target...] [SOURCES file...])
#
# The library evodyn_NAME (evodyn::NAME) of the sources in src/NAME/ (or the SOURCES named there), whose public headers are
# include/evodyn/NAME/. A layer's include path holds its own header folder and, through the
# layers it depends on, theirs, and nothing else: an #include of a layer it does not depend on
# fails to compile, so the dependency graph of docs/ARCHITECTURE.md is enforced by the build.
set(EVODYN_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

function(evodyn_layer name)
  cmake_parse_arguments(LAYER "" "" "DEPENDS;LIBS;PRIVATE_LIBS;SOURCES" ${ARGN})
  if(LAYER_SOURCES)
    list(TRANSFORM LAYER_SOURCES PREPEND ${CMAKE_SOURCE_DIR}/src/${name}/ OUTPUT_VARIABLE sources)
  else()
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  endif()
  add_library(evodyn_${name} STATIC ${sources})
  set_target_properties(evodyn_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(MAKE_DIRECTORY ${view}/evodyn)
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/evodyn/${name} ${view}/evodyn/${name} SYMBOLIC)
  target_include_directories(evodyn_${name} PUBLIC $<BUILD_INTERFACE:${view}> $<INSTALL_INTERFACE:include>)
  target_compile_options(evodyn_${name} PRIVATE ${EVODYN_WARNINGS})
  foreach(dependency ${LAYER_DEPENDS})
    target_link_libraries(evodyn_${name} PUBLIC evodyn_${dependency})
  endforeach()
  target_link_libraries(evodyn_${name} PUBLIC ${LAYER_LIBS} PRIVATE ${LAYER_PRIVATE_LIBS})
  add_library(evodyn::${name} ALIAS evodyn_${name})
  set_property(GLOBAL APPEND PROPERTY EVODYN_LAYERS evodyn_${name})
endfunction()
