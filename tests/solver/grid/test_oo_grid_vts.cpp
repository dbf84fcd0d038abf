// The VTK XML structured-grid file of an O-O grid, read back by VTK's reader: extent, every node
// and every cell volume as written.
#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLStructuredGridReader.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "OOGridCases.hpp"

using namespace sailtank;
using namespace sailtank::gridcases;

TEST(OOGridVts, ReadsBackInVtk) {
    const HullSurface hull = wigley();
    const OOGrid og = OOGridGenerator(hull, options(kWigleyLength, 20, 9, 8))
                          .generate(attitude(15, 1, 0.01, 3, kWigleyLength), wavySurface(kWigleyLength));
    const StructuredGrid& g = og.grid;
    std::filesystem::create_directories(SAILTANK_TEST_OUTPUT_DIR);
    const std::string path = std::string(SAILTANK_TEST_OUTPUT_DIR) + "/oo_grid.vts";
    writeVtkStructuredGrid(g, path);

    vtkNew<vtkXMLStructuredGridReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkStructuredGrid* read = reader->GetOutput();
    int dims[3];
    read->GetDimensions(dims);
    EXPECT_EQ(dims[0], g.ni() + 1);
    EXPECT_EQ(dims[1], g.nj() + 1);
    EXPECT_EQ(dims[2], g.nk() + 1);
    ASSERT_EQ(read->GetNumberOfPoints(), vtkIdType(g.nodeCount()));
    ASSERT_EQ(read->GetNumberOfCells(), vtkIdType(g.cellCount()));
    double worstPoint = 0.0, worstVolume = 0.0;
    for (vtkIdType n = 0; n < read->GetNumberOfPoints(); ++n) {
        double p[3];
        read->GetPoint(n, p);
        worstPoint = std::max(worstPoint, (Vec3(p[0], p[1], p[2]) - g.nodes()[n]).norm());
    }
    vtkDataArray* volume = read->GetCellData()->GetArray("volume");
    ASSERT_NE(volume, nullptr);
    for (vtkIdType c = 0; c < read->GetNumberOfCells(); ++c)
        worstVolume = std::max(worstVolume, std::abs(volume->GetTuple1(c) / g.volumes()[c] - 1.0));
    std::printf("%s read back: %d x %d x %d nodes, largest node difference %.1e m, largest relative "
                "volume difference %.1e\n", path.c_str(), dims[0], dims[1], dims[2], worstPoint, worstVolume);
    EXPECT_LT(worstPoint, 1e-10);
    EXPECT_LT(worstVolume, 1e-10);
    EXPECT_THROW(writeVtkStructuredGrid(g, "/nonexistent-dir/x.vts"), std::runtime_error);
}
