# toonc_vulkan: the Vulkan API for the render path without linking the Vulkan loader.
# volk (Debian's libvulkan-volk-dev ships volk.h and volk.c) opens libvulkan.so.1 with dlopen
# on the first render, so `build`, `check`, `cost`, `schema` and `validate` run on a machine
# without the loader; `render`, `bench` and `sheet` then say it is missing (exit 5).
find_path(TOONC_VOLK_INCLUDE_DIR volk.h PATHS /usr/include REQUIRED)
find_file(TOONC_VOLK_SOURCE volk.c PATHS ${TOONC_VOLK_INCLUDE_DIR} NO_DEFAULT_PATH REQUIRED)
add_library(toonc_vulkan STATIC ${TOONC_VOLK_SOURCE})
set_target_properties(toonc_vulkan PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(toonc_vulkan SYSTEM PUBLIC ${TOONC_VOLK_INCLUDE_DIR})
target_link_libraries(toonc_vulkan PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})
