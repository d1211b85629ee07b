# quatview_viewer: what input means in the viewer, GL-free and GLFW-free: the controller (arcball, pan,
# zoom, keys, playback), its Control events, recordings, the HUD's layout, the model folder and --watch.
quatview_layer(viewer SOURCES viewer.cpp scene_outline.cpp viewer_keys.cpp viewer_control.cpp recording.cpp hud_layout.cpp hud_status.cpp recent_files.cpp file_browser.cpp model_folder.cpp file_watch.cpp orientation_draft.cpp selection.cpp
               DEPENDS core scene render)
