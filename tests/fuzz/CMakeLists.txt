# libFuzzer target for quatview::loadGltf (-DQUATVIEW_FUZZ=ON, clang only). Build it in its own
# directory with the sanitizers on; README.md in this directory has the exact commands.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "QUATVIEW_FUZZ needs clang++ (libFuzzer); configure with CC=clang CXX=clang++")
endif()
if(NOT QUATVIEW_SANITIZE)
  message(WARNING "QUATVIEW_FUZZ without QUATVIEW_SANITIZE: memory errors will go unnoticed")
endif()

option(QUATVIEW_FUZZ_TINYGLTF_FROM_SOURCE
  "Compile tinygltf and stb_image from the system headers into the fuzzer, instrumented, instead of using Debian's uninstrumented shared libraries"
  ON)

# Coverage feedback from the code under test (the sanitizers come from QUATVIEW_SANITIZE).
foreach(target quatview_core quatview_scene)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

add_executable(fuzz_gltf_loader fuzz_gltf_loader.cpp)
target_link_libraries(fuzz_gltf_loader PRIVATE quatview_scene quatview_warnings)
if(QUATVIEW_FUZZ_TINYGLTF_FROM_SOURCE)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
  target_sources(fuzz_gltf_loader PRIVATE tinygltf_instrumented.cpp)
  target_link_libraries(fuzz_gltf_loader PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB)
  # Third-party code: no project warnings for it.
  set_source_files_properties(tinygltf_instrumented.cpp PROPERTIES COMPILE_OPTIONS "-w")
endif()
target_compile_options(fuzz_gltf_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_gltf_loader PRIVATE -fsanitize=fuzzer)
