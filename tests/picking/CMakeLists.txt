# Picking and measuring from the command line (picking_test.py says what each case proves): render --pick
# and --measure against numpy's ray casts from the same camera, with failing twins.
# numpy (Debian python3-numpy): the interpreter CMake found, else Debian's own python3 (as tests/pbr).
set(PICKING_PYTHON ${Python3_EXECUTABLE})
execute_process(COMMAND ${PICKING_PYTHON} -c "import numpy" RESULT_VARIABLE picking_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT picking_numpy EQUAL 0)
  set(PICKING_PYTHON /usr/bin/python3)
endif()
foreach(case parts measure background refused animated)
  add_test(NAME picking.${case}
           COMMAND ${PICKING_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/picking_test.py $<TARGET_FILE:quatview>
                   ${QUATVIEW_TEST_OUTPUT_DIR}/picking ${case})
  set_tests_properties(picking.${case} PROPERTIES LABELS render)
endforeach()
