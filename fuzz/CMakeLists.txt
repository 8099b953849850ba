# libFuzzer targets (docs/fuzzing.md), built with -DTOONC_FUZZ=ON (cmake/sanitizers.cmake).
enable_testing()
# Each gets a CTest smoke run of a few seconds over the seed corpus, so CI keeps them building
# and running; scripts/fuzz.sh runs them for hours.
find_package(Python3 COMPONENTS Interpreter REQUIRED)

set(TOONC_FUZZ_DICT ${CMAKE_BINARY_DIR}/fuzz/json.dict)
add_custom_command(
  OUTPUT ${TOONC_FUZZ_DICT}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_dict.py ${TOONC_FUZZ_DICT}
          ${CMAKE_SOURCE_DIR}/style_presets/toonc.schema.json ${CMAKE_SOURCE_DIR}/style_presets/toonc.scene.schema.json
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_dict.py ${CMAKE_SOURCE_DIR}/style_presets/toonc.schema.json
          ${CMAKE_SOURCE_DIR}/style_presets/toonc.scene.schema.json
  COMMENT "Fuzz dictionary from the schemas")
add_custom_target(toonc_fuzz_dict ALL DEPENDS ${TOONC_FUZZ_DICT})

set(TOONC_FUZZ_SMOKE_SECONDS 5 CACHE STRING "Seconds each fuzz target runs under CTest")

# name, DICT or NODICT (the JSON dictionary helps the JSON readers only), the per-input time
# limit in seconds, seed folders
function(toonc_fuzz_target name dict timeout)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE toonc_lib)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  add_dependencies(${name}_fuzz toonc_fuzz_dict)
  set(seeds ${ARGN})
  set(dict_arg "")
  if(dict STREQUAL "DICT")
    set(dict_arg -dict=${TOONC_FUZZ_DICT})
  endif()
  set(work ${CMAKE_BINARY_DIR}/fuzz/smoke-${name})
  # A fresh, writable corpus first (libFuzzer adds what it finds there), then the seeds, read only.
  # -malloc_limit_mb: one allocation above 200 MB is a failure (the issue's memory bound);
  # -timeout: one input taking longer is a failure (1 s, the issue's bound, for the readers).
  add_test(NAME fuzz.${name}
           COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && exec \"$0\" \"$@\"" $<TARGET_FILE:${name}_fuzz>
                   -max_total_time=${TOONC_FUZZ_SMOKE_SECONDS} -timeout=${timeout} -malloc_limit_mb=200 -rss_limit_mb=2048
                   ${dict_arg} -print_final_stats=1 -artifact_prefix=${work}/ ${work} ${seeds}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
endfunction()

set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus)
toonc_fuzz_target(preset_reader DICT 1 ${corpus}/preset ${CMAKE_SOURCE_DIR}/style_presets ${CMAKE_SOURCE_DIR}/tests/golden/inputs
                  ${CMAKE_SOURCE_DIR}/examples/hatching)
toonc_fuzz_target(scene_reader DICT 1 ${corpus}/scene ${CMAKE_SOURCE_DIR}/examples/scenes)
toonc_fuzz_target(png_reader NODICT 1 ${corpus}/png)
# The whole compile may draw a 1024 x 1024 hatch texture (2.2 s in a release build, far more
# under ASan): a valid preset, so its limit is generous; see docs/fuzzing.md.
toonc_fuzz_target(compile DICT 60 ${corpus}/preset ${CMAKE_SOURCE_DIR}/style_presets ${CMAKE_SOURCE_DIR}/tests/golden/inputs)
