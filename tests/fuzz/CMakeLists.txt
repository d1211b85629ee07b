# libFuzzer targets (-DQUATVIEW_FUZZ=ON, clang only): fuzz_gltf_loader (quatview::loadGltf),
# fuzz_keyframes (readKeyframes), fuzz_recording (readRecording), fuzz_png (readPng, readPngFloat,
# decodePngRgba8), fuzz_pfm (readPfm) and fuzz_command_line (parseCommandLine). Build them in their own
# directory with the sanitizers on; README.md in this
# directory has the exact commands, scripts/fuzz runs them all (scripts/test --sanitize does).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "QUATVIEW_FUZZ needs clang++ (libFuzzer); configure with CC=clang CXX=clang++")
endif()
if(NOT QUATVIEW_SANITIZE)
  message(WARNING "QUATVIEW_FUZZ without QUATVIEW_SANITIZE: memory errors will go unnoticed")
endif()

# Coverage feedback from the code under test (the sanitizers come from QUATVIEW_SANITIZE).
foreach(target quatview_core quatview_scene quatview_gltf quatview_image quatview_cli)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_executable(fuzz_gltf_loader fuzz_gltf_loader.cpp)
target_link_libraries(fuzz_gltf_loader PRIVATE quatview_gltf quatview_warnings)
target_compile_options(fuzz_gltf_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_gltf_loader PRIVATE -fsanitize=fuzzer)

# The recording reader, compiled here with coverage (quatview_viewer as a whole would pull in the renderer
# for nothing); the keyframe reader is core's.
add_library(fuzz_app_files STATIC ${PROJECT_SOURCE_DIR}/src/viewer/recording.cpp
                                  ${PROJECT_SOURCE_DIR}/src/viewer/viewer_control.cpp)
target_include_directories(fuzz_app_files PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_app_files PUBLIC quatview_core nlohmann_json::nlohmann_json PRIVATE quatview_warnings)
target_compile_options(fuzz_app_files PRIVATE -fsanitize=fuzzer-no-link)

foreach(harness keyframes recording png pfm command_line)
  add_executable(fuzz_${harness} fuzz_${harness}.cpp)
  target_compile_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${harness} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_keyframes PRIVATE fuzz_app_files quatview_warnings)
target_link_libraries(fuzz_recording PRIVATE fuzz_app_files quatview_warnings)
target_link_libraries(fuzz_png PRIVATE quatview_image quatview_warnings)
target_link_libraries(fuzz_pfm PRIVATE quatview_image quatview_warnings)
target_link_libraries(fuzz_command_line PRIVATE quatview_cli quatview_warnings)
