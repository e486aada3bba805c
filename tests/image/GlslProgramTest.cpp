// internal/GlslProgram: what a user reads when a shader of the ray caster or the slicer does not
// build. Run inside a Coin GL render traversal, the only place an EGL context is current.
#include <catch2/catch.hpp>

#include <ShapeTF/internal/GlslProgram.h>
#include <ShapeTF/render/HeadlessGL.h>

#include <Inventor/SbViewportRegion.h>
#include <Inventor/SoOffscreenRenderer.h>
#include <Inventor/actions/SoGLRenderAction.h>
#include <Inventor/nodes/SoCallback.h>
#include <Inventor/nodes/SoSeparator.h>

#include <functional>
#include <string>

namespace {

const char* const kVertex = "#version 130\nvoid main() { gl_Position = gl_Vertex; }\n";
const char* const kFragment = "#version 130\nvoid main() { gl_FragColor = vec4(1.0); }\n";
// Compiles, but the prototype has no body anywhere in the program: only the link can fail.
const char* const kUnresolved = "#version 130\nvec4 missingShade();\nvoid main() { gl_FragColor = missingShade(); }\n";
const char* const kUndeclared = "#version 130\nvoid main() { gl_FragColor = undeclaredColour; }\n";
const char* const kBrokenVertex = "#version 130\nvoid main() { gl_Position = undeclaredCorner; }\n";

// Runs `body` once with the offscreen renderer's context current.
void withContext(const std::function<void()>& body) {
  std::string error;
  REQUIRE(ShapeTF::enableHeadlessRendering(&error));
  auto* root = new SoSeparator;
  root->ref();
  auto* callback = new SoCallback;
  bool ran = false;
  struct Call {
    const std::function<void()>* body;
    bool* ran;
  } call{&body, &ran};
  callback->setCallback(
      [](void* data, SoAction* action) {
        auto* c = static_cast<Call*>(data);
        if (*c->ran || !action->isOfType(SoGLRenderAction::getClassTypeId())) return;
        *c->ran = true;
        (*c->body)();
      },
      &call);
  root->addChild(callback);
  SoOffscreenRenderer renderer{SbViewportRegion(8, 8)};
  CHECK(renderer.render(root));
  root->unref();
  REQUIRE(ran);
}

} // namespace

TEST_CASE("linkGlslProgram links a valid program and reports nothing", "[glsl]") {
  withContext([] {
    std::string error;
    const GLuint program = shapetf::internal::linkGlslProgram("test program", {kVertex}, {kFragment}, error);
    CHECK(program != 0);
    CHECK(glIsProgram(program) == GL_TRUE);
    CHECK(error.empty());
    glDeleteProgram(program);
  });
}

TEST_CASE("linkGlslProgram names the program and stage and carries the compile log", "[glsl]") {
  withContext([] {
    std::string error;
    // Source parts are concatenated: the #version part first, as the renderers pass them.
    const GLuint program = shapetf::internal::linkGlslProgram("test program", {kVertex},
        {"#version 130\n", "void main() { gl_FragColor = undeclaredColour; }\n"}, error);
    CHECK(program == 0);
    INFO(error);
    CHECK(error.rfind("GLSL compile error (test program, fragment shader): ", 0) == 0);
    CHECK(error.find("undeclaredColour") != std::string::npos); // the driver's log, not a summary
    CHECK(error.find('\n') == std::string::npos);
  });
}

TEST_CASE("linkGlslProgram reports a link failure with the program's log", "[glsl]") {
  withContext([] {
    std::string error = "earlier failure";
    const GLuint program = shapetf::internal::linkGlslProgram("test program", {kVertex}, {kUnresolved}, error);
    CHECK(program == 0);
    INFO(error);
    CHECK(error.rfind("earlier failure\nGLSL link error (test program): ", 0) == 0);
    CHECK(error.find("missingShade") != std::string::npos);
  });
}

TEST_CASE("linkGlslProgram reports both broken stages of one program", "[glsl]") {
  withContext([] {
    std::string error;
    const GLuint program = shapetf::internal::linkGlslProgram("test program", {kBrokenVertex}, {kUndeclared}, error);
    CHECK(program == 0);
    INFO(error);
    const std::size_t vertex = error.find("GLSL compile error (test program, vertex shader): ");
    const std::size_t fragment = error.find("\nGLSL compile error (test program, fragment shader): ");
    CHECK(vertex == 0);
    CHECK(fragment != std::string::npos);
    CHECK(error.find("undeclaredCorner") < fragment);
    CHECK(error.find("undeclaredColour") > fragment);
  });
}
