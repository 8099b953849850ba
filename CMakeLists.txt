cmake_minimum_required(VERSION 3.25)
project(toonc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TOONC_BUILD_TESTS "Build the test suite" ON)
option(TOONC_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)

# --- dependencies: Debian 12 packages only (scripts/install-deps.sh) ---------------------------
find_package(Threads REQUIRED)            # glslang 12's package needs Threads::Threads first
find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(spirv_cross_hlsl CONFIG REQUIRED)
find_package(spirv_cross_reflect CONFIG REQUIRED)
find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)

# --- templates and the schema are compiled into the library, so toonc needs no data path -----
file(GLOB_RECURSE TOONC_TEMPLATE_FILES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/templates/*)
set(TOONC_EMBEDDED_INPUTS ${TOONC_TEMPLATE_FILES}
    ${CMAKE_SOURCE_DIR}/style_presets/toonc.scene.schema.json ${CMAKE_SOURCE_DIR}/tests/reference/study_handwritten.frag)
set(TOONC_EMBEDDED_CPP ${CMAKE_BINARY_DIR}/generated/embedded_files.cpp)
string(REPLACE ";" "|" TOONC_EMBEDDED_LIST "${TOONC_EMBEDDED_INPUTS}")
add_custom_command(
  OUTPUT ${TOONC_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${TOONC_EMBEDDED_CPP} -DROOT=${CMAKE_SOURCE_DIR}
          "-DINPUTS=${TOONC_EMBEDDED_LIST}" -P ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${TOONC_EMBEDDED_INPUTS} ${CMAKE_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding templates and schema"
  VERBATIM)

# --- the library: preset -> style -> plan -> emit -> validate -> build (-> render) -------------
file(GLOB_RECURSE TOONC_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lib/*.cpp)
add_library(toonc_lib STATIC ${TOONC_LIB_SOURCES} ${TOONC_EMBEDDED_CPP})
target_include_directories(toonc_lib PUBLIC ${CMAKE_SOURCE_DIR}/lib)
target_compile_definitions(toonc_lib PUBLIC TOONC_VERSION="${PROJECT_VERSION}")
target_compile_options(toonc_lib PRIVATE -Wall -Wextra)
target_link_libraries(toonc_lib PUBLIC
  glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static
  spirv-cross-reflect spirv-cross-hlsl spirv-cross-glsl spirv-cross-core
  nlohmann_json::nlohmann_json Vulkan::Vulkan PNG::PNG Threads::Threads)

# --- the CLI: argument parsing and commands only ------------------------------------------------
file(GLOB_RECURSE TOONC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cli/*.cpp)
add_executable(toonc ${TOONC_CLI_SOURCES})
target_include_directories(toonc PRIVATE ${CMAKE_SOURCE_DIR}/cli)
target_compile_options(toonc PRIVATE -Wall -Wextra)
target_link_libraries(toonc PRIVATE toonc_lib CLI11::CLI11)

if(TOONC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOONC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
