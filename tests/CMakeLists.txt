find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/**/*_test.cpp joins one binary; tests run from the repository root so that
# paths such as style_presets/ and tests/golden/ resolve.
file(GLOB_RECURSE TOONC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(toonc_tests ${TOONC_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_include_directories(toonc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toonc_tests PRIVATE toonc_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(toonc_tests PRIVATE
  TOONC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TOONC_CLI_PATH="$<TARGET_FILE:toonc>")
add_dependencies(toonc_tests toonc)
gtest_discover_tests(toonc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

# The bundled presets and the JSON Schema agree (checked by a real JSON Schema validator).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME schema.bundled_presets_validate
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_presets.py
                 ${PROJECT_SOURCE_DIR}/style_presets
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})

# The schema and toonc agree on a corpus of valid and invalid presets, except the rules JSON
# Schema cannot express (listed in the script).
add_test(NAME schema.corpus_agrees_with_toonc
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema/check_corpus.py $<TARGET_FILE:toonc>
                 ${CMAKE_CURRENT_SOURCE_DIR}/schema/corpus ${CMAKE_SOURCE_DIR}/style_presets/toonc.schema.json
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

# The Godot harness's own unit tests (no browser), in the copy scripts/install-godot-check.sh
# installs; the engine itself is exercised by tests/godot/godot_engine_test.cpp.
# node is looked up when the test runs: on a fresh machine it arrives with that script, after
# CMake has configured.
add_test(NAME godot_check.harness_unit_tests
         COMMAND sh -c "exec node --test test/unit.test.js"
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR}/godot-check)

# The layering is enforced by the build (lib/CMakeLists.txt): an upward include does not compile.
# The probe is an emit-layer object that includes a pipeline header; building it must fail on
# exactly that include.
add_library(toonc_layering_probe OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layering/upward_include.cpp)
target_link_libraries(toonc_layering_probe PRIVATE toonc_emit)
add_test(NAME layering.upward_include_fails
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target toonc_layering_probe)
set_tests_properties(layering.upward_include_fails PROPERTIES
                     # GCC's words, then clang's (the sanitizer build)
                     PASS_REGULAR_EXPRESSION "pipeline/pipeline.h: No such file or directory;'pipeline/pipeline.h' file not found")


# Issue 15, build systems and CI. The installed CMake package, end to end: install the toonc
# built here (nothing rebuilt), find_package it from a consumer, build with Ninja, check what an
# edit, a touched hatch PNG and a no-op rebuild run; and add_subdirectory(toonc).
add_test(NAME cmake_package.consumer
         COMMAND ${CMAKE_COMMAND} -DTOONC_BUILD_DIR=${PROJECT_BINARY_DIR} -DTOONC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_package_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package/consumer_test.cmake)
set_tests_properties(cmake_package.consumer PROPERTIES TIMEOUT 300)
# The same under make, whose depfile handling is CMake's own (not Ninja's).
add_test(NAME cmake_package.consumer_makefiles
         COMMAND ${CMAKE_COMMAND} -DTOONC_BUILD_DIR=${PROJECT_BINARY_DIR} -DTOONC_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cmake_package_make_work "-DGENERATOR=Unix Makefiles"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake_package/consumer_test.cmake)
set_tests_properties(cmake_package.consumer_makefiles PROPERTIES TIMEOUT 300)
# `toonc watch` with a preset saved half-written (bounded: 60 s per step).
add_test(NAME cli.watch COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/watch_test.py $<TARGET_FILE:toonc>)
set_tests_properties(cli.watch PROPERTIES TIMEOUT 240)
# --diagnostics-format sarif against the official schema (scripts/install-sarif-schema.sh).
add_test(NAME cli.sarif_schema
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/sarif_schema_test.py $<TARGET_FILE:toonc>
                 ${PROJECT_BINARY_DIR}/sarif-schema/sarif-2.1.0-rtm.5.json)
set_tests_properties(cli.sarif_schema PROPERTIES TIMEOUT 240)
