# quatview_hosts: the contexts the renderer draws in. Offscreen: OSMesa or EGL, chosen by the factory in
# offscreen_host.cpp. Window: GLFW.
add_library(quatview_hosts STATIC offscreen_host.cpp osmesa_host.cpp egl_host.cpp window_host.cpp)
target_include_directories(quatview_hosts PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_hosts PUBLIC quatview_core PRIVATE PkgConfig::OSMESA PkgConfig::EGL glfw
                                                                   quatview_warnings)
