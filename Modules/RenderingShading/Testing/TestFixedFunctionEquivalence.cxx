// With the `opengl` conventions, Blinn reflection and Gouraud shading, ShadeKit's mapper must
// give what the OpenGL fixed-function pipeline gives (OpenGL 2.1 eq. 2.4) for the same scene.
// The fixed-function image comes from the driver itself: Mesa's own lighting, in a
// compatibility-profile EGL context, drawing the same triangles with glBegin/glLight/glMaterial.
// With a texture, each of GL_MODULATE, GL_REPLACE and GL_DECAL on luminance, luminance-alpha, RGB
// and RGBA textures, with GL_SEPARATE_SPECULAR_COLOR: lit per vertex, textured per fragment.
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkTextureMapToSphere.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace
{
const int Size = 96;
const double Scale = 1.2;

// A compatibility-profile context on Mesa's surfaceless platform, drawing into an RGBA32F FBO.
struct FixedFunctionContext
{
  EGLDisplay Display = EGL_NO_DISPLAY;
  EGLContext Context = EGL_NO_CONTEXT;
  bool Ready = false;

  FixedFunctionContext()
  {
    auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay)
    {
      return;
    }
    this->Display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major, minor;
    if (this->Display == EGL_NO_DISPLAY || !eglInitialize(this->Display, &major, &minor) || !eglBindAPI(EGL_OPENGL_API))
    {
      return;
    }
    const EGLint configAttributes[] = { EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE,
                                        EGL_NONE };
    EGLConfig config;
    EGLint count = 0;
    if (!eglChooseConfig(this->Display, configAttributes, &config, 1, &count) || count < 1)
    {
      return;
    }
    // No attributes: OpenGL's default context, which has the compatibility profile.
    this->Context = eglCreateContext(this->Display, config, EGL_NO_CONTEXT, nullptr);
    this->Ready =
      this->Context != EGL_NO_CONTEXT && eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, this->Context);
  }

  ~FixedFunctionContext()
  {
    if (this->Context != EGL_NO_CONTEXT)
    {
      eglMakeCurrent(this->Display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      eglDestroyContext(this->Display, this->Context);
    }
  }
};

void Colour4(GLenum face, GLenum name, const vtkShadeKitGLSL::vec3& c)
{
  const GLfloat v[4] = { static_cast<GLfloat>(c.x), static_cast<GLfloat>(c.y), static_cast<GLfloat>(c.z), 1.0f };
  glMaterialfv(face, name, v);
}

void LightColour(GLenum light, GLenum name, const vtkShadeKitGLSL::vec3& c)
{
  const GLfloat v[4] = { static_cast<GLfloat>(c.x), static_cast<GLfloat>(c.y), static_cast<GLfloat>(c.z), 1.0f };
  glLightfv(light, name, v);
}
} // namespace

namespace
{
// A smooth texture of `components` (1 to 4) channels, 16 by 12 texels, alpha from 0.2 to 1, so that
// bilinear filtering by VTK's texture object and by Mesa's fixed function agree.
vtkSmartPointer<vtkImageData> SmoothTexture(int components)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(16, 12, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, components);
  auto* texels = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < 12; ++j)
  {
    for (int i = 0; i < 16; ++i)
    {
      const double channel[4] = { 0.5 + 0.45 * std::sin(0.4 * i), 0.5 + 0.45 * std::cos(0.5 * j),
                                  0.5 + 0.45 * std::sin(0.3 * (i + j)), 0.6 + 0.4 * std::cos(0.35 * i - 0.25 * j) };
      for (int c = 0; c < components; ++c)
      {
        // The last channel of a luminance-alpha texture, as of an RGBA one, is the alpha.
        const int from = (components == 2 && c == 1) ? 3 : c;
        texels[(j * 16 + i) * components + c] = static_cast<unsigned char>(std::lround(255.0 * channel[from]));
      }
    }
  }
  return image;
}

struct Texturing
{
  int Components = 0; // 0: no texture
  vtkShadeKitTextureEnvironment::Mode Mode = vtkShadeKitTextureEnvironment::Mode::Modulate;
};

// Renders the lit sphere with ShadeKit's Gouraud shading and with Mesa's fixed function, and
// compares the pixels both drew.
void ExpectFixedFunctionEquivalence(const Texturing& texturing)
{
  // The scene, built for ShadeKit's mapper.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkTextureMapToSphere> coordinates;
  coordinates->SetInputConnection(triangles->GetOutputPort());
  coordinates->Update();
  vtkPolyData* mesh = coordinates->GetPolyDataOutput();
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetShadingModelToGouraud();
  mapper->SetReflection(vtkShadeKitMaterial::Reflection::Blinn);
  vtkShadeKitLightingModel model; // opengl convention, infinite viewer, one-sided
  model.GlobalAmbient = vtkShadeKitGLSL::vec3(0.2, 0.2, 0.25);
  mapper->SetLightingModel(model);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  vtkSmartPointer<vtkImageData> image;
  if (texturing.Components > 0)
  {
    image = SmoothTexture(texturing.Components);
    vtkNew<vtkTexture> texture;
    texture->SetInputData(image);
    texture->InterpolateOn();
    texture->SetWrap(vtkTexture::ClampToEdge);
    actor->SetTexture(texture);
    mapper->SetTextureMode(texturing.Mode);
    // Drawn as the fixed-function image is, without blending, whatever the texels' alpha.
    actor->ForceOpaqueOn();
  }
  vtkProperty* p = actor->GetProperty();
  p->SetAmbient(1);
  p->SetAmbientColor(0.3, 0.2, 0.1);
  p->SetDiffuse(1);
  p->SetDiffuseColor(0.7, 0.5, 0.3);
  p->SetSpecular(1);
  p->SetSpecularColor(0.5, 0.5, 0.5);
  p->SetSpecularPower(25);
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> sun;
  sun->SetLightTypeToSceneLight();
  sun->PositionalOff();
  sun->SetPosition(-1, 1, 1);
  sun->SetFocalPoint(0, 0, 0);
  sun->SetAmbientColor(0.1, 0.1, 0.1);
  sun->SetDiffuseColor(0.8, 0.8, 0.7);
  renderer->AddLight(sun);
  vtkNew<vtkLight> lamp;
  lamp->SetLightTypeToSceneLight();
  lamp->PositionalOn();
  lamp->SetPosition(1.5, -1, 2);
  lamp->SetFocalPoint(0, 0, 0);
  lamp->SetConeAngle(40);
  lamp->SetExponent(3);
  lamp->SetAttenuationValues(1, 0.1, 0.05);
  lamp->SetAmbientColor(0.05, 0.05, 0.1);
  lamp->SetDiffuseColor(0.3, 0.4, 0.9);
  renderer->AddLight(lamp);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 5);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(Scale);
  camera->SetClippingRange(1, 10);
  vtkNew<vtkShadeKitEGLRenderWindow> window;
  window->SetSize(Size, Size);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  vtkNew<vtkFloatArray> shadekit;
  shadekit->SetNumberOfComponents(4);
  ASSERT_EQ(window->GetRGBAPixelData(0, 0, Size - 1, Size - 1, 1, shadekit), VTK_OK);
  const auto lights = mapper->LightsOf(renderer); // in eye coordinates, as GL_POSITION wants
  ASSERT_EQ(mapper->GetLastFeatures().Texture, texturing.Components > 0) << mapper->GetLastFeatures().Describe();
  const auto material = mapper->MaterialOf(actor);

  // The same scene through Mesa's fixed-function lighting, in eye coordinates.
  FixedFunctionContext gl;
  ASSERT_TRUE(gl.Ready) << "no compatibility-profile EGL context (Mesa surfaceless)";
  GLuint texture = 0, framebuffer = 0, depth = 0, texels = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, Size, Size, 0, GL_RGBA, GL_FLOAT, nullptr);
  glGenRenderbuffers(1, &depth);
  glBindRenderbuffer(GL_RENDERBUFFER, depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, Size, Size);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, Size, Size);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-Scale, Scale, -Scale, Scale, 1, 10);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity(); // lights and vertices are given in eye coordinates
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_NORMALIZE);
  const GLfloat globalAmbient[4] = { 0.2f, 0.2f, 0.25f, 1.0f };
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, globalAmbient);
  Colour4(GL_FRONT_AND_BACK, GL_AMBIENT, material.Ambient);
  Colour4(GL_FRONT_AND_BACK, GL_DIFFUSE, material.Diffuse);
  Colour4(GL_FRONT_AND_BACK, GL_SPECULAR, material.Specular);
  Colour4(GL_FRONT_AND_BACK, GL_EMISSION, material.Emission);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, static_cast<GLfloat>(material.Shininess));
  for (size_t i = 0; i < lights.size(); ++i)
  {
    const auto& l = lights[i];
    const GLenum light = GL_LIGHT0 + static_cast<GLenum>(i);
    glEnable(light);
    LightColour(light, GL_AMBIENT, l.Ambient);
    LightColour(light, GL_DIFFUSE, l.Diffuse);
    LightColour(light, GL_SPECULAR, l.Specular);
    if (!l.IsPositional())
    {
      const auto d = vtkShadeKitGLSL::normalize(-l.Direction);
      const GLfloat position[4] = { static_cast<GLfloat>(d.x), static_cast<GLfloat>(d.y), static_cast<GLfloat>(d.z),
                                    0.0f };
      glLightfv(light, GL_POSITION, position);
      continue;
    }
    const GLfloat position[4] = { static_cast<GLfloat>(l.Position.x), static_cast<GLfloat>(l.Position.y),
                                  static_cast<GLfloat>(l.Position.z), 1.0f };
    glLightfv(light, GL_POSITION, position);
    const auto axis = vtkShadeKitGLSL::normalize(l.Direction);
    const GLfloat direction[3] = { static_cast<GLfloat>(axis.x), static_cast<GLfloat>(axis.y),
                                   static_cast<GLfloat>(axis.z) };
    glLightfv(light, GL_SPOT_DIRECTION, direction);
    glLightf(light, GL_SPOT_CUTOFF, static_cast<GLfloat>(l.SpotCutoff));
    glLightf(light, GL_SPOT_EXPONENT, static_cast<GLfloat>(l.SpotExponent));
    glLightf(light, GL_CONSTANT_ATTENUATION, static_cast<GLfloat>(l.Attenuation.x));
    glLightf(light, GL_LINEAR_ATTENUATION, static_cast<GLfloat>(l.Attenuation.y));
    glLightf(light, GL_QUADRATIC_ATTENUATION, static_cast<GLfloat>(l.Attenuation.z));
  }
  if (image)
  {
    // The same texels, as OpenGL's own luminance, luminance-alpha, RGB or RGBA texture.
    const GLenum formats[] = { GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_RGB, GL_RGBA };
    const GLenum format = formats[texturing.Components - 1];
    const GLint modes[] = { GL_MODULATE, GL_REPLACE, GL_DECAL };
    glGenTextures(1, &texels);
    glBindTexture(GL_TEXTURE_2D, texels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(format), 16, 12, 0, format, GL_UNSIGNED_BYTE,
                 image->GetScalarPointer());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[static_cast<int>(texturing.Mode)]);
    glEnable(GL_TEXTURE_2D);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    // VTK's window is 8-bit and blends (over the black background, by the fragment's alpha):
    // the same here, the colour sum clamped before it is blended, as an 8-bit target does.
    glClampColor(GL_CLAMP_FRAGMENT_COLOR, GL_TRUE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
  vtkDataArray* textureCoordinates = mesh->GetPointData()->GetTCoords();
  ASSERT_NE(textureCoordinates, nullptr);
  glBegin(GL_TRIANGLES);
  const vtkIdType* ids = nullptr;
  vtkIdType n = 0;
  vtkCellArray* polys = mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3], normal[3];
      mesh->GetPoint(ids[k], x);
      normals->GetTuple(ids[k], normal);
      glTexCoord2d(textureCoordinates->GetComponent(ids[k], 0), textureCoordinates->GetComponent(ids[k], 1));
      glNormal3dv(normal);                // the camera only translates: world normals are eye normals
      glVertex3d(x[0], x[1], x[2] - 5.0); // world to eye: the camera sits at z = 5
    }
  }
  glEnd();
  std::vector<float> fixed(Size * Size * 4);
  glReadPixels(0, 0, Size, Size, GL_RGBA, GL_FLOAT, fixed.data());
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  // Pixels both drew (silhouettes may differ by rasterisation), compared channel by channel.
  int both = 0, close = 0;
  double worst = 0;
  for (int i = 0; i < Size * Size; ++i)
  {
    const bool drawnByShadeKit =
      shadekit->GetComponent(i, 0) + shadekit->GetComponent(i, 1) + shadekit->GetComponent(i, 2) > 0;
    const bool drawnByFixed = fixed[i * 4 + 3] > 0;
    if (!drawnByShadeKit || !drawnByFixed)
    {
      continue;
    }
    ++both;
    double error = 0;
    for (int c = 0; c < 3; ++c)
    {
      // (ShadeKit's window is 8-bit: it clamps on write what the float target keeps.)
      const double expected = std::min(std::max(static_cast<double>(fixed[i * 4 + c]), 0.0), 1.0);
      error = std::max(error, std::fabs(shadekit->GetComponent(i, c) - expected));
    }
    worst = std::max(worst, error);
    close += error <= 2.0 / 255 ? 1 : 0;
  }
  std::cout << "fixed function vs ShadeKit Gouraud" << (image ? ", " + mapper->GetLastFeatures().Describe() : "")
            << ": " << close << " of " << both << " pixels within 2/255, worst " << worst * 255 << "/255\n";
  EXPECT_GT(both, 1100); // a sphere of radius 0.5 in a view 2.4 high: pi (20 px)^2
  EXPECT_GE(static_cast<double>(close) / both, 0.999);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteRenderbuffers(1, &depth);
  glDeleteTextures(1, &texture);
  if (texels)
  {
    glDeleteTextures(1, &texels);
  }
}
} // namespace

TEST(FixedFunctionEquivalence, GouraudBlinnOpenGLConventionsEqualMesasFixedFunction)
{
  ExpectFixedFunctionEquivalence({});
}

// Each mode on each kind of texture: lit per vertex, the specular added after the texture.
class TexturedFixedFunction : public ::testing::TestWithParam<std::tuple<int, vtkShadeKitTextureEnvironment::Mode>>
{
};

TEST_P(TexturedFixedFunction, GouraudWithATextureEqualsMesasFixedFunction)
{
  ExpectFixedFunctionEquivalence({ std::get<0>(GetParam()), std::get<1>(GetParam()) });
}

std::string TexturingName(const ::testing::TestParamInfo<TexturedFixedFunction::ParamType>& parameters)
{
  static const char* const formats[] = { "Luminance", "LuminanceAlpha", "RGB", "RGBA" };
  static const char* const modes[] = { "Modulate", "Replace", "Decal" };
  return std::string(formats[std::get<0>(parameters.param) - 1]) +
    modes[static_cast<int>(std::get<1>(parameters.param))];
}

// (OpenGL leaves GL_DECAL undefined for luminance textures: no reference to compare with.)
INSTANTIATE_TEST_SUITE_P(FixedFunctionEquivalence, TexturedFixedFunction,
                         ::testing::Values(std::make_tuple(1, vtkShadeKitTextureEnvironment::Mode::Modulate),
                                           std::make_tuple(1, vtkShadeKitTextureEnvironment::Mode::Replace),
                                           std::make_tuple(2, vtkShadeKitTextureEnvironment::Mode::Modulate),
                                           std::make_tuple(2, vtkShadeKitTextureEnvironment::Mode::Replace),
                                           std::make_tuple(3, vtkShadeKitTextureEnvironment::Mode::Modulate),
                                           std::make_tuple(3, vtkShadeKitTextureEnvironment::Mode::Replace),
                                           std::make_tuple(3, vtkShadeKitTextureEnvironment::Mode::Decal),
                                           std::make_tuple(4, vtkShadeKitTextureEnvironment::Mode::Modulate),
                                           std::make_tuple(4, vtkShadeKitTextureEnvironment::Mode::Replace),
                                           std::make_tuple(4, vtkShadeKitTextureEnvironment::Mode::Decal)),
                         TexturingName);
