# The offscreen backends (docs/TESTING.md, "Backends"): OSMesa and EGL on this machine's llvmpipe draw the
# same bytes; the twin (EGL 1 degree off) must differ. tests/pbr/models.py makes the PBR model (numpy).
set(BACKENDS_PYTHON ${Python3_EXECUTABLE})
execute_process(COMMAND ${BACKENDS_PYTHON} -c "import numpy" RESULT_VARIABLE backends_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT backends_numpy EQUAL 0 AND EXISTS /usr/bin/python3)
  set(BACKENDS_PYTHON /usr/bin/python3)
endif()
foreach(check same-pixels-default same-pixels-pbr same-pixels-coordinates twin-differs verify-egl egl-unavailable
              auto-without-egl libraries-on-demand)
  string(REPLACE "-" "_" name ${check})
  add_test(NAME backends.${name}
           COMMAND ${BACKENDS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_backends.py ${check}
                   --quatview $<TARGET_FILE:quatview> --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name}
                   --models ${QUATVIEW_MODELS})
  set_tests_properties(backends.${name} PROPERTIES FIXTURES_REQUIRED models LABELS "backends;render")
endforeach()

# In one process: a second backend refused while the first lives, allowed after; the same pixels.
quatview_unit_test(backend_claim_test SOURCES backend_claim_test.cpp LIBS quatview_render quatview_host
                                                                         quatview_gltf)
target_compile_definitions(backend_claim_test PRIVATE QUATVIEW_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/assets/quatview_axes.gltf")
