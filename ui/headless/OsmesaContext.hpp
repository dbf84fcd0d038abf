#pragma once
// An off-screen OpenGL 3.2 core context from Mesa's OSMesa (llvmpipe): rendering with no X
// server and no DISPLAY. Debian's VTK 9.1 is built for GLX only; the executable that uses this
// must link libOSMesa first and carry the glX* interposition of GlxInterposition.cpp
// (docs/rendering.md), which the sailtank_headless object library provides.
#include <vector>

struct osmesa_context;

namespace sailtank {

class OsmesaContext {
public:
    // Throws std::runtime_error when Mesa cannot create the context.
    OsmesaContext(int width, int height);
    ~OsmesaContext();
    OsmesaContext(const OsmesaContext&) = delete;
    OsmesaContext& operator=(const OsmesaContext&) = delete;

    void makeCurrent();
    int width() const { return width_; }
    int height() const { return height_; }

private:
    osmesa_context* context_ = nullptr;
    std::vector<unsigned char> colour_;  // the RGBA buffer OSMesa renders into
    int width_;
    int height_;
};

}  // namespace sailtank
