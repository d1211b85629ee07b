# The scene outline from the command line (outline_test.py says what each case proves): --hide,
# --isolate and --frame-node against generated reference files, batch keys, verify, bad nodes.
foreach(case hide isolate frame batch verify unknown)
  add_test(NAME outline.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/outline_test.py $<TARGET_FILE:quatview>
                   ${QUATVIEW_TEST_OUTPUT_DIR}/outline ${case})
  set_tests_properties(outline.${case} PROPERTIES LABELS render)
endforeach()
# The outline model's unit test reads the same generated file.
add_test(NAME outline.model
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/outline_model.py
                 ${QUATVIEW_TEST_OUTPUT_DIR}/outline/outline_unit.gltf)
set_tests_properties(outline.model PROPERTIES FIXTURES_SETUP outline_model)
