# quatview_gltf: the glTF reader. A file (model_source) -> the checked JSON (gltf_checks, the pre-pass) ->
# tinygltf's Model types (gltf_document) -> decoded data (Draco, meshopt, images) -> a validated Scene
# (gltf_builder). The decoders of compressed data are Debian's: libdraco-dev, libmeshoptimizer-dev; images
# are decoded by quatview_image (image_decode.h).
find_package(draco REQUIRED CONFIG)
find_package(meshoptimizer REQUIRED CONFIG)
quatview_layer(gltf
  SOURCES gltf_loader.cpp model_source.cpp gltf_checks.cpp gltf_document.cpp gltf_accessors.cpp
          gltf_builder.cpp gltf_nodes.cpp gltf_mesh.cpp gltf_material.cpp gltf_texture.cpp gltf_animation.cpp
          gltf_attribute_formats.cpp meshopt_decode.cpp draco_decode.cpp texture_sources.cpp load_options.cpp
          extensions.cpp issues.cpp
  DEPENDS scene image core
  PRIVATE TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer)
