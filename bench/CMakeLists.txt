# Benchmark helpers, never part of the default build: `cmake --build build --target tinygltf_parse`.
add_executable(tinygltf_parse EXCLUDE_FROM_ALL tinygltf_parse.cpp)
target_link_libraries(tinygltf_parse PRIVATE TinyGLTF::TinyGLTF quatview_warnings)
# The least an OSMesa snapshot costs (docs/PERFORMANCE.md, "Snapshot start-up against the OSMesa floor"): libOSMesa,
# libpng, tinygltf and GLM only, nothing of quatview's.
add_executable(osmesa_floor EXCLUDE_FROM_ALL osmesa_floor.cpp)
target_link_libraries(osmesa_floor PRIVATE PkgConfig::OSMESA PNG::PNG TinyGLTF::TinyGLTF glm::glm)
# What SSIM and FLIP cost on one core (docs/PERFORMANCE.md, "Metrics"): `metrics_bench A.png B.png [RUNS]`.
add_executable(metrics_bench EXCLUDE_FROM_ALL metrics.cpp)
target_link_libraries(metrics_bench PRIVATE quatview_image quatview_warnings)
# What a window's draft loses against the full frame at its size (docs/PERFORMANCE.md, "Drafts against
# the full frame"): `draft_quality_bench [--size WxH] [--out DIR] MODEL...`.
add_executable(draft_quality_bench EXCLUDE_FROM_ALL draft_quality.cpp)
target_link_libraries(draft_quality_bench PRIVATE quatview_render quatview_host quatview_gltf quatview_warnings)
# The window without its idle trim, for the soak's A/B (docs/PERFORMANCE.md, "Soak"): preloaded by
# `bench/soak.py --without-trim`, its malloc_trim gives nothing back.
add_library(without_trim MODULE EXCLUDE_FROM_ALL without_trim.cpp)
