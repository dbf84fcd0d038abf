# tests of app/
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)  # to read exported .vtp files
sailtank_add_test(test_app_session SOURCES test_session_file.cpp test_session_yacht.cpp
                  LIBS sailtank_app LABELS app)

# These run the real sailtank-cli binary.
sailtank_add_test(test_app_cli SOURCES test_cli_bad_sessions.cpp test_cli_hull.cpp test_cli_grid_render.cpp
                  LIBS sailtank_app VTK::IOXML VTK::CommonDataModel LABELS app)
target_compile_definitions(test_app_cli PRIVATE SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_app_cli sailtank-cli)

sailtank_add_test(test_app_run SOURCES test_cli_run.cpp LIBS sailtank_app LABELS app)
target_compile_definitions(test_app_run PRIVATE SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_app_run sailtank-cli)

sailtank_add_test(test_app_tank SOURCES test_cli_tank.cpp LIBS sailtank_app VTK::IOXML VTK::CommonDataModel LABELS app tank)
target_compile_definitions(test_app_tank PRIVATE SAILTANK_CLI="$<TARGET_FILE:sailtank-cli>")
add_dependencies(test_app_tank sailtank-cli)
