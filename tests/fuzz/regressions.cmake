# Every fuzz regression input (tests/fuzz/regressions/) as a CTest test in the normal build: the
# harness of its kind, compiled with fuzz_replay_main.cpp instead of libFuzzer, runs the file and
# aborts on anything but the expected error (a crash, another exception type, a broken round trip).
# Included from tests/CMakeLists.txt. Test names: fuzz.KIND.FILE.
set(fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
function(quatview_fuzz_replay kind)
  cmake_parse_arguments(F "" "" "LIBS;FILES" ${ARGN})
  add_executable(fuzz_replay_${kind} ${fuzz_dir}/fuzz_${kind}.cpp ${fuzz_dir}/fuzz_replay_main.cpp)
  target_link_libraries(fuzz_replay_${kind} PRIVATE ${F_LIBS} quatview_warnings)
  foreach(file IN LISTS F_FILES)
    get_filename_component(name ${file} NAME)
    add_test(NAME fuzz.${kind}.${name} COMMAND fuzz_replay_${kind} ${file})
    set_tests_properties(fuzz.${kind}.${name} PROPERTIES LABELS fuzz
                         ENVIRONMENT "QUATVIEW_FUZZ_VERBOSE=1" TIMEOUT 60)
  endforeach()
endfunction()

file(GLOB fuzz_gltf CONFIGURE_DEPENDS ${fuzz_dir}/regressions/*.gltf ${fuzz_dir}/regressions/*.glb)
file(GLOB fuzz_keyframes CONFIGURE_DEPENDS ${fuzz_dir}/regressions/keyframes/*)
file(GLOB fuzz_recording CONFIGURE_DEPENDS ${fuzz_dir}/regressions/recording/*)
file(GLOB fuzz_png CONFIGURE_DEPENDS ${fuzz_dir}/regressions/png/*)
file(GLOB fuzz_pfm CONFIGURE_DEPENDS ${fuzz_dir}/regressions/pfm/*)
file(GLOB fuzz_command_line CONFIGURE_DEPENDS ${fuzz_dir}/regressions/command_line/*)
quatview_fuzz_replay(gltf_loader LIBS quatview_gltf FILES ${fuzz_gltf})
quatview_fuzz_replay(keyframes LIBS quatview_core FILES ${fuzz_keyframes})
quatview_fuzz_replay(recording LIBS quatview_viewer FILES ${fuzz_recording})
quatview_fuzz_replay(png LIBS quatview_image FILES ${fuzz_png})
quatview_fuzz_replay(pfm LIBS quatview_image FILES ${fuzz_pfm})
quatview_fuzz_replay(command_line LIBS quatview_cli FILES ${fuzz_command_line})
