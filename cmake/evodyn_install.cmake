# `cmake --install` puts the CLI in bin/, the layer libraries in lib/, the headers in include/,
# the shipped MJCF and configs in share/evodyn/ (where the installed CLI finds them) and a CMake
# package: find_package(evodyn) gives evodyn::evodyn and one imported target per layer.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(layers GLOBAL PROPERTY EVODYN_LAYERS)
install(TARGETS evodyn RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${layers} evodyn_all EXPORT evodynTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/include/evodyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# bin/../share/evodyn: the layout base/data_dir.hpp looks for.
install(DIRECTORY ${CMAKE_SOURCE_DIR}/mjcf ${CMAKE_SOURCE_DIR}/configs DESTINATION share/evodyn)

set(package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/evodyn)
install(EXPORT evodynTargets NAMESPACE evodyn:: DESTINATION ${package_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/evodynConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/evodynConfig.cmake INSTALL_DESTINATION ${package_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/evodynConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/evodynConfig.cmake ${CMAKE_BINARY_DIR}/evodynConfigVersion.cmake
              ${CMAKE_SOURCE_DIR}/cmake/evodyn_dependencies.cmake
        DESTINATION ${package_dir})
