// Both headless backends work, say what they are, and draw the same pixels (within the golden
// tolerance) for every golden case; the environment variable chooses between them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <optional>
#include <string>

#include "golden_cases.h"
#include "render/offscreen.h"
#include "render_support.h"

namespace handrig::render::testing {
namespace {

/// Restores HANDRIG_GL_BACKEND when it goes.
class BackendVariable {
 public:
  BackendVariable() {
    if (const char* v = std::getenv("HANDRIG_GL_BACKEND")) saved_ = v;
  }
  ~BackendVariable() {
    if (saved_) setenv("HANDRIG_GL_BACKEND", saved_->c_str(), 1);
    else unsetenv("HANDRIG_GL_BACKEND");
  }
  void set(const char* value) { setenv("HANDRIG_GL_BACKEND", value, 1); }

 private:
  std::optional<std::string> saved_;
};

TEST(Backends, EachNamesItselfAndProvidesACoreContext) {
  const OffscreenRenderer egl(Backend::egl), osmesa(Backend::osmesa);
  EXPECT_EQ(egl.description().rfind("EGL surfaceless: ", 0), 0u) << egl.description();
  EXPECT_EQ(osmesa.description().rfind("OSMesa: ", 0), 0u) << osmesa.description();
  EXPECT_NE(egl.description().find("Core Profile"), std::string::npos) << egl.description();
  EXPECT_NE(osmesa.description().find("Core Profile"), std::string::npos) << osmesa.description();
  std::cout << egl.description() << "\n" << osmesa.description() << "\n";
}

TEST(Backends, TheEnvironmentVariableChoosesAndABadValueIsExplained) {
  BackendVariable variable;
  variable.set("osmesa");
  EXPECT_EQ(backend_from_environment(), Backend::osmesa);
  EXPECT_EQ(OffscreenRenderer().description().rfind("OSMesa", 0), 0u);
  variable.set("egl");
  EXPECT_EQ(OffscreenRenderer().description().rfind("EGL", 0), 0u);
  variable.set("");
  EXPECT_EQ(backend_from_environment(), Backend::automatic);
  variable.set("vulkan");
  try {
    OffscreenRenderer renderer;
    ADD_FAILURE() << "no exception";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("HANDRIG_GL_BACKEND=vulkan is not a backend: use egl, osmesa"),
              std::string::npos)
        << e.what();
  }
}

TEST(Backends, EglAndOsmesaAgreeOnEveryGoldenCase) {
  ASSERT_FALSE(golden_cases().empty());
  OffscreenRenderer egl(Backend::egl), osmesa(Backend::osmesa);
  for (const auto& c : golden_cases()) {
    const GoldenShot shot = c.make();
    const Image a = egl.render(shot.scene, shot.camera, shot.width, shot.height);
    const Image b = osmesa.render(shot.scene, shot.camera, shot.width, shot.height);
    const Comparison cmp = compare(a, b);
    EXPECT_TRUE(cmp.matches({})) << c.name << ": " << cmp.summary();
  }
}

}  // namespace
}  // namespace handrig::render::testing
