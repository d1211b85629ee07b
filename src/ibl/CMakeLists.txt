# quatview_ibl: image-based light, GL-free (environment.h, docs/IBL.md): mappings, prefiltering, SH, the
# BRDF table, .hdr files, the studio generator, the cache format, and the studio and BRDF table baked at
# build time. bake_environment is the build-time tool that bakes them; it is built from the same objects
# (all but the loader, which needs what it bakes) into generated/ibl/environment_baked.cpp.
add_library(quatview_ibl_objects OBJECT environment.cpp environment_mapping.cpp ibl_brdf_lut.cpp environment_hdr.cpp
                                        environment_studio.cpp environment_packing.cpp environment_cache.cpp)
target_include_directories(quatview_ibl_objects PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(quatview_ibl_objects PUBLIC quatview_image quatview_core Threads::Threads PRIVATE quatview_warnings)
add_executable(quatview_bake_environment bake_environment.cpp)
target_link_libraries(quatview_bake_environment PRIVATE quatview_ibl_objects quatview_warnings)
set(ENVIRONMENT_BAKED ${CMAKE_CURRENT_BINARY_DIR}/generated/ibl/environment_baked.cpp)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/generated/ibl)
add_custom_command(
  OUTPUT ${ENVIRONMENT_BAKED}
  COMMAND quatview_bake_environment ${ENVIRONMENT_BAKED}
  DEPENDS quatview_bake_environment
  COMMENT "Baking the studio environment and the BRDF table"
  VERBATIM)
quatview_layer(ibl SOURCES $<TARGET_OBJECTS:quatview_ibl_objects> environment_load.cpp ${ENVIRONMENT_BAKED}
               DEPENDS image core PUBLIC Threads::Threads)
