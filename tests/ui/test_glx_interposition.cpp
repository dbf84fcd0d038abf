// The glX* interposition of the headless renderer answers for OSMesa only while an OSMesa
// context is current, and otherwise forwards to the real libGLX (here: no X server, so null).
#include <cstdlib>
#include <cstring>

#include <gtest/gtest.h>
// After gtest: X11's macros (None, Bool) would break its headers.
#include <GL/glx.h>

#include "ui/headless/OsmesaContext.hpp"

namespace sailtank {
namespace {

const bool kDisplayCleared = (unsetenv("DISPLAY"), true);

TEST(GlxInterposition, AnswersForOsmesaOnlyWhileItsContextIsCurrent) {
    ASSERT_TRUE(kDisplayCleared);
    EXPECT_EQ(glXGetCurrentDisplay(), nullptr);  // forwarded: no GLX context, no X display
    {
        OsmesaContext context(64, 64);
        EXPECT_NE(glXGetCurrentDisplay(), nullptr);
        int major = 0, minor = 0;
        EXPECT_TRUE(glXQueryVersion(nullptr, &major, &minor));
        EXPECT_EQ(major, 1);
        EXPECT_EQ(minor, 4);
        EXPECT_STREQ(glXQueryExtensionsString(nullptr, 0), "");
        // GL entry points come from OSMesa; GLX names resolve to the interposed functions.
        EXPECT_NE(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glGenBuffers")), nullptr);
        EXPECT_EQ(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>("glXQueryVersion")),
                  reinterpret_cast<__GLXextFuncPtr>(&glXQueryVersion));
    }
    EXPECT_EQ(glXGetCurrentDisplay(), nullptr);  // the context is gone: forwarding again
}

TEST(OsmesaContext, RejectsImpossibleSizes) {
    EXPECT_THROW(OsmesaContext(0, 10), std::invalid_argument);
    EXPECT_THROW(OsmesaContext(10, 20000), std::invalid_argument);
}

}  // namespace
}  // namespace sailtank
