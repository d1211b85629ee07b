# The window side is a module loaded for `view` only. Variables: QUATVIEW (the executable), READELF,
# STALE_MODULE and UNVERSIONED_MODULE (stale_module.cpp), WORKDIR. Checks: (1) the executable's DT_NEEDED
# names no GLFW, GL, X11 or xcb library (and the module's names GLFW, so the check can fail: the same
# pattern must match there); (2) a copy of the executable without the module beside it fails `view` with
# exit 3 and one line naming where it looked; (3) with a module of another interface version, or of none,
# beside it, `view` is exit 3 and one line naming the module's path and both versions.
execute_process(COMMAND ${READELF} -d ${QUATVIEW} OUTPUT_VARIABLE exe RESULT_VARIABLE rc)
get_filename_component(folder ${QUATVIEW} DIRECTORY)
execute_process(COMMAND ${READELF} -d ${folder}/quatview-window.so OUTPUT_VARIABLE module RESULT_VARIABLE rc2)
if(NOT rc EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "readelf failed on ${QUATVIEW} or its module")
endif()
set(window_libraries "\\[lib(glfw|GL|GLX|OpenGL|X11|xcb)[.-]")
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" needed "${exe}")
string(REGEX MATCHALL "\\(NEEDED\\)[^\n]*" module_needed "${module}")
if("${needed}" MATCHES "${window_libraries}")
  message(FATAL_ERROR "the executable loads a window library at start-up:\n${needed}")
endif()
if(NOT "${module_needed}" MATCHES "${window_libraries}")
  message(FATAL_ERROR "the pattern finds no window library in the module either (the check cannot fail):\n${module_needed}")
endif()
message(STATUS "ok: the executable needs ${needed}; the module ${module_needed}")

file(REMOVE_RECURSE ${WORKDIR})
file(MAKE_DIRECTORY ${WORKDIR})
file(COPY ${QUATVIEW} DESTINATION ${WORKDIR})
execute_process(COMMAND ${CMAKE_COMMAND} -E env DISPLAY=:0 ${WORKDIR}/quatview view
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
get_filename_component(parent ${WORKDIR} DIRECTORY)
set(expected "^quatview: error: the window module is missing: no ${WORKDIR}/quatview-window.so or ${parent}/lib/quatview/quatview-window.so \\(`quatview render` works without it\\)\n$")
if(NOT code EQUAL 3 OR NOT err MATCHES "${expected}")
  message(FATAL_ERROR "view without its module: exit ${code}, stderr:\n${err}")
endif()
message(STATUS "ok: without the module: ${err}")

# The interface version this tree's executable needs: the one commands/window_module.h declares.
file(STRINGS ${CMAKE_CURRENT_LIST_DIR}/../../src/commands/window_module.h version_line
     REGEX "kWindowModuleInterface = [0-9]+;")
string(REGEX MATCH "[0-9]+" needed "${version_line}")
math(EXPR newer "${needed} + 1")
set(module_path ${WORKDIR}/quatview-window.so)
foreach(kind stale unversioned)
  if(kind STREQUAL "stale")
    file(COPY_FILE ${STALE_MODULE} ${module_path})
    set(what "is interface version ${newer}")
  else()
    file(COPY_FILE ${UNVERSIONED_MODULE} ${module_path})
    set(what "has no interface version \\(quatview_window_interface\\)")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env DISPLAY=:0 ${WORKDIR}/quatview view
                  RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
  set(expected "^quatview: error: the window module ${module_path} ${what}; this quatview needs interface version ${needed}: install the module built with it\n$")
  if(NOT code EQUAL 3 OR NOT err MATCHES "${expected}")
    message(FATAL_ERROR "view with a ${kind} module: exit ${code}, stderr:\n${err}\nexpected:\n${expected}")
  endif()
  message(STATUS "ok: with a ${kind} module: ${err}")
endforeach()
