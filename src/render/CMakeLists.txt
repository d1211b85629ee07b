# The OpenGL 3.3 core loader, generated at build time by Debian's glad 2 (offline,
# --reproducible). Every GL call goes through pointers the host's getProcAddress fills in.
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --reproducible --quiet --api gl:core=3.3 --extensions= --out-path ${GLAD_DIR} c
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)

# Shaders are embedded into the binary.
set(SHADER_SOURCES ${PROJECT_SOURCE_DIR}/shaders/blocks.glsl ${PROJECT_SOURCE_DIR}/shaders/shading.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/material.glsl ${PROJECT_SOURCE_DIR}/shaders/clearcoat.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/sheen.glsl ${PROJECT_SOURCE_DIR}/shaders/iridescence.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/anisotropy.glsl ${PROJECT_SOURCE_DIR}/shaders/volume.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/transmission.glsl ${PROJECT_SOURCE_DIR}/shaders/diffuse_transmission.glsl
                   ${PROJECT_SOURCE_DIR}/shaders/mesh.vert ${PROJECT_SOURCE_DIR}/shaders/mesh.frag
                   ${PROJECT_SOURCE_DIR}/shaders/background.vert ${PROJECT_SOURCE_DIR}/shaders/background.frag
                   ${PROJECT_SOURCE_DIR}/shaders/grid.vert ${PROJECT_SOURCE_DIR}/shaders/grid.frag
                   ${PROJECT_SOURCE_DIR}/shaders/shadow_blur.vert ${PROJECT_SOURCE_DIR}/shaders/shadow_blur.frag
                   ${PROJECT_SOURCE_DIR}/shaders/ground_shadow.vert ${PROJECT_SOURCE_DIR}/shaders/ground_shadow.frag
                   ${PROJECT_SOURCE_DIR}/shaders/outline.vert ${PROJECT_SOURCE_DIR}/shaders/outline.frag)
set(SHADER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/render/shaders.h)
add_custom_command(
  OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} "-DSOURCES=${SHADER_SOURCES}" -DOUTPUT=${SHADER_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${SHADER_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# quatview_render: draws a Scene at an orientation into its own FBO. Never creates a context.
find_package(meshoptimizer REQUIRED CONFIG)  # the drafts' simplifier (draft_mesh.h)
quatview_layer(render
  SOURCES renderer.cpp gpu_scene.cpp shader_program.cpp shader_interface.cpp shader_variants.cpp view_camera.cpp
          frame_lights.cpp frame_pass.cpp environment_gpu.cpp overlays.cpp ground_grid.cpp ground_shadow.cpp selection_outline.cpp draft_mesh.cpp ${GLAD_DIR}/src/gl.c
          ${SHADER_HEADER}
  DEPENDS scene image ibl
  PRIVATE meshoptimizer::meshoptimizer)
target_include_directories(quatview_render SYSTEM PUBLIC ${GLAD_DIR}/include)
set_source_files_properties(${GLAD_DIR}/src/gl.c PROPERTIES COMPILE_OPTIONS "-w")  # generated code: not ours to warn about
target_include_directories(quatview_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
