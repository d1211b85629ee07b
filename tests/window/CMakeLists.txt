# Window tests: the real `quatview view` window under Xvfb, driven with xdotool as a person would
# use it, checked against `quatview render` at the orientation the arcball predicts (window_test.py
# says what each case proves). One CTest test per case, each in its own X server:
#   xvfb-run -a -n N -s "-screen 0 1280x1024x24" python3 window_test.py CASE --quatview ... --workdir ...
# scripts/setup.sh installs what they need (xvfb, xauth, xdotool, python3-xlib, twm); without it they
# are listed but DISABLED, with a message here.
find_program(QUATVIEW_XVFB_RUN xvfb-run)
find_program(QUATVIEW_XDOTOOL xdotool)
find_program(QUATVIEW_TWM twm)
set(window_script ${CMAKE_CURRENT_SOURCE_DIR}/window_test.py)
execute_process(COMMAND ${Python3_EXECUTABLE} ${window_script} --help
                RESULT_VARIABLE window_script_rc OUTPUT_QUIET ERROR_VARIABLE window_script_error)

set(window_missing "")
if(NOT QUATVIEW_XVFB_RUN)
  list(APPEND window_missing "xvfb-run (Debian: xvfb, xauth)")
endif()
if(NOT QUATVIEW_XDOTOOL)
  list(APPEND window_missing "xdotool")
endif()
if(NOT window_script_rc EQUAL 0)
  string(STRIP "${window_script_error}" window_script_error)
  string(REGEX MATCH "[^\n]*$" window_script_error "${window_script_error}")  # the exception's line
  list(APPEND window_missing "python3-xlib (${window_script_error})")
endif()
if(window_missing)
  string(REPLACE ";" ", " window_missing_text "${window_missing}")
  message(STATUS "quatview: window tests DISABLED, missing: ${window_missing_text} (scripts/setup.sh installs them)")
endif()
if(NOT QUATVIEW_TWM)
  message(STATUS "quatview: window.minimise DISABLED, missing: twm (the window manager that iconifies)")
endif()

set(window_xvfb_run xvfb-run)
if(QUATVIEW_XVFB_RUN)
  set(window_xvfb_run ${QUATVIEW_XVFB_RUN})
endif()
set(window_server 140)  # xvfb-run -a searches for a free display from here: each test starts elsewhere
# quatview_window_test(CASE [SCREEN WxHxD] [NEEDS_WM] [ARGS window_test.py's own flags...])
function(quatview_window_test case)
  cmake_parse_arguments(T "NEEDS_WM" "SCREEN" "ARGS" ${ARGN})
  if(NOT T_SCREEN)
    set(T_SCREEN 1280x1024x24)
  endif()
  set(name window.${case})
  add_test(NAME ${name}
           COMMAND ${window_xvfb_run} -a -n ${window_server} -s "-screen 0 ${T_SCREEN}"
                   ${Python3_EXECUTABLE} ${window_script} ${case} --quatview $<TARGET_FILE:quatview>
                   --workdir ${QUATVIEW_TEST_OUTPUT_DIR}/${name} --models ${QUATVIEW_MODELS} ${T_ARGS})
  math(EXPR next "${window_server} + 3")
  set(window_server ${next} PARENT_SCOPE)
  # Sanitizer builds (scripts/test --sanitize): no leak check here. At exit GLFW unloads Mesa's
  # swrast_dri.so (GLX), which leaves two 56-byte blocks behind; LeakSanitizer can then no longer
  # name the unloaded library, so no suppression can match them. ASan and UBSan errors still fail
  # these tests; the leak check of our code runs in the offscreen tests.
  set_tests_properties(${name} PROPERTIES LABELS window FIXTURES_REQUIRED models TIMEOUT 120
                       ENVIRONMENT "ASAN_OPTIONS=abort_on_error=0:detect_leaks=0")
  if(window_missing OR (T_NEEDS_WM AND NOT QUATVIEW_TWM))
    set_tests_properties(${name} PROPERTIES DISABLED TRUE)
  endif()
endfunction()

quatview_window_test(drag_inside)
quatview_window_test(drag_rim)
quatview_window_test(drag_constrained)
quatview_window_test(replay)
quatview_window_test(resize)
quatview_window_test(minimise NEEDS_WM)
quatview_window_test(drop)
# Viewer bugs these cases found, now fixed (each case's docstring says what it guards):
quatview_window_test(quick_drag_press_position SCREEN 1920x1080x24)
quatview_window_test(restore_redraw NEEDS_WM)
quatview_window_test(minimised_idle NEEDS_WM)
# It measures CPU use over a second: alone, or other tests' load counts against it.
set_tests_properties(window.minimised_idle PROPERTIES RUN_SERIAL TRUE)
# Hostile input in the window (issue 8): replays that run, write failures, drops that fail.
quatview_window_test(replay_many_keys)
quatview_window_test(write_failures)
quatview_window_test(hud_overlong_number)
# The file's animation and the light (issues 9 and 10).
quatview_window_test(animation_playback)
quatview_window_test(animation_keys)
quatview_window_test(hud_animation)
set_tests_properties(window.hud_animation PROPERTIES RUN_SERIAL TRUE)  # clicks the HUD: alone, as above
# It types into the HUD with xdotool: alone, so no other test's load delays the keystrokes.
set_tests_properties(window.hud_overlong_number PROPERTIES RUN_SERIAL TRUE)
# The window while the pointer moves the view (issue 11): drafts, then the full frame.
quatview_window_test(drag_draft)
# The viewer at first sight (issue 12): the HUD on the first frame, inside the window and off the model,
# scaled, the axes gizmo, the model folder (Page Down/Up), --watch, the grid and the wireframe.
quatview_window_test(hud_first_frame)
quatview_window_test(hud_layout)
quatview_window_test(hud_scale SCREEN 1920x1080x24)
quatview_window_test(gizmo)
quatview_window_test(model_folder)
quatview_window_test(watch)
# The ground grid (G) and the wireframe (W) against render --grid / --wireframe, byte for byte.
quatview_window_test(overlays)
# View presets, typed orientations and the orbit (issue 23).
quatview_window_test(view_presets)
quatview_window_test(hud_typed_orientation)
set_tests_properties(window.hud_typed_orientation PROPERTIES RUN_SERIAL TRUE)  # types into the HUD: alone
quatview_window_test(orbit_drag)
# A HUD that tells the truth and stays out of the way, open and recent files (issue 23, items 6 and 7;
# tests/window/cases_hud.py). They type into and click the HUD, or time frames: alone.
quatview_window_test(hud_resize SCREEN 1920x1200x24)
quatview_window_test(hud_frame_times)
quatview_window_test(hud_modes)
quatview_window_test(hud_help)
quatview_window_test(hud_warnings)
quatview_window_test(hud_screenshot_with_hud)
quatview_window_test(hud_open_file)
quatview_window_test(reset_display)
set_tests_properties(window.hud_resize window.hud_frame_times window.hud_modes window.hud_open_file
                     PROPERTIES RUN_SERIAL TRUE)
# The idle window gives its free heap pages back (window/heap_policy.h): malloc_trim preloaded with one
# that logs each call (trim_counter.cpp). Not in sanitizer builds, whose allocator is not glibc's.
if(NOT QUATVIEW_SANITIZE)
  add_library(quatview_test_trim_counter MODULE trim_counter.cpp)
  target_link_libraries(quatview_test_trim_counter PRIVATE ${CMAKE_DL_LIBS})
  set_target_properties(quatview_test_trim_counter PROPERTIES PREFIX "")
  quatview_window_test(idle_trim ARGS --trim-counter $<TARGET_FILE:quatview_test_trim_counter>)
endif()
# No Xvfb needed: the executable's libraries, `view` without its module, and with a module of another
# interface version or of none (stale_module.cpp, loaded through the real loader).
find_program(QUATVIEW_READELF readelf REQUIRED)
foreach(kind stale unversioned)
  add_library(quatview_test_${kind}_module MODULE stale_module.cpp)
  target_include_directories(quatview_test_${kind}_module PRIVATE
                             $<TARGET_PROPERTY:quatview_commands,INTERFACE_INCLUDE_DIRECTORIES>)
  set_target_properties(quatview_test_${kind}_module PROPERTIES PREFIX "")
endforeach()
target_compile_definitions(quatview_test_stale_module PRIVATE QUATVIEW_STALE_INTERFACE)
add_test(NAME window.module_split
         COMMAND ${CMAKE_COMMAND} -DQUATVIEW=$<TARGET_FILE:quatview> -DREADELF=${QUATVIEW_READELF}
                 -DSTALE_MODULE=$<TARGET_FILE:quatview_test_stale_module>
                 -DUNVERSIONED_MODULE=$<TARGET_FILE:quatview_test_unversioned_module>
                 -DWORKDIR=${QUATVIEW_TEST_OUTPUT_DIR}/window.module_split/bin -P ${CMAKE_CURRENT_SOURCE_DIR}/module_test.cmake)
# Picking and measuring (issue 23, items 2, 3, 12: tests/window/cases_picking.py).
quatview_window_test(picking)
set_tests_properties(window.picking PROPERTIES RUN_SERIAL TRUE)
# The scene outline (cases_outline.py): clicks on its toggles against render --hide/--isolate/--frame-node.
quatview_window_test(outline_hide_isolate)
set_tests_properties(window.outline_hide_isolate PROPERTIES RUN_SERIAL TRUE)  # clicks the HUD: alone
# A whole session (cases_session.py): picks, a measurement, a hidden part, a view preset, replayed twice.
quatview_window_test(session_replay)
set_tests_properties(window.session_replay PROPERTIES RUN_SERIAL TRUE)  # clicks the HUD: alone
