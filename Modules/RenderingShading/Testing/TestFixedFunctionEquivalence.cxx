// With the `opengl` conventions, Blinn reflection and Gouraud shading, ShadeKit's mapper must
// give what the OpenGL fixed-function pipeline gives (OpenGL 2.1 eq. 2.4) for the same scene.
// The fixed-function image comes from the driver itself: Mesa's own lighting, in a
// compatibility-profile EGL context, drawing the same triangles with glBegin/glLight/glMaterial.
#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitEGLRenderWindow.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"
#include "vtk_glew.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <gtest/gtest.h>

#include <cmath>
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

TEST(FixedFunctionEquivalence, GouraudBlinnOpenGLConventionsEqualMesasFixedFunction)
{
  // The scene, built for ShadeKit's mapper.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(16);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  triangles->Update();
  vtkPolyData* mesh = triangles->GetOutput();
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->SetShadingModelToGouraud();
  mapper->SetReflection(vtkShadeKitMaterial::Reflection::Blinn);
  vtkShadeKitLightingModel model; // opengl convention, infinite viewer, one-sided
  model.GlobalAmbient = vtkShadeKitGLSL::vec3(0.2, 0.2, 0.25);
  mapper->SetLightingModel(model);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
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
  const auto material = mapper->MaterialOf(actor);

  // The same scene through Mesa's fixed-function lighting, in eye coordinates.
  FixedFunctionContext gl;
  ASSERT_TRUE(gl.Ready) << "no compatibility-profile EGL context (Mesa surfaceless)";
  GLuint texture = 0, framebuffer = 0, depth = 0;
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
  vtkDataArray* normals = mesh->GetPointData()->GetNormals();
  ASSERT_NE(normals, nullptr);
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
      error = std::max(error, std::fabs(shadekit->GetComponent(i, c) - fixed[i * 4 + c]));
    }
    worst = std::max(worst, error);
    close += error <= 2.0 / 255 ? 1 : 0;
  }
  std::cout << "fixed function vs ShadeKit Gouraud: " << close << " of " << both << " pixels within 2/255, worst "
            << worst * 255 << "/255\n";
  EXPECT_GT(both, 1100); // a sphere of radius 0.5 in a view 2.4 high: pi (20 px)^2
  EXPECT_GE(static_cast<double>(close) / both, 0.999);
  glDeleteFramebuffers(1, &framebuffer);
  glDeleteRenderbuffers(1, &depth);
  glDeleteTextures(1, &texture);
}
