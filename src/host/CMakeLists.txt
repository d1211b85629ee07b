# quatview_hosts: the contexts the renderer draws in. Offscreen: OSMesa. (Window: GLFW, window_host.cpp, built into the window module.)
add_library(quatview_hosts STATIC offscreen_host.cpp)  # window_host.cpp: in the window module (src/app)
target_include_directories(quatview_hosts PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_hosts PUBLIC quatview_core PRIVATE PkgConfig::OSMESA quatview_warnings)
