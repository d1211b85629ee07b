# render --batch (tests/batch/batch_test.py): each case a test, every job compared with its single render.
foreach(case identical defaults bad_jobs refused_outputs stdin model_edited write_failure usage)
  add_test(NAME batch.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.py $<TARGET_FILE:quatview>
                   ${QUATVIEW_MODELS} ${QUATVIEW_TEST_OUTPUT_DIR}/batch ${case})
  set_tests_properties(batch.${case} PROPERTIES FIXTURES_REQUIRED models LABELS cli)
endforeach()
quatview_unit_test(lru_cache_test SOURCES lru_cache_test.cpp LIBS quatview_commands)

# A benchmark, not a test (docs/PERFORMANCE.md, "Sequence frame rate"): built on request only.
add_executable(sequence_rate_bench EXCLUDE_FROM_ALL ${PROJECT_SOURCE_DIR}/bench/sequence_rate.cpp)
target_link_libraries(sequence_rate_bench PRIVATE quatview_render quatview_host quatview_gltf quatview_warnings)
