find_package(GTest REQUIRED)
include(GoogleTest)

# sailtank_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...])
# One executable per test group; gtest_discover_tests registers each TEST as a ctest test.
function(sailtank_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SAILTANK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SAILTANK_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    SAILTANK_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")
  # Passive OpenMP waiting: spinning threads slow small loops badly on shared machines.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "OMP_WAIT_POLICY=passive")
endfunction()

add_subdirectory(solver)
add_subdirectory(app)
if(SAILTANK_BUILD_UI)
  add_subdirectory(ui)
endif()
