# quatview_hosts: the offscreen contexts the renderer draws in: OSMesa or EGL, chosen by the factory in
# offscreen_host.cpp. (The window's GLFW host, window_host.cpp, is built into the window module: src/app.)
# libOSMesa and libEGL are opened when a context is first made (shared_library.h), so only their headers
# are used here: the executable does not need them to start, and `info` or `validate` never load them.
add_library(quatview_hosts STATIC offscreen_host.cpp osmesa_host.cpp egl_host.cpp shared_library.cpp)
target_include_directories(quatview_hosts PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_include_directories(quatview_hosts SYSTEM PRIVATE
                           $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(quatview_hosts PUBLIC quatview_core PRIVATE ${CMAKE_DL_LIBS} quatview_warnings)
