# Compressed assets from real pipelines (tests/compressed/run.py says what each case checks): gltfpack
# runs live (a Debian package); glTF-Transform's outputs are committed in fixtures/ (make_fixtures.sh),
# and when gltf-transform is installed compressed.fixtures checks they are what it makes today.
# numpy (Debian python3-numpy): the interpreter CMake found, else Debian's own python3 (as tests/pbr).
set(COMPRESSED_PYTHON ${Python3_EXECUTABLE})
execute_process(COMMAND ${COMPRESSED_PYTHON} -c "import numpy" RESULT_VARIABLE compressed_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT compressed_numpy EQUAL 0)
  set(COMPRESSED_PYTHON /usr/bin/python3)
endif()
find_program(GLTFPACK_EXECUTABLE gltfpack REQUIRED)  # scripts/setup.sh installs it
find_program(GLTF_TRANSFORM_EXECUTABLE gltf-transform)
execute_process(COMMAND ${COMPRESSED_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run.py --list
                OUTPUT_VARIABLE compressed_cases OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run.py)
foreach(name IN LISTS compressed_cases)
  if(name STREQUAL "fixtures" AND NOT GLTF_TRANSFORM_EXECUTABLE)
    continue()  # the committed fixtures are still tested by every other case
  endif()
  add_test(NAME compressed.${name}
           COMMAND ${COMPRESSED_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run.py ${name} --quatview $<TARGET_FILE:quatview>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
  set_tests_properties(compressed.${name} PROPERTIES LABELS "compressed;render")
endforeach()
