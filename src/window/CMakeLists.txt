# The window side: `view`'s loop, the HUD and the GLFW window, with GLFW and ImGui (and through them
# X11 and GLX). The executable loads it as the module quatview-window.so for `view` only; what it uses
# of the other layers it takes from the executable (ENABLE_EXPORTS), so there is one copy of each.
add_library(quatview_window OBJECT view_command.cpp view_session.cpp event_source.cpp frame_times.cpp pose_sync.cpp hud.cpp hud_files.cpp hud_selection.cpp hud_outline.cpp heap_policy.cpp
                                   window_host.cpp)
set_target_properties(quatview_window PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(quatview_window PUBLIC quatview_commands PRIVATE PkgConfig::IMGUI glfw quatview_warnings)
quatview_layer_rule(window commands viewer)
add_library(quatview-window MODULE $<TARGET_OBJECTS:quatview_window>)
target_link_libraries(quatview-window PRIVATE PkgConfig::IMGUI glfw)
set_target_properties(quatview-window PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
