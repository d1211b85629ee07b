# quatview_image: RGBA8 images, PNG I/O (libpng) and image comparison. On core for safe files (core/files.h).
add_library(quatview_image STATIC image.cpp compare.cpp png_write_queue.cpp float_image.cpp)
target_include_directories(quatview_image PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_image PUBLIC quatview_core PNG::PNG Threads::Threads PRIVATE quatview_warnings)
