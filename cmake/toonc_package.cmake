# toonc as a CMake package: install rules for the binary and the schemas, toonc-config.cmake
# (with its version file) for find_package(toonc), and toonc_add_looks() for projects that
# include toonc with add_subdirectory() instead. Included from the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_executable(toonc::toonc ALIAS toonc)
# add_subdirectory(toonc): the function is defined here too, so the same glue works both ways.
include(${CMAKE_CURRENT_LIST_DIR}/toonc_add_looks.cmake)

option(TOONC_INSTALL "Add toonc's install rules" ${PROJECT_IS_TOP_LEVEL})
if(NOT TOONC_INSTALL)
  return()
endif()

set(TOONC_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/toonc)
set(TOONC_INSTALL_SCHEMADIR ${CMAKE_INSTALL_DATADIR}/toonc)

install(TARGETS toonc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/style_presets/toonc.schema.json
              ${PROJECT_SOURCE_DIR}/style_presets/toonc.scene.schema.json
        DESTINATION ${TOONC_INSTALL_SCHEMADIR})

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/toonc-config.cmake.in
  ${PROJECT_BINARY_DIR}/package/toonc-config.cmake
  INSTALL_DESTINATION ${TOONC_INSTALL_CMAKEDIR}
  PATH_VARS CMAKE_INSTALL_BINDIR TOONC_INSTALL_SCHEMADIR)
# 0.x: a minor release may change the command line, so only the same minor version matches.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/toonc-config-version.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/package/toonc-config.cmake
              ${PROJECT_BINARY_DIR}/package/toonc-config-version.cmake
              ${CMAKE_CURRENT_LIST_DIR}/toonc_add_looks.cmake
        DESTINATION ${TOONC_INSTALL_CMAKEDIR})
