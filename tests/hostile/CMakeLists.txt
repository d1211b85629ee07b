# The hostile-input corpus (tests/hostile/hostile.py says what each case checks): one CTest test per case.
execute_process(COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py --list
                OUTPUT_VARIABLE hostile_cases OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/run.py
             ${CMAKE_CURRENT_SOURCE_DIR}/hostile.py)
file(GLOB case_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${case_files})
foreach(name IN LISTS hostile_cases)
  add_test(NAME hostile.${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run.py $<TARGET_FILE:quatview> ${name})
  set_tests_properties(hostile.${name} PROPERTIES LABELS hostile
                       ENVIRONMENT "QUATVIEW_SANITIZED=$<BOOL:${QUATVIEW_SANITIZE}>")
endforeach()
