# Each folder of src/ is one layer, built by quatview_layer() as the static library quatview_FOLDER.
# A layer names the layers it builds on (DEPENDS); those are linked, and they are also the only folders
# its files may #include from (with what they build on in turn). check_layers.cmake checks the includes
# against these declarations at every build, so the direction stays one way.
#
#   quatview_layer(FOLDER SOURCES file... [DEPENDS layer...] [PUBLIC lib...] [PRIVATE lib...])
function(quatview_layer folder)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;PUBLIC;PRIVATE" ${ARGN})
  add_library(quatview_${folder} STATIC ${L_SOURCES})
  target_include_directories(quatview_${folder} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  set(layers)
  foreach(dep IN LISTS L_DEPENDS)
    list(APPEND layers quatview_${dep})
  endforeach()
  target_link_libraries(quatview_${folder} PUBLIC ${layers} ${L_PUBLIC} PRIVATE ${L_PRIVATE} quatview_warnings)
  quatview_layer_rule(${folder} ${L_DEPENDS})
endfunction()

# Records that FOLDER's files may include from DEPENDS (and what those build on), for a folder that is not
# built by quatview_layer() (the window module).
function(quatview_layer_rule folder)
  string(REPLACE ";" "," deps "${ARGN}")
  set_property(GLOBAL APPEND PROPERTY QUATVIEW_LAYER_RULES "${folder}:${deps}")
endfunction()

# The check, once every layer is declared: a target built with everything, and a test.
function(quatview_check_layers)
  get_property(rules GLOBAL PROPERTY QUATVIEW_LAYER_RULES)
  string(REPLACE ";" "|" rules "${rules}")
  set(stamp ${PROJECT_BINARY_DIR}/layers.checked)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.h ${PROJECT_SOURCE_DIR}/src/*.cpp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} "-DRULES=${rules}" -DSRC=${PROJECT_SOURCE_DIR}/src
            -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${sources} ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
    COMMENT "Checking that every layer includes only from the layers it builds on"
    VERBATIM)
  add_custom_target(quatview_layers ALL DEPENDS ${stamp})
  set(QUATVIEW_LAYER_RULES_TEXT "${rules}" PARENT_SCOPE)
endfunction()
