# quatview verify on images captured elsewhere: coordinates + depth written by `render`, read back,
# the right orientation matches (16-bit and 8-bit PNG) and one 0.5 degree off is reported (exit 1).
set(c16 ${OUTPUT_DIR}/verify_coordinates16.png)
set(c8 ${OUTPUT_DIR}/verify_coordinates8.png)
set(depth ${OUTPUT_DIR}/verify_depth.pfm)
execute_process(COMMAND ${QUATVIEW} render --shading coordinates --bits 16 --axis-angle 1,2,3,77 -o ${c16} --depth ${depth}
                RESULT_VARIABLE a)
execute_process(COMMAND ${QUATVIEW} render --shading coordinates --axis-angle 1,2,3,77 -o ${c8} RESULT_VARIABLE b)
if(NOT a EQUAL 0 OR NOT b EQUAL 0)
  message(FATAL_ERROR "render failed: ${a} ${b}")
endif()
foreach(case "${c16};1,2,3,77;0" "${c8};1,2,3,77;0" "${c16};1,2,3,77.5;1")
  list(GET case 0 image)
  list(GET case 1 axisAngle)
  list(GET case 2 expected)
  execute_process(COMMAND ${QUATVIEW} verify --axis-angle ${axisAngle} --image ${image} --depth ${depth}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${image} vs ${axisAngle}:\n${out}${err}")
  if(NOT code EQUAL expected)
    message(FATAL_ERROR "verify ${image} --axis-angle ${axisAngle} exited ${code}, expected ${expected}")
  endif()
endforeach()
