# quatview_cli: the command line: the option table, parsing into checked commands, help, the generated
# man page and completions (quatview_option_docs), and what goes to stderr (messages).
quatview_layer(cli SOURCES options.cpp option_docs.cpp messages.cpp DEPENDS viewer render host verify image scene core)
add_executable(quatview_option_docs generate_option_docs.cpp)
target_link_libraries(quatview_option_docs PRIVATE quatview_cli quatview_warnings)
