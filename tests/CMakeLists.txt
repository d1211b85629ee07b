find_package(GTest REQUIRED)
include(GoogleTest)

set(QUATVIEW_TEST_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/output)
file(MAKE_DIRECTORY ${QUATVIEW_TEST_OUTPUT_DIR})

# quatview_unit_test(NAME SOURCES ... LIBS ...): one GoogleTest executable per module.
function(quatview_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main quatview_warnings)
  target_compile_definitions(${name} PRIVATE
    QUATVIEW_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    QUATVIEW_TEST_OUTPUT_DIR="${QUATVIEW_TEST_OUTPUT_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST)
endfunction()

quatview_unit_test(rotation_test SOURCES rotation_test.cpp LIBS quatview_core)
quatview_unit_test(image_test SOURCES image_test.cpp LIBS quatview_image)
