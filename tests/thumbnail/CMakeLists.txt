# The thumbnailer's watchdog (timeout_test.py): a timeout during the PNG's write leaves no temporary.
add_library(quatview_test_slow_rename MODULE slow_rename.c)
target_link_libraries(quatview_test_slow_rename PRIVATE ${CMAKE_DL_LIBS})
add_test(NAME thumbnail.timeout_during_write
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/timeout_test.py --quatview $<TARGET_FILE:quatview>
                 --shim $<TARGET_FILE:quatview_test_slow_rename> --model ${PROJECT_SOURCE_DIR}/assets/quatview_axes.gltf
                 --workdir ${QUATVIEW_TEST_OUTPUT_DIR}/thumbnail.timeout_during_write)
set_tests_properties(thumbnail.timeout_during_write PROPERTIES TIMEOUT 90)
