# quatview_app: command-line parsing, the viewer's input handling (GL-free) and the commands; the
# quatview executable is main.cpp on top.
add_library(quatview_app STATIC options.cpp commands.cpp info_command.cpp animate_command.cpp viewer.cpp viewer_control.cpp recording.cpp
                         keyframe_file.cpp json_input.cpp sequence.cpp validate_command.cpp window_module.cpp resources.cpp
                         thumbnail_command.cpp render_session.cpp scene_cache.cpp batch.cpp hud_layout.cpp
                         model_folder.cpp file_watch.cpp messages.cpp)
target_include_directories(quatview_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_app PUBLIC quatview_hosts quatview_render quatview_verify quatview_scene quatview_image quatview_core
                                   PRIVATE nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS} quatview_warnings)
# The build tree's fallback for quatview's own files (resources.h); an installed tree finds share/.
target_compile_definitions(quatview_app PRIVATE QUATVIEW_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")

# The window side: `view`'s loop, the HUD and the GLFW window, with GLFW and ImGui (and through them
# X11 and GLX). The executable loads it as the module quatview-window.so for `view` only; what it uses
# of the other layers it takes from the executable (ENABLE_EXPORTS), so there is one copy of each.
add_library(quatview_window OBJECT view_command.cpp hud.cpp ${PROJECT_SOURCE_DIR}/src/host/window_host.cpp)
set_target_properties(quatview_window PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(quatview_window PUBLIC quatview_app PRIVATE nlohmann_json::nlohmann_json PkgConfig::IMGUI glfw
                                      quatview_warnings)
add_library(quatview-window MODULE $<TARGET_OBJECTS:quatview_window>)
target_link_libraries(quatview-window PRIVATE PkgConfig::IMGUI glfw)
set_target_properties(quatview-window PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(quatview main.cpp)
target_link_libraries(quatview PRIVATE quatview_app quatview_warnings)
target_compile_definitions(quatview PRIVATE QUATVIEW_VERSION="${PROJECT_VERSION}")
set_target_properties(quatview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} ENABLE_EXPORTS ON)
add_dependencies(quatview quatview-window)  # `view` needs it beside the executable
# Every object of quatview's own libraries, used by a command or not: the module may need any of them.
set(quatview_layers quatview_app quatview_render quatview_verify quatview_scene quatview_image quatview_hosts quatview_core)
foreach(layer IN LISTS quatview_layers)
  list(APPEND quatview_whole_archives $<TARGET_FILE:${layer}>)
endforeach()
target_link_options(quatview PRIVATE -Wl,--whole-archive ${quatview_whole_archives} -Wl,--no-whole-archive)
