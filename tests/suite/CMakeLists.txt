# quatview test SUITE (tests/suite/suite_test.py): each case a test, every check with a twin that fails.
foreach(case update_then_pass baselines shards jobs killed_update bad_suites progress)
  add_test(NAME suite.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/suite_test.py $<TARGET_FILE:quatview>
                   ${QUATVIEW_MODELS} ${QUATVIEW_TEST_OUTPUT_DIR}/suite ${case})
  set_tests_properties(suite.${case} PROPERTIES FIXTURES_REQUIRED models LABELS cli)
endforeach()
# Sequence cases (tests/suite/sequence_test.py): frame by frame against one animated WebP per case,
# the baselines read back by Pillow (Debian's python3-pil, which python3-skimage brings).
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import PIL" RESULT_VARIABLE no_pil OUTPUT_QUIET ERROR_QUIET)
set(SEQUENCE_PYTHON ${Python3_EXECUTABLE})
if(no_pil AND EXISTS /usr/bin/python3)
  set(SEQUENCE_PYTHON /usr/bin/python3)
endif()
foreach(case pass_and_frames keyframe_moved frame_count jobs_shards killed_update)
  add_test(NAME suite.sequence.${case}
           COMMAND ${SEQUENCE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/sequence_test.py $<TARGET_FILE:quatview>
                   ${QUATVIEW_MODELS} ${QUATVIEW_TEST_OUTPUT_DIR}/suite_sequence ${case})
  set_tests_properties(suite.sequence.${case} PROPERTIES FIXTURES_REQUIRED models LABELS cli)
endforeach()
