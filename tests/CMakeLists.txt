find_package(GTest REQUIRED)
include(GoogleTest)

set(QUATVIEW_TEST_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${QUATVIEW_TEST_OUTPUT_DIR})

# quatview_unit_test(NAME SOURCES ... LIBS ... [NEEDS_MODELS | FIXTURES F]): one GoogleTest executable per
# module; NEEDS_MODELS is FIXTURES models (the generated models).
function(quatview_unit_test name)
  cmake_parse_arguments(T "NEEDS_MODELS" "" "SOURCES;LIBS;FIXTURES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main quatview_warnings)
  target_compile_definitions(${name} PRIVATE
    QUATVIEW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    QUATVIEW_TEST_OUTPUT_DIR="${QUATVIEW_TEST_OUTPUT_DIR}")
  set(properties LABELS unit)
  if(T_NEEDS_MODELS)
    list(APPEND T_FIXTURES models)
  endif()
  if(T_FIXTURES)  # one fixture
    list(APPEND properties FIXTURES_REQUIRED ${T_FIXTURES})
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ${properties})
endfunction()

# The layer order (cmake/layers.cmake) holds for src/, and the check refuses an include that reaches up.
add_test(NAME layers.direction COMMAND ${CMAKE_COMMAND} "-DRULES=${QUATVIEW_LAYER_RULES_TEXT}"
         -DSRC=${PROJECT_SOURCE_DIR}/src -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers.refuses_upward_include COMMAND ${CMAKE_COMMAND} "-DRULES=low:|high:low"
         -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/data/layers -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(layers.refuses_upward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "layers/low/bottom.h: #include \"high/top.h\" \\(low builds on: \\)")

quatview_unit_test(rotation_test SOURCES rotation_test.cpp LIBS quatview_core)
quatview_unit_test(image_test SOURCES image_test.cpp LIBS quatview_image)
quatview_unit_test(float_image_test SOURCES float_image_test.cpp LIBS quatview_image)
quatview_unit_test(metrics_test SOURCES metrics_test.cpp LIBS quatview_image)
quatview_unit_test(arcball_test SOURCES arcball_test.cpp LIBS quatview_core)
quatview_unit_test(files_test SOURCES files_test.cpp LIBS quatview_core)
quatview_unit_test(heap_policy_test SOURCES heap_policy_test.cpp ${PROJECT_SOURCE_DIR}/src/window/heap_policy.cpp LIBS quatview_core)
quatview_unit_test(environment_test SOURCES environment_test.cpp LIBS quatview_ibl quatview_image)

quatview_unit_test(scene_test SOURCES scene_test.cpp LIBS quatview_gltf quatview_image NEEDS_MODELS)
quatview_unit_test(gltf_document_test SOURCES gltf_document_test.cpp LIBS quatview_gltf)
quatview_unit_test(attribute_formats_test SOURCES attribute_formats_test.cpp LIBS quatview_gltf)
quatview_unit_test(options_test SOURCES options_test.cpp LIBS quatview_cli)
quatview_unit_test(viewer_test SOURCES viewer_test.cpp LIBS quatview_viewer)
quatview_unit_test(viewer_files_test SOURCES viewer_files_test.cpp LIBS quatview_viewer)
# The outline model on tests/outline/outline_model.py's file (a known tree; written by outline.model).
quatview_unit_test(scene_outline_test SOURCES scene_outline_test.cpp LIBS quatview_viewer quatview_gltf FIXTURES outline_model)
target_compile_definitions(scene_outline_test PRIVATE
                           QUATVIEW_OUTLINE_MODEL="${QUATVIEW_TEST_OUTPUT_DIR}/outline/outline_unit.gltf")
quatview_unit_test(viewer_open_test SOURCES viewer_open_test.cpp LIBS quatview_viewer)
quatview_unit_test(view_presets_test SOURCES view_presets_test.cpp LIBS quatview_cli)
quatview_unit_test(keyframes_test SOURCES keyframes_test.cpp LIBS quatview_core)
quatview_unit_test(horn_test SOURCES horn_test.cpp LIBS quatview_verify)
quatview_unit_test(rotation_properties_test SOURCES rotation_properties_test.cpp LIBS quatview_render quatview_host quatview_verify quatview_gltf NEEDS_MODELS)
# The renderer on hand-built scenes, on OSMesa: its GL interface (std140 blocks, generated shader
# constants, variants) and what it draws (materials, lights, skins, morph targets, cameras).
quatview_unit_test(render_interface_test SOURCES render_interface_test.cpp LIBS quatview_render quatview_host)
quatview_unit_test(render_scene_test SOURCES render_scene_test.cpp LIBS quatview_render quatview_host)

# The models the tests generate (assets/generate_models.py), written once per run.
set(QUATVIEW_MODELS ${CMAKE_CURRENT_BINARY_DIR}/models)
add_test(NAME generate_models
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/assets/generate_models.py all ${QUATVIEW_MODELS})
set_tests_properties(generate_models PROPERTIES FIXTURES_SETUP models)
foreach(test scene_test rotation_properties_test)
  target_compile_definitions(${test} PRIVATE QUATVIEW_MODELS_DIR="${QUATVIEW_MODELS}"
                                             QUATVIEW_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
endforeach()
# The committed default model is exactly what its generator writes.
add_test(NAME default_model_is_generated
         COMMAND ${CMAKE_COMMAND} -E compare_files ${PROJECT_SOURCE_DIR}/assets/quatview_axes.gltf
                 ${QUATVIEW_MODELS}/quatview_axes.gltf)
set_tests_properties(default_model_is_generated PROPERTIES FIXTURES_REQUIRED models)

# Every render test checks one image against tests/references/NAME.png and has a twin, NAME.off,
# rendered a little off (OFF, default 1 degree about an oblique axis), which must be reported as
# different: the proof that the tolerance can fail.
#   quatview_render_test(NAME MODEL file [ARGS ...] [TOLERANCE levels] [MAX_FRACTION f] [OFF x,y,z,deg])
# Without TOLERANCE / MAX_FRACTION the test uses the compare command's defaults, whose reasons are
# given in src/image/compare.h.
function(quatview_render_test name)
  cmake_parse_arguments(T "" "MODEL;TOLERANCE;MAX_FRACTION;OFF" "ARGS" ${ARGN})
  if(NOT T_OFF)
    set(T_OFF "0.3,1,0.2,1")
  endif()
  foreach(variant match differ)
    set(args ${T_ARGS})
    set(test render.${name})
    if(variant STREQUAL "differ")
      list(APPEND args --axis-angle ${T_OFF})
      set(test render.${name}.off)
    endif()
    add_test(NAME ${test}
             COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DMODEL=${T_MODEL} "-DARGS=${args}"
                     -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/references/${name}.png
                     -DOUTPUT_DIR=${QUATVIEW_TEST_OUTPUT_DIR} -DNAME=${test} -DEXPECT=${variant}
                     -DTOLERANCE=${T_TOLERANCE} -DMAX_FRACTION=${T_MAX_FRACTION}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/render_test.cmake)
    set_tests_properties(${test} PROPERTIES FIXTURES_REQUIRED models LABELS render)
  endforeach()
endfunction()

set(AXES ${PROJECT_SOURCE_DIR}/assets/quatview_axes.gltf)
set(HIERARCHY ${QUATVIEW_MODELS}/hierarchy_textured.gltf)
set(LETTER ${QUATVIEW_MODELS}/letter_f.glb)
quatview_render_test(axes_identity MODEL ${AXES})
quatview_render_test(axes_yaw_90 MODEL ${AXES} ARGS --axis-angle 0,1,0,90)
quatview_render_test(axes_oblique MODEL ${AXES} ARGS --orientation 0.8535534,0.1464466,0.3535534,0.3535534)
quatview_render_test(axes_flip_x_180 MODEL ${AXES} ARGS --axis-angle 1,0,0,180)
quatview_render_test(axes_ortho_wide MODEL ${AXES}
                     ARGS --axis-angle 1,1,1,120 --projection ortho --size 640x360 --background 1,1,1)
quatview_render_test(hierarchy_identity MODEL ${HIERARCHY})
quatview_render_test(hierarchy_turned MODEL ${HIERARCHY} ARGS --axis-angle 0,1,0,-35 --axis-angle 1,0,0,25)
quatview_render_test(letter_glb_identity MODEL ${LETTER})
quatview_render_test(letter_glb_back MODEL ${LETTER} ARGS --axis-angle 0,1,0,160 --projection ortho)

# The default tolerance catches a 0.25 degree error (the compare command's defaults).
add_test(NAME render.quarter_degree_is_caught
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DMODEL=${AXES}
                 "-DARGS=--axis-angle;0,1,0,30;--axis-angle;0.3,1,0.2,0.25"
                 -DREFERENCE=${CMAKE_CURRENT_SOURCE_DIR}/references/axes_yaw_30.png
                 -DOUTPUT_DIR=${QUATVIEW_TEST_OUTPUT_DIR} -DNAME=render.quarter_degree -DEXPECT=differ -P ${CMAKE_CURRENT_SOURCE_DIR}/render_test.cmake)
quatview_render_test(axes_yaw_30 MODEL ${AXES} ARGS --axis-angle 0,1,0,30)

include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake)
add_subdirectory(window)
add_subdirectory(thumbnail)  # the watchdog leaves no temporary (tests/thumbnail/timeout_test.py)
add_subdirectory(hostile)
add_subdirectory(animation)  # sampling, poses, animate, skins and morphs (tests/animation/README.md)
add_subdirectory(pbr)  # the PBR proofs (tests/pbr/CMakeLists.txt)
add_subdirectory(compressed)  # Draco, meshopt, WebP, Basis fallbacks from gltfpack and glTF-Transform
add_subdirectory(docs)  # docs/QUATERNIONS.md's worked examples, checked (tests/docs/CMakeLists.txt)
add_subdirectory(batch)  # render --batch (tests/batch/batch_test.py)
add_subdirectory(suite)  # quatview test SUITE (tests/suite/suite_test.py)
add_subdirectory(backends)  # OSMesa and EGL draw the same pixels (tests/backends/CMakeLists.txt)
add_subdirectory(metrics)  # compare --metric: SSIM, FLIP, the pixel allowance, the mask (tests/metrics/)
add_subdirectory(overlays)  # render --grid and --wireframe (tests/overlays/overlays_test.py)
add_subdirectory(variants)  # KHR_materials_variants (tests/variants/variants_test.py)
add_subdirectory(outline)  # the scene outline: --hide, --isolate, --frame-node (tests/outline/outline_test.py)
add_subdirectory(instancing)  # EXT_mesh_gpu_instancing (tests/instancing/instancing_test.py)
add_subdirectory(picking)  # render --pick and --measure (tests/picking/picking_test.py)
add_subdirectory(motion)  # sequences as animated WebP, --elevation (tests/motion/motion_test.py)
add_subdirectory(report)  # quatview test's report page, JUnit and --merge (tests/report/CMakeLists.txt)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions.cmake)  # every fuzz regression input, replayed

# Sequences: frame k equals a single render at its orientation; the first and last are the keys.
function(quatview_sequence_test name frames)
  cmake_parse_arguments(T "" "" "ARGS;FIRST_ARGS;LAST_ARGS" ${ARGN})
  add_test(NAME sequence.${name}
           COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DOUTPUT_DIR=${QUATVIEW_TEST_OUTPUT_DIR}
                   -DNAME=${name} -DFRAMES=${frames} "-DARGS=${T_ARGS}" "-DFIRST_ARGS=${T_FIRST_ARGS}"
                   "-DLAST_ARGS=${T_LAST_ARGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/sequence_test.cmake)
  set_tests_properties(sequence.${name} PROPERTIES LABELS render)
endfunction()
quatview_sequence_test(keyframes 7 ARGS --keyframes ${CMAKE_CURRENT_SOURCE_DIR}/data/keys_three.json --frames 7
                       FIRST_ARGS --orientation 1,0,0,0 LAST_ARGS --axis-angle 0,1,0,120)
quatview_sequence_test(turntable 12 ARGS --turntable 12 --axis 1,1,0 --axis-angle 0,1,0,30
                       FIRST_ARGS --axis-angle 0,1,0,30)

# glTF validity as the Khronos glTF-Validator sees it (tests/validation/README.md): the committed corpus
# is what its generator writes, and quatview agrees with the validator's recorded verdicts.
add_test(NAME validation.corpus_is_generated
         COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/validation_corpus -P ${CMAKE_CURRENT_SOURCE_DIR}/validation/same_corpus.cmake)
add_test(NAME validation.agrees_with_khronos
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/validation/compare_quatview.py $<TARGET_FILE:quatview>)

# The file's cameras (issue 10, proof 4): placed, moved with the model, read back by verify.
add_test(NAME cameras.placement_and_verify
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cameras/check_cameras.py $<TARGET_FILE:quatview>
                 ${QUATVIEW_MODELS} ${QUATVIEW_TEST_OUTPUT_DIR}/cameras)
set_tests_properties(cameras.placement_and_verify PROPERTIES FIXTURES_REQUIRED models LABELS render)

# Installing (tests/packaging/check_packaging.py): the installed tree moved elsewhere still runs, the
# generated man page and completions work, the desktop entry and MIME types are valid, the thumbnailer
# draws every sample model; and the synopses in README.md and docs/CLI.md are the option table's.
foreach(check install completion desktop thumbnailer)
  add_test(NAME packaging.${check}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/packaging/check_packaging.py ${check}
                   --build ${PROJECT_BINARY_DIR} --source ${PROJECT_SOURCE_DIR} --models ${QUATVIEW_MODELS}
                   --work ${QUATVIEW_TEST_OUTPUT_DIR}/packaging_${check})
endforeach()
set_tests_properties(packaging.thumbnailer PROPERTIES FIXTURES_REQUIRED models)
# install and thumbnailer both install into their own folder; one at a time keeps cmake --install quiet.
set_tests_properties(packaging.install packaging.thumbnailer PROPERTIES RESOURCE_LOCK install)
add_test(NAME packaging.synopsis
         COMMAND quatview_option_docs check ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/CLI.md)
