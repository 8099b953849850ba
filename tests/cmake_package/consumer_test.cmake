# The installed CMake package end to end (ctest -R cmake_package): install the toonc already
# built into a temporary prefix, configure a consumer with find_package(toonc) and Ninja, build,
# then check the incremental behaviour a build engineer relies on:
#   - a no-op build runs nothing;
#   - editing one preset rebuilds that preset only;
#   - touching the hatch PNG one preset names rebuilds that preset only (the depfile);
#   - a downstream rule on a declared output (shaders/hero/glsl/toon.frag) builds.
#   - JOBS reaches each toonc call as `-j`.
# With GENERATOR "Unix Makefiles" the same checks run under make (its depfile support differs
# from Ninja's). Under Ninja, also that add_subdirectory(toonc) configures with no settings leaked.
# Arguments: -DTOONC_BUILD_DIR= -DTOONC_SOURCE_DIR= -DWORK_DIR= [-DGENERATOR=Ninja]
cmake_minimum_required(VERSION 3.25)
if(NOT GENERATOR)
  set(GENERATOR Ninja)
endif()

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}${err}" PARENT_SCOPE)
endfunction()

# The log of one build: which toonc rules ran.
function(build_and_expect label)
  cmake_parse_arguments(arg "NOTHING" "" "RAN;NOT_RAN" ${ARGN})
  run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
  if(arg_NOTHING AND out MATCHES "toonc: ")  # make prints no "no work to do"; no rule ran is the test
    message(FATAL_ERROR "${label}: expected a no-op build, got:\n${out}")
  endif()
  if(arg_NOTHING AND GENERATOR STREQUAL "Ninja" AND NOT out MATCHES "no work to do")
    message(FATAL_ERROR "${label}: expected a no-op build, got:\n${out}")
  endif()
  foreach(name IN LISTS arg_RAN)
    if(NOT out MATCHES "toonc: [^\n]*/${name}\\.json")
      message(FATAL_ERROR "${label}: expected ${name} to be rebuilt:\n${out}")
    endif()
  endforeach()
  foreach(name IN LISTS arg_NOT_RAN)
    if(out MATCHES "toonc: [^\n]*/${name}\\.json")
      message(FATAL_ERROR "${label}: ${name} was rebuilt but nothing it reads changed:\n${out}")
    endif()
  endforeach()
  message(STATUS "${label}: ok")
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run(${CMAKE_COMMAND} --install ${TOONC_BUILD_DIR} --prefix ${prefix})
foreach(f bin/toonc lib/cmake/toonc/toonc-config.cmake lib/cmake/toonc/toonc-config-version.cmake
          lib/cmake/toonc/toonc_add_looks.cmake share/toonc/toonc.schema.json share/toonc/toonc.scene.schema.json)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()

# The consumer: two presets, one of which samples its own hatch PNG (made by toonc itself).
set(src ${WORK_DIR}/src)
file(COPY ${TOONC_SOURCE_DIR}/tests/cmake_package/consumer/ DESTINATION ${src})
set(looks ${src}/assets/looks)
file(MAKE_DIRECTORY ${looks})
file(WRITE ${looks}/hero.json "{\"name\": \"hero\", \"rim\": {\"strength\": 0.5}}\n")
file(WRITE ${looks}/villain.json
     "{\"name\": \"villain\", \"hatching\": {\"source\": {\"kind\": \"threshold_texture\", \"texture\": \"ink.png\"}}}\n")
run(${prefix}/bin/toonc textures ${TOONC_SOURCE_DIR}/style_presets/comic_ink.json -o ${WORK_DIR}/tex)
file(COPY_FILE ${WORK_DIR}/tex/comic_ink/textures/hatch_pattern.png ${looks}/ink.png)

run(${CMAKE_COMMAND} -S ${src} -B ${WORK_DIR}/build -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix})
build_and_expect("first build" RAN hero villain)
foreach(f shaders/hero/glsl/toon.frag shaders/hero/godot/toon.gdshader shaders/villain/glsl/hatch.frag
          shaders/villain/textures/hatch_pattern.png hero_toon.frag.copy)
  if(NOT EXISTS ${WORK_DIR}/build/${f})
    message(FATAL_ERROR "the build did not make ${f}")
  endif()
endforeach()
build_and_expect("no-op build" NOTHING)

file(WRITE ${looks}/hero.json "{\"name\": \"hero\", \"rim\": {\"strength\": 0.75}}\n")
build_and_expect("preset edited" RAN hero NOT_RAN villain)
file(READ ${WORK_DIR}/build/shaders/hero/manifest.json manifest)
if(NOT manifest MATCHES "0\\.75")
  message(FATAL_ERROR "the edited preset's value is not in the rebuilt manifest")
endif()
build_and_expect("no-op build after the edit" NOTHING)

file(TOUCH ${looks}/ink.png)
build_and_expect("hatch PNG touched" RAN villain NOT_RAN hero)
if(GENERATOR STREQUAL "Ninja")
  build_and_expect("no-op build after the touch" NOTHING)
else()
  # make: the touched PNG is newer than villain's unchanged outputs, so its rule runs again
  # (cmake/toonc_add_looks.cmake says why); it must rewrite nothing and rebuild nothing else.
  file(TIMESTAMP ${WORK_DIR}/build/shaders/villain/glsl/hatch.frag before "%s%f")
  build_and_expect("build after the touch (make)" NOT_RAN hero)
  file(TIMESTAMP ${WORK_DIR}/build/shaders/villain/glsl/hatch.frag after "%s%f")
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "make: the rerun after a touch rewrote villain's unchanged hatch.frag")
  endif()
endif()

# JOBS 1 in the consumer: each toonc build call carries it.
file(GLOB_RECURSE rule_files ${WORK_DIR}/build/build.ninja ${WORK_DIR}/build/CMakeFiles/looks.dir/build.make)
set(commands "")
foreach(f IN LISTS rule_files)
  file(READ ${f} text)
  string(APPEND commands "${text}")
endforeach()
if(NOT commands MATCHES "toonc[^\n]* build [^\n]*hero\.json[^\n]* -j 1")
  message(FATAL_ERROR "JOBS 1 did not reach the toonc build command of hero.json")
endif()
message(STATUS "JOBS: ok")

if(NOT GENERATOR STREQUAL "Ninja")
  file(REMOVE_RECURSE ${WORK_DIR})
  return()
endif()

# add_subdirectory(toonc): configures (toonc's own targets not built here), nothing leaked.
file(COPY ${TOONC_SOURCE_DIR}/tests/cmake_package/subproject/ DESTINATION ${WORK_DIR}/vendoring)
file(WRITE ${WORK_DIR}/vendoring/hero.json "{\"name\": \"hero\"}\n")
run(${CMAKE_COMMAND} -S ${WORK_DIR}/vendoring -B ${WORK_DIR}/vendoring-build -G Ninja -DTOONC_SOURCE=${TOONC_SOURCE_DIR})
if(NOT out MATCHES "looks -> ${WORK_DIR}/vendoring-build/shaders")
  message(FATAL_ERROR "add_subdirectory: toonc_add_looks did not configure:\n${out}")
endif()
run(ninja -C ${WORK_DIR}/vendoring-build -t query shaders/hero/manifest.json)
if(NOT out MATCHES "\n +toonc/toonc\n")
  message(FATAL_ERROR "add_subdirectory: the rule for shaders/hero/manifest.json does not run the toonc built here:\n${out}")
endif()
message(STATUS "add_subdirectory: ok")
file(REMOVE_RECURSE ${WORK_DIR})
