demefg_add_test(cli_bad_input SOURCES cli_bad_input.cpp LABELS stress LIBS)
target_compile_definitions(cli_bad_input PRIVATE DEMEFG_BINARY="$<TARGET_FILE:demefg>")
add_dependencies(cli_bad_input demefg)
demefg_add_test(cli_outputs SOURCES cli_outputs.cpp LABELS stress
                LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_outputs PRIVATE DEMEFG_BINARY="$<TARGET_FILE:demefg>")
add_dependencies(cli_outputs demefg)
