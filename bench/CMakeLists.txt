find_package(benchmark REQUIRED)
add_executable(toonc_bench emit_validate_bench.cpp)
target_link_libraries(toonc_bench PRIVATE toonc_lib benchmark::benchmark)
target_compile_definitions(toonc_bench PRIVATE TOONC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
