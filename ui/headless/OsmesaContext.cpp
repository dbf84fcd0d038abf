#include "ui/headless/OsmesaContext.hpp"

#include <stdexcept>
#include <string>

#include <GL/osmesa.h>

namespace sailtank {

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
    if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
        throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                    std::to_string(height) + ": expected 1..16384 pixels each");
    // VTK 9.1's OpenGL2 backend needs 3.2 core; OSMesa gives llvmpipe's 4.5 core for it.
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA,
                              OSMESA_DEPTH_BITS, 24,
                              OSMESA_STENCIL_BITS, 8,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 2,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (context_ == nullptr)
        throw std::runtime_error("OSMesa could not create an OpenGL 3.2 core context");
    colour_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    makeCurrent();
}

OsmesaContext::~OsmesaContext() {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
}

void OsmesaContext::makeCurrent() {
    if (!OSMesaMakeCurrent(context_, colour_.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw std::runtime_error("OSMesa could not make its context current");
}

}  // namespace sailtank
