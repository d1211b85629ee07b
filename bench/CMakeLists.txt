# Benchmark helpers, never part of the default build: `cmake --build build --target tinygltf_parse`.
add_executable(tinygltf_parse EXCLUDE_FROM_ALL tinygltf_parse.cpp)
target_link_libraries(tinygltf_parse PRIVATE TinyGLTF::TinyGLTF quatview_warnings)
