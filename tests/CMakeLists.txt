find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/**/*_test.cpp joins one binary; tests run from the repository root so that
# paths such as style_presets/ and tests/golden/ resolve.
file(GLOB_RECURSE TOONC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(toonc_tests ${TOONC_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_include_directories(toonc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(toonc_tests PRIVATE toonc_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(toonc_tests PRIVATE
  TOONC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TOONC_CLI_PATH="$<TARGET_FILE:toonc>")
add_dependencies(toonc_tests toonc)
gtest_discover_tests(toonc_tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300)

# The bundled presets and the JSON Schema agree (checked by a real JSON Schema validator).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME schema.bundled_presets_validate
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema/validate_presets.py
                 ${CMAKE_SOURCE_DIR}/style_presets
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})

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
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/godot-check)
