# quatview_core: rotation maths over GLM only (no GL, no windowing), and safe file access (POSIX).
add_library(quatview_core STATIC rotation.cpp framing.cpp arcball.cpp keyframes.cpp files.cpp)
target_include_directories(quatview_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_core PUBLIC glm::glm PRIVATE quatview_warnings)
# GLM's experimental extensions (gtx) are used for a few helpers.
target_compile_definitions(quatview_core PUBLIC GLM_ENABLE_EXPERIMENTAL)
