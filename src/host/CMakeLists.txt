# quatview_host: the offscreen contexts the renderer draws in: OSMesa or EGL, chosen by the factory in
# offscreen_host.cpp. (The window's GLFW host is the window module's: src/window.)
# libOSMesa and libEGL are opened when a context is first made (shared_library.h), so only their headers
# are used here: the executable does not need them to start, and `info` or `validate` never load them.
quatview_layer(host SOURCES offscreen_host.cpp osmesa_host.cpp egl_host.cpp shared_library.cpp DEPENDS core
               PRIVATE ${CMAKE_DL_LIBS})
target_include_directories(quatview_host SYSTEM PRIVATE
                           $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>
                           $<TARGET_PROPERTY:PkgConfig::EGL,INTERFACE_INCLUDE_DIRECTORIES>)
