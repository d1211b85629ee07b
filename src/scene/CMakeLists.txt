# quatview_scene: glTF (tinygltf) -> validated, engine-neutral Scene.
# The decoders of compressed data are Debian's: libdraco-dev, libmeshoptimizer-dev, libwebp-dev.
find_package(draco REQUIRED CONFIG)
find_package(meshoptimizer REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)
quatview_layer(scene
  SOURCES scene.cpp pose.cpp gltf_loader.cpp gltf_accessors.cpp gltf_builder.cpp gltf_mesh.cpp gltf_material.cpp
          gltf_checks.cpp model_source.cpp geometry.cpp issues.cpp load_options.cpp png_decode.cpp image_decode.cpp
          animation.cpp meshopt_decode.cpp draco_decode.cpp texture_sources.cpp
  DEPENDS core
  PRIVATE TinyGLTF::TinyGLTF PNG::PNG draco::draco meshoptimizer::meshoptimizer PkgConfig::WEBP)
