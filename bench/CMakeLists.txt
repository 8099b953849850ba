# Micro-benchmarks (Google Benchmark). Run by hand, never from ctest: timing targets are not
# tests. `cmake --build build --target run_bench` or `build/bench/toonc_bench`; see
# docs/benchmarks.md.
find_package(benchmark REQUIRED)
add_executable(toonc_bench emit_validate_bench.cpp)
target_compile_options(toonc_bench PRIVATE -Wall -Wextra)
# It also times glslang, SPIRV-Tools and SPIRV-Cross directly, beside toonc's own validation.
target_link_libraries(toonc_bench PRIVATE toonc_lib benchmark::benchmark glslang::glslang glslang::SPIRV
                      glslang::glslang-default-resource-limits SPIRV-Tools-static spirv-cross-hlsl
                      spirv-cross-glsl spirv-cross-core)
target_compile_definitions(toonc_bench PRIVATE TOONC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_custom_target(run_bench COMMAND toonc_bench DEPENDS toonc_bench USES_TERMINAL
                  COMMENT "Running the toonc benchmarks (about 30 s on 2 cores)")

# The edge pass: GPU screen passes per line thickness and the CPU reference (docs/benchmarks.md).
add_executable(toonc_edges_bench edges_bench.cpp)
target_compile_options(toonc_edges_bench PRIVATE -Wall -Wextra)
target_link_libraries(toonc_edges_bench PRIVATE toonc_lib benchmark::benchmark)

# The whole-process floor (one trivial GLSL + one trivial HLSL compile), timed beside whole
# `toonc` processes and the shell pipeline by bench/whole_process_bench.py (docs/benchmarks.md).
add_executable(toonc_glslang_floor glslang_floor.cpp)
target_compile_options(toonc_glslang_floor PRIVATE -Wall -Wextra)
target_link_libraries(toonc_glslang_floor PRIVATE toonc_lib)
