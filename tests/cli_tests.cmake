# Command-line tests: exit codes and the exact error text (docs/CLI.md, "Errors and exit codes"). Included from
# tests/CMakeLists.txt.
#   quatview_cli_test(NAME EXIT code [STDERR regex] [STDOUT regex] [ONE_LINE] ARGS ...)
function(quatview_cli_test name)
  cmake_parse_arguments(T "ONE_LINE" "EXIT;STDERR;STDOUT" "ARGS" ${ARGN})
  set(defs -DEXPECT_EXIT=${T_EXIT} -DONE_LINE=${T_ONE_LINE})
  if(DEFINED T_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${T_STDERR}")
  endif()
  if(DEFINED T_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${T_STDOUT}")
  endif()
  set(command "$<TARGET_FILE:quatview>;${T_ARGS}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} ${defs} "-DCOMMAND=${command}" -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
  set_tests_properties(cli.${name} PROPERTIES FIXTURES_REQUIRED models LABELS cli)
endfunction()

set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${QUATVIEW_TEST_OUTPUT_DIR})

# Bad files: exit 2, one line `quatview: error: PATH: where: reason`.
quatview_cli_test(missing_file EXIT 2 ONE_LINE ARGS info ${DATA}/does_not_exist.gltf
  STDERR "^quatview: error: [^\n]*does_not_exist.gltf: cannot open: No such file or directory\n$")
quatview_cli_test(not_gltf EXIT 2 ONE_LINE ARGS render ${DATA}/not_gltf.gltf -o ${OUT}/never.png
  STDERR "^quatview: error: [^\n]*not_gltf.gltf: not a glTF file \\(neither JSON nor a binary glTF header\\)\n$")
quatview_cli_test(invalid_json EXIT 2 ONE_LINE ARGS info ${DATA}/invalid_json.gltf
  STDERR "invalid_json.gltf: invalid JSON: parse error at line 7, column 1: [^\n]*unexpected end of input")
quatview_cli_test(truncated_glb EXIT 2 ONE_LINE ARGS render ${DATA}/truncated.glb -o ${OUT}/never.png
  STDERR "truncated.glb: glb header: declares 604 bytes but the file has 580 \\(truncated\\)\n$")
quatview_cli_test(accessor_out_of_bounds EXIT 2 ONE_LINE ARGS info ${DATA}/accessor_out_of_bounds.gltf
  STDERR "accessor_out_of_bounds.gltf: accessors\\[0\\]: offset 0, 4 elements of 12 bytes \\(stride 12\\) do not fit bufferViews\\[0\\] \\(36 bytes\\)\n$")
quatview_cli_test(bufferview_out_of_bounds EXIT 2 ONE_LINE ARGS info ${DATA}/bufferview_out_of_bounds.gltf
  STDERR "bufferview_out_of_bounds.gltf: bufferViews\\[1\\]: bytes 36 \\+ 12 do not fit buffers\\[0\\] \\(42 bytes\\)\n$")
quatview_cli_test(volume_zero_distance EXIT 2 ONE_LINE ARGS render ${DATA}/volume_zero_distance.gltf -o ${OUT}/never.png
  STDERR "volume_zero_distance.gltf: materials\\[0\\]\\.extensions\\.KHR_materials_volume\\.attenuationDistance: value 0 is out of range: must be greater than 0\n$")
quatview_cli_test(index_out_of_range EXIT 2 ONE_LINE ARGS render ${DATA}/index_out_of_range.gltf -o ${OUT}/never.png
  STDERR "index_out_of_range.gltf: meshes\\[0\\]\\.primitives\\[0\\]\\.indices: index 7 at position 2 is out of range \\(POSITION has 3 vertices\\)\n$")
quatview_cli_test(missing_bin EXIT 2 ONE_LINE ARGS render ${DATA}/missing_bin.gltf -o ${OUT}/never.png
  STDERR "missing_bin.gltf: buffers\\[0\\]\\.uri: \"missing_bin.bin\" names no file in the model's folder\n$")
quatview_cli_test(bad_accessor_index EXIT 2 ONE_LINE ARGS info ${DATA}/bad_accessor_index.gltf
  STDERR "meshes\\[0\\]\\.primitives\\[0\\]\\.attributes\\.POSITION: refers to accessors\\[9\\], but the file has 2 accessors\n$")
quatview_cli_test(wrong_component_type EXIT 2 ONE_LINE ARGS info ${DATA}/wrong_component_type.gltf
  STDERR "attributes\\.POSITION: accessors\\[0\\] is {VEC3, UNSIGNED_BYTE}; POSITION must be one of {VEC3, FLOAT}\n$")
quatview_cli_test(node_cycle EXIT 2 ONE_LINE ARGS info ${DATA}/node_cycle.gltf
  STDERR "node_cycle.gltf: nodes\\[0\\]: node 0 is its own ancestor \\(a cycle\\)\n$")
# Extensions (issue 9): one only used is drawn without it, with one warning naming it; one required
# and not drawn is refused naming it; info lists what is used and what is drawn.
quatview_cli_test(extension_used_unknown EXIT 0 ARGS info ${DATA}/uses_unknown_extension.gltf --json
  STDERR "^quatview: warning: [^\n]*: extensionsUsed: the file uses EXT_quatview_test_unknown, which quatview does not draw; drawn without it\n$"
  STDOUT "\"extensions\":\\[{\"name\":\"EXT_quatview_test_unknown\",\"required\":false,\"drawn\":false")
quatview_cli_test(extension_required_unknown EXIT 2 ONE_LINE ARGS render ${DATA}/requires_unknown_extension.gltf -o ${OUT}/never.png
  STDERR "requires_unknown_extension.gltf: extensionsRequired\\[0\\]: the file requires \"EXT_quatview_test_unknown\", which quatview does not draw")
# Valid by the spec (a primitive without POSITION is skipped), so a warning, not an error.
quatview_cli_test(no_position_is_skipped EXIT 0 ARGS info ${DATA}/no_position.gltf
  STDERR "warning: [^\n]*no_position.gltf: meshes\\[0\\]\\.primitives\\[0\\]\\.attributes: has no POSITION; primitive skipped"
  STDOUT "primitives: 0\nprimitiveModes: none\nskippedPrimitives: 1\n")

# Bad arguments: exit 2, naming the flag.
quatview_cli_test(zero_quaternion EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --orientation 0,0,0,0
  STDERR "^quatview: error: --orientation: \"0,0,0,0\" is a zero quaternion, which is no rotation\n$")
quatview_cli_test(non_unit_quaternion_warns EXIT 0 ARGS render -o ${OUT}/non_unit.png --orientation 2,0,0,0
  STDERR "^quatview: warning: --orientation 2,0,0,0 has norm 2.000000; normalised to 1,0,0,0\n$")
quatview_cli_test(unknown_flag_suggests EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --orientaton 1,0,0,0
  STDERR "^quatview: error: --orientaton: unknown option for render \\(did you mean --orientation\\?\\)\n$")
quatview_cli_test(bad_size EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --size 0x10
  STDERR "--size: \"0x10\" is not WxH")
quatview_cli_test(bad_axis_angle EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --axis-angle 0,0,0,30
  STDERR "--axis-angle: \"0,0,0,30\" has a zero axis")
quatview_cli_test(nan_orientation EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --orientation 1,nan,0,0
  STDERR "--orientation: \"1,nan,0,0\" is not W,X,Y,Z")
quatview_cli_test(render_bad_backend EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --backend vulkan
  STDERR "^quatview: error: --backend: \"vulkan\" is not one of osmesa, egl, auto\n$")
quatview_cli_test(render_needs_output EXIT 2 ONE_LINE ARGS render STDERR "-o: render needs an output file")
quatview_cli_test(unknown_command EXIT 2 ONE_LINE ARGS rendr STDERR "rendr: no such command \\(did you mean render\\?\\)")
# An output folder that does not exist is the flag's fault (2), found before any work; a write that fails
# is the system's (3): here a name whose temporary is too long to make.
quatview_cli_test(output_folder_missing EXIT 2 ONE_LINE ARGS render -o /nonexistent-dir/out.png
  STDERR "^quatview: error: /nonexistent-dir/out.png: -o: cannot write: its folder /nonexistent-dir does not exist\n$")
string(REPEAT "n" 246 long_name)
quatview_cli_test(unwritable_output EXIT 3 ONE_LINE ARGS render -o ${OUT}/${long_name}.png
  STDERR "^quatview: error: [^\n]*n+(\\.\\.\\.n+)?\\.png: cannot write: File name too long\n$")

# Help, version, info.
quatview_cli_test(help EXIT 0 ARGS --help STDOUT "quatview render \\[MODEL\\] -o OUT.png.*Exit codes")
quatview_cli_test(version EXIT 0 ARGS --version STDOUT "^quatview [0-9]+\\.[0-9]+\\.[0-9]+\n$")
quatview_cli_test(info_default EXIT 0 ARGS info
  STDOUT "scenes: 1.*meshes: 1\nprimitives: 9\nprimitiveModes: triangles 9\nskippedPrimitives: 0\nvertices: 144\ntriangles: 66\nmaterials: 9\ntextures: 0\nextensions: 0\nanimations: 0\n.*bounds: min \\(-0.5, -0.4, -0.3\\), max \\(1.4, 1.1, 0.8\\)")
quatview_cli_test(info_json EXIT 0 ARGS info ${QUATVIEW_MODELS}/hierarchy_textured.gltf --json
  STDOUT "^{[^\n]*\"scene\":{\"index\":1,.*\"scenes\":\\[{\"index\":0,.*\"textures\":1,[^\n]*}\n$")
quatview_cli_test(info_glb EXIT 0 ARGS info ${QUATVIEW_MODELS}/letter_f.glb STDOUT "triangles: 36\n")

# compare: 0 match, 1 differ, 2 unreadable or different sizes.
set(REFS ${CMAKE_CURRENT_SOURCE_DIR}/references)
quatview_cli_test(compare_same EXIT 0 ARGS compare ${REFS}/axes_identity.png ${REFS}/axes_identity.png
  STDOUT "differing pixels: 0 of 262144.*max channel difference: 0\nRMSE: 0.*PSNR: inf.*result: match")
quatview_cli_test(compare_differ EXIT 1 ARGS compare ${REFS}/axes_identity.png ${REFS}/axes_yaw_90.png
  --diff ${OUT}/compare_differ.diff.png STDOUT "result: differ\ndiff image: ")
quatview_cli_test(compare_sizes_differ EXIT 2 ONE_LINE ARGS compare ${REFS}/axes_ortho_wide.png ${REFS}/axes_identity.png
  STDERR "axes_ortho_wide.png: size 640x360 differs from the reference's 512x512")
quatview_cli_test(compare_unreadable EXIT 2 ONE_LINE ARGS compare ${DATA}/not_gltf.gltf ${REFS}/axes_identity.png
  STDERR "not_gltf.gltf: not a PNG file")

# Determinism: the same input and flags give the same PNG bytes.
add_test(NAME render.deterministic
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DMODEL=${QUATVIEW_MODELS}/hierarchy_textured.gltf
                 -DOUTPUT_DIR=${OUT} -P ${CMAKE_CURRENT_SOURCE_DIR}/deterministic_test.cmake)
set_tests_properties(render.deterministic PROPERTIES FIXTURES_REQUIRED models)
# With the transmission pass (its target, mip levels and refraction), a volume and its attenuation.
add_test(NAME render.deterministic_transmission
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DMODEL=${PROJECT_SOURCE_DIR}/assets/tinted_glass.gltf
                 -DOUTPUT_DIR=${OUT} -DNAME=deterministic_transmission -P ${CMAKE_CURRENT_SOURCE_DIR}/deterministic_test.cmake)

# The viewer without a display: exit 2 and advice, no crash.
add_test(NAME cli.view_without_display
         COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 -DONE_LINE=ON
                 "-DEXPECT_STDERR=^quatview: error: view: no display to open a window on \\(DISPLAY is not set\\); render offscreen with `quatview render MODEL -o OUT.png`, or run the window under a virtual X server: `xvfb-run -a quatview view MODEL`\n$"
                 "-DCOMMAND=${CMAKE_COMMAND};-E;env;--unset=DISPLAY;--unset=WAYLAND_DISPLAY;$<TARGET_FILE:quatview>"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
quatview_cli_test(view_bad_replay EXIT 2 ONE_LINE ARGS view --replay ${DATA}/invalid_json.gltf
  STDERR "invalid_json.gltf: invalid JSON: ")
quatview_cli_test(view_benchmark_needs_replay EXIT 2 ONE_LINE ARGS view --benchmark
  STDERR "--benchmark: needs --replay EVENTS.json to time")

# Files the fuzzer found (tests/fuzz/README.md): each is a clear error now, never a crash or a
# runaway allocation.
set(FUZZ ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions)
# An image that cannot be decoded is drawn without, with a warning (the validator reads only its header).
quatview_cli_test(fuzz_png_idat_length EXIT 0 ARGS info ${FUZZ}/png_idat_length.gltf
  STDERR "images\\[0\\]: could not be decoded \\(PNG chunk IDAT at byte 33 declares 603979908 bytes but only 0 follow\\)")
quatview_cli_test(fuzz_image_bufferview_out_of_buffer EXIT 2 ONE_LINE ARGS info ${FUZZ}/image_bufferview_out_of_buffer.gltf
  STDERR "bufferViews\\[0\\]: bytes 65536 \\+ 4096 do not fit buffers\\[0\\] \\(4 bytes\\)")
quatview_cli_test(fuzz_buffer_uri_directory EXIT 2 ONE_LINE ARGS info ${FUZZ}/buffer_uri_directory.gltf
  STDERR "buffers\\[0\\]\\.uri: cannot read \"\\.\": cannot open: a directory")
quatview_cli_test(fuzz_glb_buffer_zero_length EXIT 2 ONE_LINE ARGS info ${FUZZ}/glb_buffer_zero_length.glb
  STDERR "buffers\\[0\\]\\.byteLength: value 0 is out of range")
quatview_cli_test(fuzz_deep_extras EXIT 2 ONE_LINE ARGS info ${FUZZ}/deep_extras.gltf
  STDERR "JSON nested more than 128 levels deep")
quatview_cli_test(fuzz_zero_filled_accessor_shared EXIT 2 ONE_LINE ARGS info ${FUZZ}/zero_filled_accessor_shared.gltf
  STDERR "meshes\\[0\\]\\.primitives\\[24\\]: its 349525 triangles \\(drawn by nodes\\[0\\]\\) would take the model past the limit of 8388608 triangles")
quatview_cli_test(fuzz_textures_share_one_image EXIT 2 ONE_LINE ARGS info ${FUZZ}/textures_share_one_image.gltf
  STDERR "textures\\[64\\]: its RGBA copy of images\\[0\\] \\(4194304 bytes\\) would take the model past the limit of 268435456 image-bytes")

# verify: the orientation read back from the pixels.
quatview_cli_test(verify_match EXIT 0 ARGS verify --axis-angle 0.2,1,0.4,133
  STDOUT "recovered: [^\n]*\nrecovered axis-angle: [^\n]*\npixels: [0-9]+, rms residual: [^\n]*\nerror: 0\\.000[0-9]+ deg \\(allowed 0\\.05\\)\nresult: match")
quatview_cli_test(verify_glb_ortho EXIT 0 ARGS verify ${QUATVIEW_MODELS}/letter_f.glb --orientation 0.5,0.5,-0.5,0.5
  --projection ortho STDOUT "result: match")
quatview_cli_test(verify_needs_orientation EXIT 2 ONE_LINE ARGS verify
  STDERR "verify: needs the requested orientation: --orientation W,X,Y,Z or --axis-angle X,Y,Z,DEG")
add_test(NAME cli.verify_images
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DOUTPUT_DIR=${QUATVIEW_TEST_OUTPUT_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/verify_test.cmake)
set_tests_properties(cli.verify_images PROPERTIES LABELS cli)

# The ways to ask for one rotation give one image: --axis-angle, --orientation, and two flags composed.
add_test(NAME cli.same_rotation_same_image
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DOUTPUT_DIR=${QUATVIEW_TEST_OUTPUT_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/same_rotation_test.cmake)
set_tests_properties(cli.same_rotation_same_image PROPERTIES LABELS cli)

# A sequence killed by a real SIGTERM / SIGINT: no temporary left, the finished frames intact.
foreach(sig TERM INT)
  add_test(NAME cli.sequence_killed_by_${sig}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/signal_test.py $<TARGET_FILE:quatview> ${sig})
  set_tests_properties(cli.sequence_killed_by_${sig} PROPERTIES LABELS cli)
endforeach()

# The largest width the GL implementation draws works (llvmpipe: 16384), with a small height.
quatview_cli_test(render_max_width EXIT 0 ARGS render -o ${OUT}/max_width.png --size 16384x4)
quatview_cli_test(size_past_frame_budget EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --size 12000x12000
  STDERR "^quatview: error: --size: 12000x12000 needs 5760000000 bytes of frame memory, more than the limit of 1073741824 \\(--max-frame-bytes\\)\n$")
# A frame that draws a transmissive primitive counts the transmission target too, once the model is known.
quatview_cli_test(transmission_past_frame_budget EXIT 2 ONE_LINE ARGS render ${PROJECT_SOURCE_DIR}/assets/tinted_glass.gltf
  -o ${OUT}/never.png --size 4000x4000 --max-frame-bytes 700000000
  STDERR "^quatview: error: --size: 4000x4000 needs 896000000 bytes of frame memory with the transmission pass, more than the limit of 700000000 \\(--max-frame-bytes\\)\n$")
quatview_cli_test(tolerance_not_whole EXIT 2 ONE_LINE ARGS compare ${REFS}/axes_identity.png ${REFS}/axes_identity.png
  --tolerance 3.5 STDERR "^quatview: error: --tolerance: \"3.5\" is not a whole number from 0 to 255\n$")
quatview_cli_test(diff_is_input EXIT 2 ONE_LINE ARGS compare ${REFS}/axes_identity.png ${REFS}/axes_yaw_90.png
  --diff ${REFS}/axes_yaw_90.png STDERR "--diff: \"[^\n]*axes_yaw_90.png\" is the same file as REFERENCE")
quatview_cli_test(validate_help EXIT 0 ARGS help validate STDOUT "quatview validate MODEL\\.\\.\\. \\[--json\\].*--limit NAME=N")

# What goes to stderr (docs/CLI.md, "What goes to stderr"): --quiet drops warnings but never the one line
# of an error; --verbose adds what was loaded, the backend and each step's time; both together are refused.
quatview_cli_test(quiet_drops_warnings EXIT 0 ARGS render -o ${OUT}/quiet.png --size 16x16 --orientation 2,0,0,0 --quiet
  STDERR "^$")
quatview_cli_test(quiet_keeps_the_error EXIT 2 ONE_LINE ARGS render -o ${OUT}/never.png --orientation 0,0,0,0 --quiet
  STDERR "^quatview: error: --orientation: \"0,0,0,0\" is a zero quaternion, which is no rotation\n$")
quatview_cli_test(quiet_info_load_warning EXIT 0 ARGS info ${DATA}/no_position.gltf --quiet STDERR "^$"
  STDOUT "skippedPrimitives: 1\n")
quatview_cli_test(verbose_render EXIT 0 ARGS render ${QUATVIEW_MODELS}/letter_f.glb -o ${OUT}/verbose.png --size 32x32 --verbose
  STDERR "^quatview: loaded [^\n]*letter_f.glb: 1 nodes, 1 meshes, 20 vertices, 36 triangles, 1 materials, 0 textures, 0 animations \\([0-9.]+ ms\\)\nquatview: OpenGL context: [a-z]+ [^\n]*\\([0-9.]+ ms\\)\nquatview: drew 32x32 \\([0-9.]+ ms\\)\nquatview: wrote [^\n]*verbose.png\n$")
quatview_cli_test(verbose_verify EXIT 0 ARGS verify --axis-angle 0,1,0,30 --size 64x64 --verbose
  STDERR "quatview: loaded [^\n]*quatview_axes.gltf: [^\n]* triangles[^\n]*\nquatview: OpenGL context: ")
quatview_cli_test(quiet_and_verbose EXIT 2 ONE_LINE ARGS info --quiet --verbose
  STDERR "^quatview: error: --verbose: contradicts --quiet\n$")
quatview_cli_test(quiet_in_help EXIT 0 ARGS help compare STDOUT "--json .*--quiet .*--verbose ")

# The format follows the extension (docs/CLI.md, "Outputs").
quatview_cli_test(output_extension_jpg EXIT 2 ONE_LINE ARGS render -o ${OUT}/out.jpg
  STDERR "^quatview: error: -o: quatview writes PNG or WebP here: \"[^\n]*out.jpg\" has the extension .jpg \\(give it .png or .webp; .pfm is for --shading coordinates\\)\n$")
quatview_cli_test(sequence_pattern_extension EXIT 2 ONE_LINE ARGS render --turntable 2 -o ${OUT}/f_%d.jpg
  STDERR "^quatview: error: -o: quatview writes PNG or WebP here: \"[^\n]*f_%d.jpg\" has the extension .jpg \\(give it .png or .webp; a sequence is PNG frames or one animated WebP\\)\n$")

# -o - and a MODEL of -, through real pipes; --bits 16 honoured or refused; --json for compare and verify.
add_test(NAME cli.standard_streams
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/stdio_test.py $<TARGET_FILE:quatview>
                 ${QUATVIEW_MODELS} ${OUT})
add_test(NAME cli.bits16
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/bits_test.py $<TARGET_FILE:quatview>
                 ${QUATVIEW_MODELS}/bench_100k.glb ${OUT})
add_test(NAME cli.json
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/json_test.py $<TARGET_FILE:quatview> ${REFS} ${OUT})
set_tests_properties(cli.standard_streams cli.bits16 cli.json PROPERTIES FIXTURES_REQUIRED models LABELS cli)
# Several models (issue 19): one report each (--json: one object a line, JSON Lines), the exit status the
# worst; an unreadable one is its error line and the next model follows.
set(AXES ${PROJECT_SOURCE_DIR}/assets/quatview_axes.gltf)
# A property of the wrong type is one issue, however many checks read it.
quatview_cli_test(validate_type_reported_once EXIT 1 ARGS validate ${DATA}/validation/extensions_used_not_array.gltf
  STDOUT "TYPE_MISMATCH: extensionsUsed: [^\n]*\n[^\n]*: 1 error, 0 warnings\n$")
quatview_cli_test(validate_several EXIT 1 ARGS validate ${AXES} ${DATA}/validation/accessor_max_wrong.gltf ${AXES}
  STDOUT "quatview_axes.gltf: 0 errors, 0 warnings\n.*accessor_max_wrong.gltf: [1-9][0-9]* errors?, .*quatview_axes.gltf: 0 errors, 0 warnings\n$")
quatview_cli_test(validate_several_json EXIT 1 ARGS validate ${AXES} ${DATA}/validation/accessor_max_wrong.gltf --json
  STDOUT "^{\"file\":\"[^\n]*quatview_axes.gltf\",\"errors\":0,[^\n]*}\n{\"file\":\"[^\n]*accessor_max_wrong.gltf\",\"errors\":[1-9][^\n]*}\n$")
quatview_cli_test(validate_several_unreadable EXIT 2 ONE_LINE ARGS validate ${DATA}/does_not_exist.gltf
  ${DATA}/validation/accessor_max_wrong.gltf STDERR "does_not_exist.gltf: " STDOUT "accessor_max_wrong.gltf: ")
quatview_cli_test(info_several_json EXIT 2 ONE_LINE ARGS info ${AXES} ${DATA}/node_cycle.gltf ${AXES} --json
  STDERR "node_cycle.gltf: nodes\\[0\\]: node 0 is its own ancestor"
  STDOUT "^{\"file\":[^\n]*}\n{\"file\":[^\n]*}\n$")
# A flag of one value given twice names both; a tiny axis is a direction (it was exit 3, an internal error).
quatview_cli_test(output_given_twice EXIT 2 ONE_LINE ARGS render -o ${OUT}/x.png -o ${OUT}/y.png
  STDERR "^quatview: error: -o: is given twice \\(\"[^\"]*x.png\" and \"[^\"]*y.png\"\\); it takes one value\n$")
quatview_cli_test(axis_angle_tiny_axis EXIT 0 ARGS render --axis-angle 1e-300,0,0,90 --size 32x32
  -o ${OUT}/axis_tiny.png)
quatview_cli_test(axis_angle_zero_axis EXIT 2 ONE_LINE ARGS render --axis-angle 0,0,0,90 -o ${OUT}/never.png
  STDERR "^quatview: error: --axis-angle: \"0,0,0,90\" has a zero axis\n$")
# A quaternion of any size is a direction: the norm warned of, the unit quaternion drawn.
quatview_cli_test(orientation_tiny_quaternion EXIT 0 ARGS render --orientation 1e-30,0,0,0 --size 32x32
  -o ${OUT}/orientation_tiny.png
  STDERR "^quatview: warning: --orientation 1e-30,0,0,0 has norm 1e-30; normalised to 1,0,0,0\n$")
quatview_cli_test(orientation_huge_quaternion EXIT 0 ARGS render --orientation 1e39,0,0,0 --size 32x32
  -o ${OUT}/orientation_huge.png
  STDERR "^quatview: warning: --orientation 1e39,0,0,0 has norm 1e\\+39; normalised to 1,0,0,0\n$")
