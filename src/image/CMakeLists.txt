# quatview_image: RGBA8 and float images, PNG and PFM I/O (libpng) and image comparison. On core for safe
# files (core/files.h).
quatview_layer(image SOURCES image.cpp compare.cpp png_write_queue.cpp float_image.cpp DEPENDS core
               PUBLIC PNG::PNG Threads::Threads)
