# Sanitizer and fuzzing builds (docs/fuzzing.md). Included once from the top-level CMakeLists.txt
# before any target, so every object of the library, the CLI and the tests gets the same flags.
#
#   -DTOONC_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer on everything
#                        (scripts/test-sanitizers.sh runs the suite so built)
#   -DTOONC_FUZZ=ON      also libFuzzer coverage instrumentation and the fuzz/ targets; needs
#                        clang (Debian: clang-14, libclang-rt-14-dev); implies TOONC_SANITIZE
option(TOONC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOONC_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies TOONC_SANITIZE)" OFF)

if(TOONC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TOONC_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14 "
                        "-DCMAKE_C_COMPILER=clang-14, or run scripts/fuzz.sh")
  endif()
  set(TOONC_SANITIZE ON)
  # Coverage for libFuzzer in every object; only the fuzz executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(TOONC_SANITIZE)
  # Debian's glslang is built without RTTI: UBSan's vptr check would need its type info.
  # -fno-sanitize-recover: an undefined-behaviour report fails the test instead of scrolling by.
  set(TOONC_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${TOONC_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
  # The one known leak report outside toonc (lavapipe at unload), named in a suppression file.
  set(TOONC_LSAN_SUPPRESSIONS ${CMAKE_SOURCE_DIR}/sanitizers/lsan.supp)
endif()
