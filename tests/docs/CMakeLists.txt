# docs/QUATERNIONS.md's worked examples (its ```example blocks): the library (GoogleTest), numpy and the
# command line (quaternion_examples.py), and the twin that doctors one number at a time and must be
# caught by all three.
set(QUATERNIONS_DOC ${PROJECT_SOURCE_DIR}/docs/QUATERNIONS.md)
quatview_unit_test(quaternion_doc_test SOURCES quaternion_doc_test.cpp LIBS quatview_cli)
target_compile_definitions(quaternion_doc_test PRIVATE QUATVIEW_QUATERNIONS_DOC="${QUATERNIONS_DOC}")

# numpy (Debian python3-numpy): the interpreter CMake found, else Debian's own python3.
set(DOCS_PYTHON ${Python3_EXECUTABLE})
execute_process(COMMAND ${DOCS_PYTHON} -c "import numpy" RESULT_VARIABLE docs_numpy OUTPUT_QUIET ERROR_QUIET)
if(NOT docs_numpy EQUAL 0 AND EXISTS /usr/bin/python3)
  set(DOCS_PYTHON /usr/bin/python3)
endif()
set(DOCS_OUT ${QUATVIEW_TEST_OUTPUT_DIR}/docs)
add_test(NAME docs.quaternion_examples
         COMMAND ${DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/quaternion_examples.py $<TARGET_FILE:quatview>
                 ${QUATERNIONS_DOC} ${DOCS_OUT}/examples)
add_test(NAME docs.quaternion_examples.doctored
         COMMAND ${DOCS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/quaternion_examples.py $<TARGET_FILE:quatview>
                 ${QUATERNIONS_DOC} ${DOCS_OUT}/doctored --doctored $<TARGET_FILE:quaternion_doc_test>)
set_tests_properties(docs.quaternion_examples docs.quaternion_examples.doctored PROPERTIES LABELS docs)
