# quatview_hosts: the offscreen contexts the renderer draws in: OSMesa or EGL, chosen by the factory in
# offscreen_host.cpp. (The window's GLFW host, window_host.cpp, is built into the window module: src/app.)
add_library(quatview_hosts STATIC offscreen_host.cpp osmesa_host.cpp egl_host.cpp)
target_include_directories(quatview_hosts PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_hosts PUBLIC quatview_core PRIVATE PkgConfig::OSMESA PkgConfig::EGL quatview_warnings)
