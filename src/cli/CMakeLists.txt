# quatview_cli: the command line: its values (values), the option table (option_table), parsing into
# one command's checked options (options, checks), the help (help), the generated man page and
# completions (quatview_option_docs), and what goes to stderr (messages).
quatview_layer(cli SOURCES values.cpp option_table.cpp options.cpp checks.cpp help.cpp option_docs.cpp messages.cpp
               DEPENDS gltf viewer render host verify image scene core)
add_executable(quatview_option_docs generate_option_docs.cpp)
target_link_libraries(quatview_option_docs PRIVATE quatview_cli quatview_warnings)
