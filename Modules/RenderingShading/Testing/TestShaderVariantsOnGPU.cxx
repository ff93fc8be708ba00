// Each generated lighting variant, compiled by the OpenGL driver and evaluated per pixel on a
// sphere of normals, against vtkShadeKitLightingEquation (double) at the same points. The
// differences left are float rounding.
#include "ShaderTestScenes.h"
#include "vtkHeadlessEGLRenderWindow.h"
#include "vtkNew.h"
#include "vtkShadeKitLightingEquation.h"
#include "vtkShadeKitLightingFormulas.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace ShaderTest;
using Shading = vtkShadeKitShaderFeatures::Shading;
using Reflection = vtkShadeKitMaterial::Reflection;

namespace
{
const int Size = 32;

// Cell (i, j): a normal on the sphere (polar angle up to 171 degrees, so back faces too), the
// point on a sphere of radius 0.5 at (0.3, -0.2, -3) with that normal, and the view direction.
const char* const Main = R"(
out vec4 colour;
void main()
{
  float theta = (float(int(gl_FragCoord.x)) + 0.5) / 32.0 * 0.95 * 3.14159265358979;
  float phi = (float(int(gl_FragCoord.y)) + 0.5) / 32.0 * 2.0 * 3.14159265358979;
  vec3 N = vec3(sin(theta) * cos(phi), sin(theta) * sin(phi), cos(theta));
  vec3 P = vec3(0.3, -0.2, -3.0) + 0.5 * N;
#ifdef SK_TEST_LOCAL_VIEWER
  vec3 V = normalize(-P);
#else
  vec3 V = vec3(0.0, 0.0, 1.0);
#endif
  colour = vec4(sk_shade(P, N, V), 1.0);
}
)";

struct Case
{
  std::string Name;
  vtkShadeKitLightingModel Model;
  std::vector<vtkShadeKitLight> Lights;
  vtkShadeKitMaterial Material;
  Shading ShadingModel = Shading::Phong;
};

std::vector<Case> Cases()
{
  std::vector<Case> cases;
  vtkShadeKitLight point = Point(vec3(1, 1, -1), vec3(1, 0.2, 0.05));
  point.Ambient = vec3(0.2, 0.1, 0.0);
  point.Diffuse = vec3(0.9, 0.7, 0.3);
  vtkShadeKitLight spot = Spot(vec3(-1, 0.5, 0), vec3(0.3, -0.2, -3) - vec3(-1, 0.5, 0), 25, 4);
  spot.Diffuse = vec3(0.2, 0.4, 1.0);
  const std::vector<vtkShadeKitLight> three = { Directional(vec3(-1, -1, -1), vec3(0.8)), point, spot };

  vtkShadeKitMaterial shiny = Material(Reflection::Blinn, vec3(0.6, 0.6, 0.5), 40);
  shiny.Emission = vec3(0.05, 0.0, 0.02);
  shiny.Ambient = vec3(0.3, 0.2, 0.1);
  cases.push_back({ "blinn three lights", {}, three, shiny });

  Case lecture{ "phong lecture local viewer", {}, three, shiny };
  lecture.Material.Model = Reflection::Phong;
  lecture.Model.AttenuationConvention = vtkShadeKitLightingModel::Attenuation::Lecture;
  lecture.Model.LocalViewer = true;
  cases.push_back(lecture);

  std::vector<vtkShadeKitLight> sixteen;
  for (int k = 0; k < 16; ++k)
  {
    const double a = k * 2 * vtkShadeKitGLSL::SK_PI / 16;
    sixteen.push_back(k % 2 ? Directional(vec3(std::cos(a), std::sin(a), -1), vec3(0.1))
                            : Point(vec3(std::cos(a), std::sin(a), -2.0), vec3(0.5, 0.1, 0.1)));
  }
  cases.push_back({ "lambert sixteen lights", {}, sixteen, Material(Reflection::Lambert, vec3(1), 10) });

  vtkShadeKitMaterial glass = Material(Reflection::CookTorrance, vec3(1.0), 0);
  glass.Roughness = 0.3;
  cases.push_back({ "cook-torrance exact", {}, three, glass });
  vtkShadeKitMaterial gold = glass;
  gold.FresnelModel = vtkShadeKitMaterial::Fresnel::Schlick;
  gold.Metallic = 1.0;
  gold.Diffuse = vec3(1.0, 0.78, 0.34);
  gold.Roughness = 0.1;
  cases.push_back({ "cook-torrance schlick metal", {}, three, gold });

  cases.push_back({ "blinn shininess 0", {}, three, Material(Reflection::Blinn, vec3(0.5), 0) });
  cases.push_back({ "blinn shininess 1000", {}, three, Material(Reflection::Blinn, vec3(0.5), 1000) });
  cases.push_back({ "constant", {}, three, shiny, Shading::Constant });
  return cases;
}

GLuint Compile(GLenum type, const std::string& source, std::string& log)
{
  GLuint shader = glCreateShader(type);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok)
  {
    char buffer[8192];
    glGetShaderInfoLog(shader, sizeof(buffer), nullptr, buffer);
    log = buffer;
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}
} // namespace

TEST(ShaderVariantsOnGPU, EveryVariantMatchesTheReference)
{
  vtkNew<vtkHeadlessEGLRenderWindow> window;
  ASSERT_TRUE(window->EnsureContext()) << window->GetContextAttempts();
  window->MakeCurrent();
  std::string log;
  const GLuint vertex = Compile(GL_VERTEX_SHADER,
    "#version 150\nvoid main() { vec2 p = vec2((gl_VertexID & 1) * 4 - 1, (gl_VertexID & 2) * 2 - 1);"
    " gl_Position = vec4(p, 0.0, 1.0); }\n",
    log);
  ASSERT_NE(vertex, 0u) << log;
  GLuint texture = 0, framebuffer = 0, vao = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, Size, Size, 0, GL_RGBA, GL_FLOAT, nullptr);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glViewport(0, 0, Size, Size);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);

  for (const Case& c : Cases())
  {
    SCOPED_TRACE(c.Name);
    const auto features = vtkShadeKitShaderFeatures::FromScene(c.Model, c.Lights, c.Material, c.ShadingModel);
    const std::string source = std::string("#version 150\n") +
      (c.Model.LocalViewer ? "#define SK_TEST_LOCAL_VIEWER\n" : "") +
      vtkShadeKitShaderBuilder::LightingSource(features) + Main;
    const GLuint fragment = Compile(GL_FRAGMENT_SHADER, source, log);
    ASSERT_NE(fragment, 0u) << features.Describe() << " does not compile:\n" << log;
    const GLuint program = glCreateProgram();
    glAttachShader(program, vertex);
    glAttachShader(program, fragment);
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    ASSERT_TRUE(linked);
    glUseProgram(program);
    for (const auto& u : vtkShadeKitShaderBuilder::Uniforms(features, c.Model, c.Lights, c.Material))
    {
      const GLint location = glGetUniformLocation(program, u.Name.c_str());
      ASSERT_NE(location, -1) << u.Name << " is declared but unused in " << features.Describe();
      const GLsizei count = static_cast<GLsizei>(u.Values.size() / u.Components);
      (u.Components == 3 ? glUniform3fv : glUniform1fv)(location, count, u.Values.data());
    }
    glClearColor(-1, -1, -1, -1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> pixels(Size * Size * 4);
    glReadPixels(0, 0, Size, Size, GL_RGBA, GL_FLOAT, pixels.data());
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    vtkShadeKitLightingEquation::Viewer viewer;
    viewer.Position = vec3(0.0);
    viewer.Direction = vec3(0, 0, 1);
    double worst = 0;
    for (int j = 0; j < Size; ++j)
    {
      for (int i = 0; i < Size; ++i)
      {
        const double theta = (i + 0.5) / 32.0 * 0.95 * 3.14159265358979;
        const double phi = (j + 0.5) / 32.0 * 2.0 * 3.14159265358979;
        const vec3 N(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        const vec3 P = vec3(0.3, -0.2, -3.0) + 0.5 * N;
        const vec3 expected = c.ShadingModel == Shading::Constant
          ? c.Material.Diffuse
          : vtkShadeKitLightingEquation::Colour(c.Model, c.Lights, c.Material, P, N, viewer);
        for (int k = 0; k < 3; ++k)
        {
          const double gpu = pixels[(j * Size + i) * 4 + k];
          ASSERT_TRUE(std::isfinite(gpu)) << "cell " << i << ", " << j;
          worst = std::max(worst, std::fabs(gpu - expected[k]) / std::max(1.0, std::fabs(expected[k])));
        }
      }
    }
    EXPECT_LT(worst, 2e-4) << features.Describe();
    glDeleteProgram(program);
    glDeleteShader(fragment);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteTextures(1, &texture);
  glDeleteVertexArrays(1, &vao);
  glDeleteShader(vertex);
}
