# Regenerates the validation corpus into OUT and fails when any file differs from tests/data/validation.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${PYTHON} ${SOURCE}/tests/validation/make_cases.py --out ${OUT} RESULT_VARIABLE code
                OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "make_cases.py failed (${code})")
endif()
file(GLOB generated RELATIVE ${OUT} ${OUT}/*)
foreach(name IN LISTS generated)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT}/${name} ${SOURCE}/tests/data/validation/${name}
                  RESULT_VARIABLE differs)
  if(differs)
    message(FATAL_ERROR "tests/data/validation/${name} is not what make_cases.py writes; run it and commit")
  endif()
endforeach()
message(STATUS "${OUT}: every generated file matches")
