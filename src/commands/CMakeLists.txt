# quatview_commands: what each command does (one file per command), the render session, batches, the
# caches, sequences, quatview's own resource files, and loading the window module for `view`.
quatview_layer(commands
  SOURCES commands.cpp render_command.cpp verify_command.cpp compare_command.cpp info_command.cpp animate_command.cpp
          validate_command.cpp thumbnail_command.cpp render_session.cpp scene_cache.cpp batch.cpp sequence.cpp
          resources.cpp window_module.cpp
  DEPENDS cli viewer verify render host gltf scene image core
  PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
# The build tree's fallback for quatview's own files (resources.h); an installed tree finds share/.
target_compile_definitions(quatview_commands PRIVATE QUATVIEW_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
