#pragma once
// Hull files: the native section format (.hull) and triangle meshes (.stl), read into the
// HullSurface of Eq. 22; writers for both (the shipped hulls, tests, export).
//
// The .hull format (text, one item per line, '#' starts a comment that runs to the line's end):
//
//   sailtank-hull 1              first non-comment line: format name and version
//   name IACC canoe body         any text (optional; default: the file's stem)
//   units m                      m | mm | ft (required: every coordinate is in these units)
//   axis auto                    optional: auto (default: midway between keel and sheer per
//                                section, smoothed) or a constant axis height Za in file units
//   section                      a section: hull-fixed points X Y Z (X forward, Y to port,
//   X Y Z [X Y Z ...]            Z up), from the sheer on one side round the keel to the sheer
//   ...                          on the other, as a CAD program exports them; any number of
//   end                          points per line (a multiple of 3 numbers)
//   section ... end              at least 3 sections, ordered by increasing X
//
// The deck closes each section with a straight line between its sheer points. An .stl mesh (ASCII
// or binary, in metres) must be closed; it is cut at stations along X and each cut is sampled by
// rays from the axis (its sheers found where the cut turns from deck to topside).
#include <array>
#include <string>
#include <vector>

#include "solver/geometry/HullSurface.hpp"

namespace sailtank {

// By extension (.hull or .stl, case-insensitive). Throws std::runtime_error naming the file,
// the line (for text files) and what was expected.
HullSurface loadHullFile(const std::string& path);

HullSurface readHullSectionsFile(const std::string& path);

struct StlConversion {
    int stations = 121;      // cuts along X (cosine-spaced, crowded at the ends)
    int rayAngles = 360;     // uniform ray angles per cut, besides the cut's own vertices
    double unitToMetres = 1.0;
};
using Triangle = std::array<Vec3, 3>;
std::vector<Triangle> readStl(const std::string& path);
HullSurface readStlHull(const std::string& path, const StlConversion& conversion = {});
// Convert a closed mesh (hull-fixed, metres) to sections and the Eq. 22 surface.
HullSurface hullFromMesh(const std::vector<Triangle>& mesh, std::string name,
                         const StlConversion& conversion = {});

// Sections of `hull`, cosine-spaced along X, each with pointsPerSection points spaced evenly in
// girth from the port sheer round the keel to the starboard sheer.
std::vector<SectionPoints> sampleSections(const HullSurface& hull, int sections,
                                          int pointsPerSection);
// The .hull file of `hull`; `description` lines go into its header as comments.
void writeHullSections(const HullSurface& hull, const std::string& path, int sections,
                       int pointsPerSection, const std::vector<std::string>& description = {});
// A closed triangle mesh of the whole surface (shell, deck and any end faces), binary or ASCII.
void writeStl(const HullSurface& hull, const std::string& path, int stations, int girthPoints,
              bool binary = true);

}  // namespace sailtank
