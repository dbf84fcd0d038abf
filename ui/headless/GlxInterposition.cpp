// glX* functions defined in the executable so that they interpose on libGLX. VTK 9.1 initialises
// OpenGL through GLEW, which asks GLX for the current display, the GLX version and extension
// strings and resolves every entry point with glXGetProcAddressARB. While an OSMesa context is
// current these answer for OSMesa; otherwise each forwards to the real libGLX (dlsym RTLD_NEXT),
// so a process that also opens X windows keeps working.
#include <dlfcn.h>

#include <cstring>

#include <GL/glx.h>
#include <GL/osmesa.h>

namespace {

bool osmesaCurrent() { return OSMesaGetCurrentContext() != nullptr; }

template <typename F>
F realGlx(const char* name) {
    return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

// Never dereferenced: GLEW only checks that a display is current.
int dummyDisplay = 0;

}  // namespace

extern "C" {

__GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name);

Display* glXGetCurrentDisplay(void) {
    if (osmesaCurrent()) return reinterpret_cast<Display*>(&dummyDisplay);
    auto real = realGlx<Display* (*)(void)>("glXGetCurrentDisplay");
    return real != nullptr ? real() : nullptr;
}

Bool glXQueryVersion(Display* display, int* major, int* minor) {
    if (osmesaCurrent()) {
        if (major != nullptr) *major = 1;
        if (minor != nullptr) *minor = 4;
        return True;
    }
    auto real = realGlx<Bool (*)(Display*, int*, int*)>("glXQueryVersion");
    return real != nullptr ? real(display, major, minor) : False;
}

const char* glXGetClientString(Display* display, int name) {
    if (osmesaCurrent()) return "";
    auto real = realGlx<const char* (*)(Display*, int)>("glXGetClientString");
    return real != nullptr ? real(display, name) : nullptr;
}

const char* glXQueryExtensionsString(Display* display, int screen) {
    if (osmesaCurrent()) return "";
    auto real = realGlx<const char* (*)(Display*, int)>("glXQueryExtensionsString");
    return real != nullptr ? real(display, screen) : nullptr;
}

__GLXextFuncPtr glXGetProcAddress(const GLubyte* name) { return glXGetProcAddressARB(name); }

__GLXextFuncPtr glXGetProcAddressARB(const GLubyte* name) {
    if (!osmesaCurrent()) {
        auto real = realGlx<__GLXextFuncPtr (*)(const GLubyte*)>("glXGetProcAddressARB");
        return real != nullptr ? real(name) : nullptr;
    }
    const char* n = reinterpret_cast<const char*>(name);
    // GLEW asks for the GLX functions it already called through the PLT; give it ours.
    if (std::strcmp(n, "glXGetCurrentDisplay") == 0)
        return reinterpret_cast<__GLXextFuncPtr>(&glXGetCurrentDisplay);
    if (std::strcmp(n, "glXQueryVersion") == 0)
        return reinterpret_cast<__GLXextFuncPtr>(&glXQueryVersion);
    if (std::strcmp(n, "glXGetClientString") == 0)
        return reinterpret_cast<__GLXextFuncPtr>(&glXGetClientString);
    if (std::strcmp(n, "glXQueryExtensionsString") == 0)
        return reinterpret_cast<__GLXextFuncPtr>(&glXQueryExtensionsString);
    if (std::strcmp(n, "glXGetProcAddress") == 0 || std::strcmp(n, "glXGetProcAddressARB") == 0)
        return reinterpret_cast<__GLXextFuncPtr>(&glXGetProcAddressARB);
    return reinterpret_cast<__GLXextFuncPtr>(OSMesaGetProcAddress(n));
}

}  // extern "C"
