# quatview_gl: the OpenGL 3.3 core loader, generated at build time by Debian's glad 2 (offline,
# --reproducible). Every GL call goes through pointers the host's getProcAddress fills in.
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --reproducible --quiet --api gl:core=3.3 --extensions= --out-path ${GLAD_DIR} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
add_library(quatview_gl STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(quatview_gl SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(quatview_gl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Shaders are embedded into the binary.
set(SHADER_SOURCES ${PROJECT_SOURCE_DIR}/shaders/blocks.glsl ${PROJECT_SOURCE_DIR}/shaders/shading.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/mesh.vert ${PROJECT_SOURCE_DIR}/shaders/mesh.frag
                   ${PROJECT_SOURCE_DIR}/shaders/background.vert ${PROJECT_SOURCE_DIR}/shaders/background.frag
                   ${PROJECT_SOURCE_DIR}/shaders/grid.vert ${PROJECT_SOURCE_DIR}/shaders/grid.frag)
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.h)
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${SHADER_SOURCES}" -DOUTPUT=${SHADER_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# quatview_render: draws a Scene at an orientation into its own FBO. Never creates a context.
add_library(quatview_render STATIC renderer.cpp gpu_scene.cpp shader_program.cpp shader_interface.cpp
                                   shader_variants.cpp view_camera.cpp frame_lights.cpp environment_gpu.cpp
                                   overlays.cpp ground_grid.cpp draft_mesh.cpp
                                   ${SHADER_HEADER})
target_include_directories(quatview_render PUBLIC ${PROJECT_SOURCE_DIR}/src
                                           PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
find_package(meshoptimizer REQUIRED CONFIG)  # the drafts' simplifier (draft_mesh.h)
target_link_libraries(quatview_render PUBLIC quatview_scene quatview_image
                                      PRIVATE quatview_gl meshoptimizer::meshoptimizer quatview_warnings)

# Image-based light, GL-free (environment.h, docs/IBL.md). quatview_ibl: mappings, prefiltering, SH, the
# BRDF table, .hdr files, the studio generator and the cache format. bake_environment prefilters the studio
# and the BRDF table at build time into generated/render/environment_baked.cpp; quatview_environment adds
# that and loadEnvironment.
add_library(quatview_ibl STATIC environment.cpp environment_mapping.cpp ibl_brdf_lut.cpp environment_hdr.cpp
                                environment_studio.cpp environment_packing.cpp environment_cache.cpp)
target_include_directories(quatview_ibl PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_ibl PUBLIC quatview_core Threads::Threads PRIVATE quatview_warnings)
add_executable(quatview_bake_environment bake_environment.cpp)
target_link_libraries(quatview_bake_environment PRIVATE quatview_ibl quatview_warnings)
set(ENVIRONMENT_BAKED ${CMAKE_CURRENT_BINARY_DIR}/generated/render/environment_baked.cpp)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated/render)
add_custom_command(
  OUTPUT ${ENVIRONMENT_BAKED}
  COMMAND quatview_bake_environment ${ENVIRONMENT_BAKED}
  DEPENDS quatview_bake_environment
  COMMENT "Baking the studio environment and the BRDF table"
  VERBATIM)
add_library(quatview_environment STATIC environment_load.cpp ${ENVIRONMENT_BAKED})
target_link_libraries(quatview_environment PUBLIC quatview_ibl PRIVATE quatview_warnings)
target_link_libraries(quatview_render PUBLIC quatview_environment)
