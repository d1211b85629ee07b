# quatview_scene: glTF (checked JSON -> tinygltf's Model types) -> validated, engine-neutral Scene.
# The decoders of compressed data are Debian's: libdraco-dev, libmeshoptimizer-dev; images are decoded by
# quatview_image (image_decode.h).
find_package(draco REQUIRED CONFIG)
find_package(meshoptimizer REQUIRED CONFIG)
quatview_layer(scene
  SOURCES scene.cpp pose.cpp node_visibility.cpp gltf_loader.cpp gltf_document.cpp gltf_accessors.cpp gltf_builder.cpp gltf_mesh.cpp gltf_material.cpp
          gltf_checks.cpp gltf_attribute_formats.cpp extensions.cpp model_source.cpp geometry.cpp issues.cpp load_options.cpp
          animation.cpp animation_pointer.cpp meshopt_decode.cpp draco_decode.cpp texture_sources.cpp
  DEPENDS image core
  PRIVATE TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer)
