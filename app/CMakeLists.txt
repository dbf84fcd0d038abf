# Application core (session model, run controller) and the headless CLI. No widgets; VTK only for
# writing files (IOXML), never for rendering.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersGeometry IOXML)

add_library(sailtank_app STATIC)
target_include_directories(sailtank_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sailtank_app PUBLIC sailtank_solver nlohmann_json::nlohmann_json
                      PUBLIC VTK::CommonCore VTK::CommonDataModel PRIVATE VTK::FiltersGeometry VTK::IOXML)
target_compile_definitions(sailtank_app PUBLIC SAILTANK_VERSION="${PROJECT_VERSION}")
# Where relative hull file names are looked up last (after the session's folder and $SAILTANK_HULLS_DIR).
target_compile_definitions(sailtank_app PRIVATE SAILTANK_HULLS_DIR="${PROJECT_SOURCE_DIR}/hulls")
target_sources(sailtank_app PRIVATE
  Version.cpp
  Session.cpp
  SessionJson.cpp
  SessionFile.cpp
  SessionHull.cpp
  HullExport.cpp
  SessionGrid.cpp
  SessionYacht.cpp
  SessionRestart.cpp
  results/SurfacePolyData.cpp
  results/ResultDirectory.cpp
  results/TankResults.cpp
  results/BoatScene.cpp
  SessionTank.cpp
  SessionRun.cpp
  cli/CommandLine.cpp
  cli/CommandTable.cpp
  cli/SessionArguments.cpp
  cli/ValidateCommand.cpp
  cli/HydrostaticsCommand.cpp
  cli/EquilibriumCommand.cpp
  cli/ExportHullCommand.cpp
  cli/UpgradeCommand.cpp
  cli/RunCommand.cpp
  cli/GridCommand.cpp
  cli/RenderCommand.cpp)

add_executable(sailtank-cli cli_main.cpp)
target_link_libraries(sailtank-cli PRIVATE sailtank_app)
set_target_properties(sailtank-cli PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
