cmake_minimum_required(VERSION 3.25)
project(toonc VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TOONC_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(TOONC_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
include(cmake/sanitizers.cmake)   # TOONC_SANITIZE, TOONC_FUZZ: flags for every target below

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
find_package(assimp CONFIG REQUIRED)             # model files (lib/model): Debian's libassimp-dev
# stb_image decodes a model's base texture (TGA, JPEG, PNG, ...): Debian's libstb-dev.
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)
find_package(Vulkan REQUIRED)
find_package(PNG REQUIRED)
include(cmake/vulkan_loader.cmake)      # toonc_vulkan: volk, no link to libvulkan

# --- the library: one static library per layer (lib/CMakeLists.txt) -----------------------------
add_subdirectory(lib)

# --- the CLI: argument parsing and commands only ------------------------------------------------
file(GLOB_RECURSE TOONC_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp)
add_executable(toonc ${TOONC_CLI_SOURCES})
target_include_directories(toonc PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_compile_options(toonc PRIVATE -Wall -Wextra)
target_link_libraries(toonc PRIVATE toonc_lib CLI11::CLI11)

include(cmake/toonc_package.cmake)       # install rules, toonc-config.cmake, toonc_add_looks()
if(TOONC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOONC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TOONC_FUZZ)
  add_subdirectory(fuzz)
endif()
