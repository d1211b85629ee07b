# quatview_app: command-line parsing, the viewer's input handling and HUD, and the commands; the
# quatview executable is main.cpp on top.
add_library(quatview_app STATIC options.cpp commands.cpp info_command.cpp animate_command.cpp viewer.cpp viewer_control.cpp recording.cpp hud.cpp view_command.cpp
                         keyframe_file.cpp json_input.cpp sequence.cpp validate_command.cpp resources.cpp thumbnail_command.cpp
                         render_session.cpp scene_cache.cpp batch.cpp)
target_include_directories(quatview_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_app PUBLIC quatview_hosts quatview_render quatview_verify quatview_scene quatview_image quatview_core
                                   PRIVATE nlohmann_json::nlohmann_json Threads::Threads PkgConfig::IMGUI glfw
                                           ${CMAKE_DL_LIBS} quatview_warnings)
# The build tree's fallback for quatview's own files (resources.h); an installed tree finds share/.
target_compile_definitions(quatview_app PRIVATE QUATVIEW_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")

add_executable(quatview main.cpp)
target_link_libraries(quatview PRIVATE quatview_app quatview_warnings)
target_compile_definitions(quatview PRIVATE QUATVIEW_VERSION="${PROJECT_VERSION}")
set_target_properties(quatview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
