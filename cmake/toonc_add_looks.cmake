# toonc_add_looks(<target> PRESETS <file>... [SCENE <file>] [TARGETS godot|glsl|hlsl...]
#                 [OUTPUT_DIR <dir>] [BAKE] [JOBS <n>])
#
# Adds <target> (built by default), which compiles each preset with `toonc build` into
# <dir>/<preset file name without .json>/ (default <dir>: ${CMAKE_CURRENT_BINARY_DIR}/<target>).
# One build rule per preset, so an edit rebuilds that preset only:
#  - its outputs are the files toonc says it writes (`toonc outputs`, run at configure time),
#    so other rules may depend on e.g. <dir>/hero/glsl/toon.frag;
#  - its inputs come from the depfile toonc writes (`--depfile`): the preset, the hatch PNG it
#    names, the scene file; under Ninja and Makefiles a changed texture rebuilds the preset
#    without re-running CMake. (Other generators get the preset and the scene only.)
#  - a preset edit that changes the set of files (a feature turned on or off) updates a list
#    that CMake depends on, so the next build re-configures and declares the new files.
# The folders are named after the preset files (`--folder-name file`), never the JSON `name`,
# so they are known without reading the presets. The target's property TOONC_OUTPUT_DIR holds
# <dir>. JOBS passes `-j <n>` to each toonc call: the threads one preset's stages compile on
# (toonc's default is the number of cores). The build tool already runs one rule per preset in
# parallel, so JOBS 1 keeps a many-preset build from oversubscribing the machine.
#
# Make: toonc leaves outputs whose bytes did not change untouched (mtimes too, so Godot does not
# re-import). Ninja re-stats the outputs after a rule and is content; make compares mtimes, so
# after an input is touched without a change, each later make runs that preset's toonc rule
# again, which compiles and rewrites nothing.
#
# Works with find_package(toonc) (the installed toonc::toonc) and add_subdirectory(toonc).
include_guard(GLOBAL)

function(toonc_add_looks target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "BAKE" "SCENE;OUTPUT_DIR;JOBS" "PRESETS;TARGETS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "toonc_add_looks(${target}): unknown arguments: ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT arg_PRESETS)
    message(FATAL_ERROR "toonc_add_looks(${target}): PRESETS names no preset")
  endif()
  if(NOT TARGET toonc::toonc)
    message(FATAL_ERROR "toonc_add_looks(${target}): no toonc::toonc; use find_package(toonc) or add_subdirectory(toonc)")
  endif()
  set(out_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  if(arg_OUTPUT_DIR)
    cmake_path(ABSOLUTE_PATH arg_OUTPUT_DIR BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" OUTPUT_VARIABLE out_dir)
  endif()
  set(state_dir "${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/toonc_looks/${target}")
  file(MAKE_DIRECTORY "${state_dir}")

  # The options every toonc call of this target shares.
  set(shared_options -o "${out_dir}" --folder-name file)
  foreach(t IN LISTS arg_TARGETS)
    list(APPEND shared_options --target ${t})
  endforeach()
  set(scene_dep "")
  if(arg_SCENE)
    cmake_path(ABSOLUTE_PATH arg_SCENE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE scene_dep)
    list(APPEND shared_options --scene "${scene_dep}")
  endif()
  if(arg_BAKE)
    list(APPEND shared_options --bake)
  endif()

  # An installed toonc can tell the outputs now; one built by this same project cannot yet, and
  # the first build's list (below) re-configures with them.
  set(toonc_now "")
  get_target_property(imported toonc::toonc IMPORTED)
  if(imported)
    get_target_property(toonc_now toonc::toonc IMPORTED_LOCATION)
  endif()
  set(build_options "")
  if(arg_JOBS)
    if(NOT arg_JOBS MATCHES "^[1-9][0-9]*$")
      message(FATAL_ERROR "toonc_add_looks(${target}): JOBS must be a positive integer, not `${arg_JOBS}`")
    endif()
    set(build_options -j ${arg_JOBS})
  endif()

  set(depfile_options "")
  if(CMAKE_GENERATOR MATCHES "Ninja|Makefiles")
    set(depfile_supported TRUE)
  else()
    set(depfile_supported FALSE)
  endif()

  set(all_outputs "")
  foreach(preset IN LISTS arg_PRESETS)
    cmake_path(ABSOLUTE_PATH preset BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" NORMALIZE OUTPUT_VARIABLE preset_abs)
    cmake_path(GET preset_abs STEM LAST_ONLY folder)  # as toonc: looks/a.b.json -> a.b
    set(list_file "${state_dir}/${folder}.outputs")
    set(depfile "${state_dir}/${folder}.d")
    if(toonc_now)
      execute_process(COMMAND "${toonc_now}" outputs "${preset_abs}" ${shared_options} --update "${list_file}"
                      RESULT_VARIABLE listed OUTPUT_QUIET ERROR_VARIABLE list_errors)
      if(NOT listed EQUAL 0)
        message(WARNING "toonc_add_looks(${target}): ${preset} does not read cleanly yet; the build will say why\n${list_errors}")
      endif()
    endif()
    set(outputs "")
    if(EXISTS "${list_file}")
      file(STRINGS "${list_file}" outputs)
    endif()
    if(NOT outputs)
      set(outputs "${out_dir}/${folder}/manifest.json")  # every build writes it
    endif()
    if(NOT EXISTS "${list_file}")
      file(TOUCH "${list_file}")  # a configure dependency must exist; the first build fills it
    endif()
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${list_file}")

    set(extra "")
    if(depfile_supported)
      set(extra DEPFILE "${depfile}")
      set(depfile_arg --depfile "${depfile}")
    else()
      set(depfile_arg "")
    endif()
    add_custom_command(
      OUTPUT ${outputs}
      COMMAND toonc::toonc build "${preset_abs}" ${shared_options} ${build_options} ${depfile_arg}
      COMMAND toonc::toonc outputs "${preset_abs}" ${shared_options} --update "${list_file}"
      DEPENDS "${preset_abs}" ${scene_dep} toonc::toonc
      ${extra}
      COMMENT "toonc: ${preset}"
      VERBATIM)
    list(APPEND all_outputs ${outputs})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${all_outputs})
  set_property(TARGET ${target} PROPERTY TOONC_OUTPUT_DIR "${out_dir}")
endfunction()
