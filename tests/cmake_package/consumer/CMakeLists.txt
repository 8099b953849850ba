# A game project using toonc from its installed package (tests/cmake_package/consumer_test.cmake).
cmake_minimum_required(VERSION 3.25)
project(toonc_consumer NONE)

# --- the user's glue: three lines -----------------------------------------------------------
find_package(toonc 0.1 REQUIRED)
file(GLOB looks CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/assets/looks/*.json)
toonc_add_looks(looks PRESETS ${looks} OUTPUT_DIR shaders TARGETS glsl godot JOBS 1)
# ----------------------------------------------------------------------------------------------

# A downstream rule on one declared output: Ninja must know who makes shaders/hero/glsl/toon.frag.
add_custom_command(OUTPUT hero_toon.frag.copy
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_BINARY_DIR}/shaders/hero/glsl/toon.frag hero_toon.frag.copy
                   DEPENDS ${CMAKE_BINARY_DIR}/shaders/hero/glsl/toon.frag
                   COMMENT "copy hero toon.frag")
add_custom_target(game_assets ALL DEPENDS hero_toon.frag.copy)
