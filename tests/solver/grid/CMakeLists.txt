sailtank_add_test(test_structured_grid SOURCES test_structured_grid.cpp LIBS sailtank_solver LABELS solver)
sailtank_add_test(test_oo_grid SOURCES test_oo_grid.cpp LIBS sailtank_solver LABELS grid)
# The .vts writer, read back by VTK's own reader.
find_package(VTK COMPONENTS CommonCore CommonDataModel IOXML QUIET)
if(VTK_FOUND)
  sailtank_add_test(test_oo_grid_vts SOURCES test_oo_grid_vts.cpp LIBS sailtank_solver ${VTK_LIBRARIES} LABELS grid)
  vtk_module_autoinit(TARGETS test_oo_grid_vts MODULES ${VTK_LIBRARIES})
endif()
