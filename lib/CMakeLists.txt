# The library, one static library per layer, listed bottom-up (docs/architecture.md, "Layers").
#
# toonc_layer(NAME DIRS <folders under lib/> USES <layers below> [LIBS <third-party, private>])
# builds lib/<dir>/*.cpp of each folder into toonc_<NAME>. The build enforces the layering:
# - a layer may only use layers declared above it in this file: naming a later one (an upward
#   use, or a cycle) stops the configure step;
# - a layer sees only its own headers and those of the layers it uses, transitively: its include
#   root (build/layers/<NAME>/) holds links to exactly those headers, and lib/ itself is on no
#   include path, so an upward `#include "pipeline/pipeline.h"` from emit/ does not compile;
# - third-party libraries (LIBS) are private to the layer that uses them: Vulkan to render,
#   libpng to image, glslang / SPIRV-Tools / SPIRV-Cross to validate.

set(TOONC_LAYER_ROOT ${PROJECT_BINARY_DIR}/layers)

# Links every header of lib/<dir> (not its subfolders: lib/emit/glsl is a layer of its own)
# into build/layers/<layer>/<dir>/, so that `#include "<dir>/x.h"` resolves there.
function(toonc_expose_headers layer dir)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.h)
  set(root ${TOONC_LAYER_ROOT}/${layer})
  file(MAKE_DIRECTORY ${root}/${dir})
  foreach(header IN LISTS headers)
    get_filename_component(file ${header} NAME)
    file(CREATE_LINK ${header} ${root}/${dir}/${file} SYMBOLIC)
  endforeach()
endfunction()

function(toonc_layer name)
  cmake_parse_arguments(L "" "" "DIRS;USES;LIBS;SOURCES" ${ARGN})
  set(sources ${L_SOURCES})
  foreach(dir IN LISTS L_DIRS)
    file(GLOB dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
    list(APPEND sources ${dir_sources})
    toonc_expose_headers(${name} ${dir})
  endforeach()
  if(sources)
    add_library(toonc_${name} STATIC ${sources})
    set(scope PUBLIC)
    target_compile_options(toonc_${name} PRIVATE -Wall -Wextra)
  else()
    add_library(toonc_${name} INTERFACE)  # headers only
    set(scope INTERFACE)
  endif()
  target_include_directories(toonc_${name} ${scope} ${TOONC_LAYER_ROOT}/${name})
  target_compile_definitions(toonc_${name} ${scope} TOONC_VERSION="${PROJECT_VERSION}")
  foreach(use IN LISTS L_USES)
    if(NOT TARGET toonc_${use})
      message(FATAL_ERROR "layer `${name}` uses `${use}`, which is not declared above it in lib/CMakeLists.txt: "
                          "a layer may only use the layers below it")
    endif()
    target_link_libraries(toonc_${name} ${scope} toonc_${use})
  endforeach()
  if(L_LIBS)
    if(sources)
      target_link_libraries(toonc_${name} PRIVATE ${L_LIBS})
    else()
      target_link_libraries(toonc_${name} INTERFACE ${L_LIBS})
    endif()
  endif()
endfunction()

# --- templates, the scene schema and the study's shader are compiled into emit (the preset schema is
# generated from the field table, lib/preset/preset_schema.cpp) ---------------------
file(GLOB_RECURSE TOONC_TEMPLATE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*)
set(TOONC_EMBEDDED_INPUTS ${TOONC_TEMPLATE_FILES}
    ${PROJECT_SOURCE_DIR}/style_presets/toonc.scene.schema.json
    ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/study_handwritten.frag)
set(TOONC_EMBEDDED_CPP ${PROJECT_BINARY_DIR}/generated/embedded_files.cpp)
string(REPLACE ";" "|" TOONC_EMBEDDED_LIST "${TOONC_EMBEDDED_INPUTS}")
add_custom_command(
  OUTPUT ${TOONC_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${TOONC_EMBEDDED_CPP} -DROOT=${PROJECT_SOURCE_DIR}
          "-DINPUTS=${TOONC_EMBEDDED_LIST}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${TOONC_EMBEDDED_INPUTS} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  COMMENT "Embedding templates and schema"
  VERBATIM)

# --- the layers, bottom-up -------------------------------------------------------------------
toonc_layer(diag DIRS diag)
toonc_layer(io DIRS io)
toonc_layer(concurrency DIRS concurrency LIBS Threads::Threads)  # parallel_for: -j N workers
toonc_layer(image DIRS image LIBS PNG::PNG)
toonc_layer(style DIRS style USES diag)
toonc_layer(preset DIRS preset USES diag io image style LIBS nlohmann_json::nlohmann_json)
# nlohmann is in preset's headers (field_reader.h): its users get it through preset.
target_link_libraries(toonc_preset PUBLIC nlohmann_json::nlohmann_json)
toonc_layer(scene DIRS scene USES diag io preset)
toonc_layer(plan DIRS plan USES scene style)
toonc_layer(texture DIRS texture USES concurrency image io style)
# The hatch texture's per-sample loops (texture/hatch_texture.cpp) are written to vectorize, and
# GCC's -O2 cost model leaves them scalar (1024²: field ~11 -> ~6 ms of CPU). Vector IEEE
# arithmetic gives the same bits as scalar (no -ffast-math, no contraction on the base ISA).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(texture/hatch_texture.cpp PROPERTIES COMPILE_OPTIONS -fvect-cost-model=dynamic)
endif()
toonc_layer(shader_interface DIRS shader_interface)  # plain data: what a compiled stage declares
# The shading library's language (templates/common): parser, checker, per-language writers.
toonc_layer(shading_lang DIRS shading_lang)
toonc_layer(emit DIRS emit USES plan style shader_interface shading_lang SOURCES ${TOONC_EMBEDDED_CPP})
toonc_layer(godot_text DIRS godot_text USES diag)
toonc_layer(validate DIRS validate USES emit godot_text shader_interface
            LIBS glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
                 SPIRV-Tools-opt SPIRV-Tools-static
                 spirv-cross-reflect spirv-cross-hlsl spirv-cross-glsl spirv-cross-core Threads::Threads)
# One layer per target (lib/emit/<target>/, docs/architecture.md "How to add a target").
toonc_layer(emit_godot DIRS emit/godot USES emit validate)
toonc_layer(emit_glsl DIRS emit/glsl USES emit validate)
toonc_layer(emit_hlsl DIRS emit/hlsl USES emit validate)
toonc_layer(emit_wgsl DIRS emit/wgsl USES emit)
toonc_layer(pipeline DIRS pipeline USES concurrency diag emit emit_godot emit_glsl emit_hlsl emit_wgsl image io plan preset style texture
            validate LIBS nlohmann_json::nlohmann_json)
toonc_layer(godot_engine DIRS godot_engine USES diag emit image io pipeline plan)
# Tint (Chromium's WebGPU) as the WGSL checker, through the same node harness and browser.
toonc_layer(wgsl_check DIRS wgsl_check USES diag godot_engine pipeline LIBS nlohmann_json::nlohmann_json)
toonc_layer(render DIRS render USES image pipeline preset shader_interface texture validate LIBS toonc_vulkan)
# Model files (assimp) into render's vertex layout, and `toonc smooth-normals` (docs/models.md).
toonc_layer(model DIRS model USES image render LIBS assimp::assimp ${STB_LIBRARY})
target_include_directories(toonc_model SYSTEM PRIVATE ${STB_INCLUDE_DIR})
toonc_layer(reference DIRS reference USES image plan render style texture)
toonc_layer(compare DIRS compare USES image pipeline reference render)
# Real-Godot renders of the emitted materials (issue 18): a resource pack, the mirrored scene,
# the engine run in headless Chromium, compared with the lavapipe render.
toonc_layer(godot_render DIRS godot_render USES compare diag godot_engine image pipeline render texture)

# The WGSL rendered by WebGPU (Chromium, headless) from one description of the lavapipe frame,
# compared with the lavapipe render and the CPU reference.
toonc_layer(wgsl_render DIRS wgsl_render USES compare godot_engine image pipeline render texture
            LIBS nlohmann_json::nlohmann_json)

# Everything, for the CLI, the tests and the benchmarks.
add_library(toonc_lib INTERFACE)
target_link_libraries(toonc_lib INTERFACE toonc_wgsl_render toonc_godot_render toonc_wgsl_check toonc_compare toonc_godot_engine toonc_model toonc_render toonc_reference
                      toonc_pipeline toonc_validate toonc_scene)
