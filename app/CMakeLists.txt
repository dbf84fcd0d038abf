# Application core (session model, run controller) and the headless CLI. No widgets.
add_library(sailtank_app STATIC)
target_include_directories(sailtank_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_app PUBLIC sailtank_solver nlohmann_json::nlohmann_json)
target_compile_definitions(sailtank_app PUBLIC SAILTANK_VERSION="${PROJECT_VERSION}")
target_sources(sailtank_app PRIVATE Version.cpp)

add_executable(sailtank-cli cli_main.cpp)
target_link_libraries(sailtank-cli PRIVATE sailtank_app)
set_target_properties(sailtank-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
