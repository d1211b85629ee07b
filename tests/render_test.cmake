# One render test (see quatview_render_test in tests/CMakeLists.txt). Variables:
#   QUATVIEW, MODEL, ARGS (;-list), REFERENCE, OUTPUT_DIR, NAME, TOLERANCE and MAX_FRACTION (optional:
#   the compare command's defaults otherwise),
#   EXPECT (match | differ: the negative twin, rendered off by a small extra rotation).
# A missing reference writes a candidate and fails; QUATVIEW_UPDATE_REFERENCES=1 in the environment
# writes the reference instead (scripts/update-references).
# QUATVIEW_TEST_BACKEND=osmesa|egl|auto in the environment runs the test on that backend (docs/TESTING.md).
set(backend)
if(DEFINED ENV{QUATVIEW_TEST_BACKEND})
  set(backend --backend $ENV{QUATVIEW_TEST_BACKEND})
endif()
set(actual ${OUTPUT_DIR}/${NAME}.png)
set(diff ${OUTPUT_DIR}/${NAME}.diff.png)
file(REMOVE ${actual} ${diff})
execute_process(COMMAND ${QUATVIEW} render ${MODEL} -o ${actual} ${ARGS} ${backend}
                RESULT_VARIABLE rendered ERROR_VARIABLE render_errors)
if(NOT rendered EQUAL 0)
  message(FATAL_ERROR "quatview render failed (${rendered}): ${render_errors}")
endif()

if(EXPECT STREQUAL "match" AND NOT EXISTS ${REFERENCE})
  if("$ENV{QUATVIEW_UPDATE_REFERENCES}" STREQUAL "1")
    file(COPY_FILE ${actual} ${REFERENCE})
    message(STATUS "wrote reference ${REFERENCE}")
    return()
  endif()
  set(candidate ${OUTPUT_DIR}/${NAME}.candidate.png)
  file(COPY_FILE ${actual} ${candidate})
  message(FATAL_ERROR "no reference ${REFERENCE}; candidate written to ${candidate} "
                      "(look at it, then run scripts/update-references to accept it)")
endif()

set(tolerances)
if(TOLERANCE)
  list(APPEND tolerances --tolerance ${TOLERANCE})
endif()
if(MAX_FRACTION)
  list(APPEND tolerances --max-fraction ${MAX_FRACTION})
endif()
execute_process(COMMAND ${QUATVIEW} compare ${actual} ${REFERENCE} --diff ${diff} ${tolerances}
                RESULT_VARIABLE compared OUTPUT_VARIABLE metrics ERROR_VARIABLE compare_errors)
message(STATUS "${metrics}")
if(EXPECT STREQUAL "match")
  if(NOT compared EQUAL 0)
    if("$ENV{QUATVIEW_UPDATE_REFERENCES}" STREQUAL "1")
      file(COPY_FILE ${actual} ${REFERENCE} ONLY_IF_DIFFERENT)
      message(STATUS "updated reference ${REFERENCE}")
      return()
    endif()
    message(FATAL_ERROR "${NAME}: the render differs from ${REFERENCE} (exit ${compared}) ${compare_errors}\n"
                        "  actual: ${actual}\n  diff:   ${diff}")
  endif()
  file(REMOVE ${diff})
else()
  # The same view a little off must be caught by this tolerance, or the tolerance proves nothing.
  if(NOT compared EQUAL 1)
    message(FATAL_ERROR "${NAME}: a view off by ${ARGS} was not reported as different (exit ${compared}) "
                        "${compare_errors}: the tolerance is too loose\n  actual: ${actual}")
  endif()
endif()
