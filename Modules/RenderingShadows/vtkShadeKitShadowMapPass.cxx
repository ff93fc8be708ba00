#include "vtkShadeKitShadowMapPass.h"

#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightsPass.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpaquePass.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitShaderChunks.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkWeakPointer.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkShadeKitShadowMapPass);

namespace
{
// Renders the casters into a map: only depth is kept, so every mapper's fragment shader becomes
// one that writes nothing else (a lit shader would cost a frame of lighting per map).
class DepthOnlyPass : public vtkOpenGLRenderPass
{
public:
  static DepthOnlyPass* New() { VTK_STANDARD_NEW_BODY(DepthOnlyPass); }
  vtkTypeMacro(DepthOnlyPass, vtkOpenGLRenderPass);

  void Render(const vtkRenderState* s) override
  {
    this->NumberOfRenderedProps = 0;
    this->PreRender(s);
    this->Opaque->Render(s);
    this->NumberOfRenderedProps = this->Opaque->GetNumberOfRenderedProps();
    this->PostRender(s);
  }

  bool PostReplaceShaderValues(std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*,
                               vtkProp*) override
  {
    fragmentShader = "//VTK::System::Dec\n//VTK::Output::Dec\nvoid main()\n{\n  gl_FragData[0] = vec4(1.0);\n}\n";
    return true;
  }

  void ReleaseGraphicsResources(vtkWindow* window) override { this->Opaque->ReleaseGraphicsResources(window); }

private:
  vtkNew<vtkOpaquePass> Opaque;
};

struct Caster
{
  vtkWeakPointer<vtkLight> Light;
  vtkShadeKitShadowMapPass::Settings Settings;
};

// One shadowing light's map, as last rendered.
struct LightMap
{
  int LightIndex = -1; // in the renderer's list
  bool Perspective = false;
  int Faces = 1; // 6 for a point light
  int Size = 0;  // of a face
  vtkShadeKitShadowMapPass::Settings Settings;
  vtkSmartPointer<vtkTextureObject> Texture;
  std::array<vtkSmartPointer<vtkCamera>, 6> Cameras;
  double Near = 0.0, Far = 1.0, Half = 1.0;
  std::array<std::array<float, 16>, 6> ViewFromCamera{}; // column-major, for GLSL
  std::array<float, 16> WorldFromCamera{};               // view coordinates to world minus the light
  std::array<std::array<float, 4>, 6> Tiles{};
};

// vtkMatrix4x4 (row-major) into GLSL's column-major floats.
std::array<float, 16> ColumnMajor(const vtkMatrix4x4* m)
{
  std::array<float, 16> v{};
  for (int row = 0; row < 4; ++row)
  {
    for (int column = 0; column < 4; ++column)
    {
      v[column * 4 + row] = static_cast<float>(m->GetElement(row, column));
    }
  }
  return v;
}

// The corners' distances along a camera's axis and their largest lateral extent, in its view.
void ViewExtent(vtkCamera* camera, const double bounds[6], double& nearest, double& farthest, double& lateral)
{
  vtkMatrix4x4* view = camera->GetModelViewTransformMatrix();
  nearest = VTK_DOUBLE_MAX;
  farthest = -VTK_DOUBLE_MAX;
  lateral = 0.0;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)], bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double q[4];
    view->MultiplyPoint(p, q);
    const double depth = -q[2];
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
    lateral = std::max({ lateral, std::abs(q[0]), std::abs(q[1]) });
  }
}

void SetProjection(vtkCamera* camera, bool perspective, double half, double nearest, double farthest)
{
  vtkNew<vtkMatrix4x4> projection;
  projection->Zero();
  projection->SetElement(0, 0, 1.0 / half);
  projection->SetElement(1, 1, 1.0 / half);
  const double depth = farthest - nearest;
  if (perspective)
  {
    projection->SetElement(2, 2, -(farthest + nearest) / depth);
    projection->SetElement(2, 3, -2.0 * farthest * nearest / depth);
    projection->SetElement(3, 2, -1.0);
  }
  else
  {
    projection->SetElement(2, 2, -2.0 / depth);
    projection->SetElement(2, 3, -(farthest + nearest) / depth);
    projection->SetElement(3, 3, 1.0);
  }
  camera->SetExplicitProjectionTransformMatrix(projection);
  camera->SetUseExplicitProjectionTransformMatrix(true);
  camera->SetParallelProjection(perspective ? 0 : 1);
}

void Aim(vtkCamera* camera, const double position[3], const double direction[3])
{
  double d[3] = { direction[0], direction[1], direction[2] };
  vtkMath::Normalize(d);
  double x[3], up[3];
  vtkMath::Perpendiculars(d, x, up, 0.0);
  camera->SetPosition(position[0], position[1], position[2]);
  camera->SetFocalPoint(position[0] + d[0], position[1] + d[1], position[2] + d[2]);
  camera->SetViewUp(up);
}
// "auto": the smallest power of two whose texel, at the visible props' centre, is no wider than a
// pixel of the image there (the boundary then errs by less than a pixel), within 64 to 8192 and
// the driver's limit.
int AutomaticSize(vtkRenderer* ren, vtkLight* light, int faces)
{
  double bounds[6];
  ren->ComputeVisiblePropBounds(bounds);
  const int* size = ren->GetSize();
  if (!vtkMath::AreBoundsInitialized(bounds) || size[1] < 1)
  {
    return 1024;
  }
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                             0.5 * (bounds[4] + bounds[5]) };
  const double low[3] = { bounds[0], bounds[2], bounds[4] }, high[3] = { bounds[1], bounds[3], bounds[5] };
  vtkCamera* camera = ren->GetActiveCamera();
  const double pixel =
    (camera->GetParallelProjection() ? 2.0 * camera->GetParallelScale()
                                     : 2.0 * std::sqrt(vtkMath::Distance2BetweenPoints(camera->GetPosition(), centre)) *
         std::tan(vtkMath::RadiansFromDegrees(0.5 * camera->GetViewAngle()))) /
    size[1];
  double extent = std::sqrt(vtkMath::Distance2BetweenPoints(low, high)); // the directional box, at most
  if (light->GetPositional())
  {
    const double r = std::sqrt(vtkMath::Distance2BetweenPoints(light->GetTransformedPosition(), centre));
    const double half =
      faces == 6 ? 1.0 : std::tan(vtkMath::RadiansFromDegrees(std::min(light->GetConeAngle() * 1.02 + 0.5, 85.0)));
    extent = 2.0 * r * half;
  }
  GLint most = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &most);
  const int limit = std::min(8192, most > 0 ? static_cast<int>(most) / (faces == 6 ? 3 : 1) : 8192);
  int chosen = 64;
  while (chosen < limit && extent / chosen > pixel)
  {
    chosen *= 2;
  }
  return std::min(chosen, limit);
}
} // namespace

struct vtkShadeKitShadowMapPass::Internals
{
  std::vector<Caster> Casters;
  std::vector<LightMap> Maps;
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
  vtkNew<vtkLightsPass> Lights;
  vtkNew<DepthOnlyPass> Opaque;
  vtkTimeStamp ShaderTime;
  std::string Layout; // what the shaders' code depends on: the lights' indices and kinds
  // What the maps were last baked from.
  vtkMTimeType BakeStamp = 0;
  std::vector<vtkProp*> BakedProps;
  std::string BakedLayout;
};

vtkShadeKitShadowMapPass::vtkShadeKitShadowMapPass()
  : State(new Internals)
{
  this->State->ShaderTime.Modified();
}

vtkShadeKitShadowMapPass::~vtkShadeKitShadowMapPass() = default;

void vtkShadeKitShadowMapPass::SetDelegatePass(vtkRenderPass* pass)
{
  if (this->Delegate != pass)
  {
    this->Delegate = pass;
    this->Modified();
  }
}

void vtkShadeKitShadowMapPass::CastShadows(vtkLight* light, const Settings& settings)
{
  for (Caster& caster : this->State->Casters)
  {
    if (caster.Light == light)
    {
      caster.Settings = settings;
      this->Modified();
      return;
    }
  }
  this->State->Casters.push_back({ light, settings });
  this->Modified();
}

void vtkShadeKitShadowMapPass::ClearShadows()
{
  this->State->Casters.clear();
  this->Modified();
}

bool vtkShadeKitShadowMapPass::CheckMapSize(int size, bool pointLight, std::string& problem)
{
  if (size < 1)
  {
    problem = "a shadow map of " + std::to_string(size) + " texels: at least 1";
    return false;
  }
  GLint most = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &most);
  const long long needed = pointLight ? 3LL * size : size; // a point light's six faces in 3x2 tiles
  if (most > 0 && needed > most)
  {
    problem = "a shadow map of " + std::to_string(size) + " texels" +
      (pointLight ? " (a point light's 3x2 faces: " + std::to_string(needed) + ")" : std::string()) +
      " is larger than the OpenGL driver allows (" + std::to_string(most) + ")";
    return false;
  }
  return true;
}

void vtkShadeKitShadowMapPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  this->LastError.clear();
  Internals& st = *this->State;
  vtkRenderer* ren = s->GetRenderer();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (!this->Delegate || !window)
  {
    return;
  }

  // The lights that cast shadows this frame, and the props that may cast them.
  std::vector<LightMap> maps;
  vtkCollectionSimpleIterator it;
  ren->GetLights()->InitTraversal(it);
  int index = 0;
  for (vtkLight* light = ren->GetLights()->GetNextLight(it); light; light = ren->GetLights()->GetNextLight(it), ++index)
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    for (const Caster& caster : st.Casters)
    {
      if (caster.Light == light)
      {
        LightMap map;
        map.LightIndex = index;
        map.Settings = caster.Settings;
        map.Perspective = light->GetPositional() != 0;
        map.Faces = map.Perspective && light->GetConeAngle() >= vtkShadeKitShadowMapPass::WidestSpot ? 6 : 1;
        map.Size = caster.Settings.MapSize != 0 ? caster.Settings.MapSize : AutomaticSize(ren, light, map.Faces);
        std::string problem;
        if (!CheckMapSize(map.Size, map.Faces == 6, problem))
        {
          this->LastError = "light " + std::to_string(index) + ": " + problem;
          continue;
        }
        maps.push_back(map);
      }
    }
  }
  double bounds[6];
  ren->ComputeVisiblePropBounds(bounds);
  if (maps.empty() || !vtkMath::AreBoundsInitialized(bounds))
  {
    st.Maps.clear();
    this->Delegate->Render(s);
    this->NumberOfRenderedProps += this->Delegate->GetNumberOfRenderedProps();
    return;
  }
  // Keep the textures of maps of the same light and size.
  for (LightMap& map : maps)
  {
    for (LightMap& old : st.Maps)
    {
      if (old.LightIndex == map.LightIndex && old.Size == map.Size && old.Faces == map.Faces && old.Texture)
      {
        // Its texture, cameras and views, for a frame that need not bake again.
        const Settings settings = map.Settings;
        map = old;
        map.Settings = settings;
      }
    }
  }
  st.Maps = maps;
  std::string layout;
  for (const LightMap& map : st.Maps)
  {
    layout += std::to_string(map.LightIndex) + (map.Faces == 6 ? "c;" : map.Perspective ? "p;" : "o;");
  }
  if (layout != st.Layout)
  {
    st.Layout = layout;
    st.ShaderTime.Modified();
  }

  // Every visible prop casts, whether the camera sees it or not.
  std::vector<vtkProp*> props;
  vtkPropCollection* viewProps = ren->GetViewProps();
  vtkCollectionSimpleIterator pit;
  viewProps->InitTraversal(pit);
  while (vtkProp* prop = viewProps->GetNextProp(pit))
  {
    if (prop->GetVisibility())
    {
      props.push_back(prop);
    }
  }
  // (The lights first, as the delegate's steps would: VTK's mappers take their lighting's
  // complexity from the renderer's last update.)
  st.Lights->Render(s);
  // The maps are baked again only when what they show may have changed: a visible prop (its
  // geometry, transform or visibility), a light, the settings, or for a camera light the camera.
  vtkMTimeType stamp = std::max(this->GetMTime(), ren->GetLights()->GetMTime());
  ren->GetLights()->InitTraversal(it);
  for (vtkLight* light = ren->GetLights()->GetNextLight(it); light; light = ren->GetLights()->GetNextLight(it))
  {
    stamp = std::max(stamp, light->GetMTime());
    if (!light->LightTypeIsSceneLight())
    {
      stamp = std::max(stamp, ren->GetActiveCamera()->GetMTime());
    }
  }
  for (vtkProp* prop : props)
  {
    stamp = std::max(stamp, prop->GetRedrawMTime());
  }
  bool current = stamp == st.BakeStamp && props == st.BakedProps && layout == st.BakedLayout;
  for (const LightMap& map : st.Maps)
  {
    current = current && map.Texture;
  }
  st.BakeStamp = stamp;
  st.BakedProps = props;
  st.BakedLayout = layout;
  if (current)
  {
    this->Receive(s);
    return;
  }
  vtkRenderState bake(ren);
  bake.SetPropArrayAndCount(props.data(), static_cast<int>(props.size()));
  bake.SetFrameBuffer(st.Framebuffer);

  vtkOpenGLState* gl = window->GetState();
  vtkCamera* camera = ren->GetActiveCamera();
  camera->Register(this);
  const double low[3] = { bounds[0], bounds[2], bounds[4] };
  const double high[3] = { bounds[1], bounds[3], bounds[5] };
  const double diagonal = std::sqrt(vtkMath::Distance2BetweenPoints(low, high));
  const double radius = std::max(0.5 * diagonal, 1e-12);
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
                             0.5 * (bounds[4] + bounds[5]) };
  {
    vtkOpenGLState::ScopedglViewport viewport(gl);
    vtkOpenGLState::ScopedglScissor scissor(gl);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(gl, GL_SCISSOR_TEST);
    vtkOpenGLState::ScopedglColorMask colourMask(gl);
    vtkOpenGLState::ScopedglDepthMask depthMask(gl);
    gl->PushFramebufferBindings();
    st.Framebuffer->SetContext(window);
    st.Framebuffer->Bind();
    for (LightMap& map : st.Maps)
    {
      vtkLight* light = vtkLight::SafeDownCast(ren->GetLights()->GetItemAsObject(map.LightIndex));
      const int width = map.Faces == 6 ? 3 * map.Size : map.Size;
      const int height = map.Faces == 6 ? 2 * map.Size : map.Size;
      if (!map.Texture)
      {
        map.Texture = vtkSmartPointer<vtkTextureObject>::New();
        map.Texture->SetContext(window);
        map.Texture->SetMinificationFilter(vtkTextureObject::Nearest);
        map.Texture->SetMagnificationFilter(vtkTextureObject::Nearest);
        map.Texture->SetWrapS(vtkTextureObject::ClampToEdge);
        map.Texture->SetWrapT(vtkTextureObject::ClampToEdge);
        if (!map.Texture->AllocateDepth(width, height, vtkTextureObject::Float32))
        {
          this->LastError = "light " + std::to_string(map.LightIndex) + ": the shadow map (" + std::to_string(width) +
            "x" + std::to_string(height) + ") cannot be allocated";
          map.Texture = nullptr;
          continue;
        }
      }
      st.Framebuffer->AddDepthAttachment(map.Texture);
      st.Framebuffer->DeactivateDrawBuffers();
      if (!st.Framebuffer->StartNonOrtho(width, height))
      {
        this->LastError = "light " + std::to_string(map.LightIndex) + ": the shadow map's framebuffer is incomplete";
        st.Framebuffer->RemoveDepthAttachment();
        map.Texture = nullptr;
        continue;
      }
      gl->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      gl->vtkglDepthMask(GL_TRUE);
      gl->vtkglDisable(GL_SCISSOR_TEST);
      gl->vtkglClearDepth(1.0);
      gl->vtkglClear(GL_DEPTH_BUFFER_BIT);
      gl->vtkglEnable(GL_DEPTH_TEST);
      gl->vtkglEnable(GL_SCISSOR_TEST);

      const double* position = light->GetTransformedPosition();
      const double* focal = light->GetTransformedFocalPoint();
      const double axis[3] = { focal[0] - position[0], focal[1] - position[1], focal[2] - position[2] };
      for (int face = 0; face < map.Faces; ++face)
      {
        if (!map.Cameras[face])
        {
          map.Cameras[face] = vtkSmartPointer<vtkCamera>::New();
        }
        vtkCamera* view = map.Cameras[face];
        double nearest = 0.0, farthest = 0.0, lateral = 0.0;
        if (!map.Perspective)
        {
          // A box around the props' bounds, seen along the light's direction.
          double direction[3] = { axis[0], axis[1], axis[2] };
          vtkMath::Normalize(direction);
          const double from[3] = { centre[0] - 2.0 * radius * direction[0], centre[1] - 2.0 * radius * direction[1],
                                   centre[2] - 2.0 * radius * direction[2] };
          Aim(view, from, direction);
          ViewExtent(view, bounds, nearest, farthest, lateral);
          map.Half = 1.01 * lateral;
          map.Near = std::max(nearest - 0.01 * radius, 1e-6 * radius);
          map.Far = farthest + 0.01 * radius;
        }
        else
        {
          double direction[3] = { axis[0], axis[1], axis[2] };
          if (map.Faces == 6)
          {
            // +X, -X, +Y, -Y, +Z, -Z: the order the lookup picks faces in.
            for (int k = 0; k < 3; ++k)
            {
              direction[k] = k == face / 2 ? (face % 2 == 0 ? 1.0 : -1.0) : 0.0;
            }
          }
          Aim(view, position, direction);
          ViewExtent(view, bounds, nearest, farthest, lateral);
          map.Half = map.Faces == 6
            ? 1.0
            : std::tan(vtkMath::RadiansFromDegrees(std::min(light->GetConeAngle() * 1.02 + 0.5, 85.0)));
          if (map.Faces == 6)
          {
            // One range for the six faces: the farthest corner from the light.
            farthest = 0.0;
            for (int corner = 0; corner < 8; ++corner)
            {
              const double p[3] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
                                    bounds[4 + ((corner >> 2) & 1)] };
              farthest = std::max(farthest, std::sqrt(vtkMath::Distance2BetweenPoints(p, position)));
            }
            nearest = 0.0;
          }
          map.Far = std::max(farthest * 1.01, 1e-9);
          map.Near = std::max(nearest * 0.99, map.Far / 4000.0);
        }
        SetProjection(view, map.Perspective, map.Half, map.Near, map.Far);
        const int x = map.Faces == 6 ? (face % 3) * map.Size : 0;
        const int y = map.Faces == 6 ? (face / 3) * map.Size : 0;
        map.Tiles[face] = { static_cast<float>(x) / width, static_cast<float>(y) / height,
                            static_cast<float>(map.Size) / width, static_cast<float>(map.Size) / height };
        gl->vtkglViewport(x, y, map.Size, map.Size);
        gl->vtkglScissor(x, y, map.Size, map.Size);
        ren->SetActiveCamera(view);
        st.Opaque->Render(&bake);
        this->NumberOfRenderedProps += st.Opaque->GetNumberOfRenderedProps();
      }
      ren->SetActiveCamera(camera);
      st.Framebuffer->RemoveDepthAttachment();
    }
    gl->PopFramebufferBindings();
  }
  ren->SetActiveCamera(camera);
  camera->UnRegister(this);
  this->Receive(s);
}

void vtkShadeKitShadowMapPass::Receive(const vtkRenderState* s)
{
  Internals& st = *this->State;
  vtkRenderer* ren = s->GetRenderer();
  vtkCamera* camera = ren->GetActiveCamera();
  // The receivers' view coordinates into each face's view, and into the world about a point light.
  vtkNew<vtkMatrix4x4> worldFromView;
  worldFromView->DeepCopy(camera->GetModelViewTransformMatrix());
  worldFromView->Invert();
  for (LightMap& map : st.Maps)
  {
    if (!map.Texture)
    {
      continue;
    }
    for (int face = 0; face < map.Faces; ++face)
    {
      vtkNew<vtkMatrix4x4> m;
      vtkMatrix4x4::Multiply4x4(map.Cameras[face]->GetModelViewTransformMatrix(), worldFromView, m);
      map.ViewFromCamera[face] = ColumnMajor(m);
    }
    vtkLight* light = vtkLight::SafeDownCast(ren->GetLights()->GetItemAsObject(map.LightIndex));
    vtkNew<vtkMatrix4x4> about;
    about->DeepCopy(worldFromView);
    for (int k = 0; k < 3; ++k)
    {
      about->SetElement(k, 3, about->GetElement(k, 3) - light->GetTransformedPosition()[k]);
    }
    map.WorldFromCamera = ColumnMajor(about);
    map.Texture->Activate();
  }
  this->PreRender(s);
  this->Delegate->Render(s);
  this->NumberOfRenderedProps += this->Delegate->GetNumberOfRenderedProps();
  this->PostRender(s);
  for (LightMap& map : st.Maps)
  {
    if (map.Texture)
    {
      map.Texture->Deactivate();
    }
  }
}

int vtkShadeKitShadowMapPass::GetLastMapSize(int lightIndex) const
{
  for (const LightMap& map : this->State->Maps)
  {
    if (map.LightIndex == lightIndex)
    {
      return map.Size;
    }
  }
  return 0;
}

std::string vtkShadeKitShadowMapPass::GetShadowFactor(int lightIndex) const
{
  for (const LightMap& map : this->State->Maps)
  {
    if (map.LightIndex == lightIndex)
    {
      return "skShadowOfLight" + std::to_string(lightIndex) + "(vertexVC.xyz)";
    }
  }
  return std::string();
}

bool vtkShadeKitShadowMapPass::PreReplaceShaderValues(std::string&, std::string&, std::string& fragmentShader,
                                                      vtkAbstractMapper* mapper, vtkProp*)
{
  if (!vtkShadeKitPolyDataMapper::SafeDownCast(mapper) || this->State->Maps.empty())
  {
    return true;
  }
  std::string code = vtkShadeKitShaderChunk("shadow_map");
  for (const LightMap& map : this->State->Maps)
  {
    const std::string i = std::to_string(map.LightIndex);
    const std::string faces = std::to_string(map.Faces);
    code += "uniform sampler2D skShadowMap" + i + ";\n" + "uniform mat4 skShadowView" + i + "[" + faces + "];\n" +
      "uniform vec4 skShadowTile" + i + "[" + faces + "];\n" + "uniform vec4 skShadowProjection" + i + ";\n" +
      "uniform vec4 skShadowFilter" + i + ";\n";
    if (map.Faces == 6)
    {
      code += "uniform mat4 skShadowWorld" + i + ";\n";
    }
    code +=
      "float skShadowOfLight" + i + "(vec3 p)\n{\n  vec3 dpdx = dFdx(p);\n  vec3 dpdy = dFdy(p);\n  int face = 0;\n";
    if (map.Faces == 6)
    {
      // The cube face the fragment is in, from its direction from the light.
      code += "  vec3 w = (skShadowWorld" + i + " * vec4(p, 1.0)).xyz;\n  vec3 a = abs(w);\n" +
        "  face = a.x >= a.y && a.x >= a.z ? (w.x > 0.0 ? 0 : 1) : a.y >= a.z ? (w.y > 0.0 ? 2 : 3) : (w.z > 0.0 ? 4 : "
        "5);\n";
    }
    code += "  mat4 m = skShadowView" + i + "[face];\n  return sk_shadow_factor(skShadowMap" + i +
      ", (m * vec4(p, 1.0)).xyz, mat3(m) * dpdx, mat3(m) * dpdy, skShadowProjection" + i + ", skShadowTile" + i +
      "[face], skShadowFilter" + i + ");\n}\n";
  }
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Light::Dec", code + "//VTK::Light::Dec", false);
  return true;
}

bool vtkShadeKitShadowMapPass::SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp*,
                                                   vtkOpenGLVertexArrayObject*)
{
  if (!vtkShadeKitPolyDataMapper::SafeDownCast(mapper))
  {
    return true;
  }
  for (LightMap& map : this->State->Maps)
  {
    const std::string i = std::to_string(map.LightIndex);
    if (!map.Texture || !program->IsUniformUsed(("skShadowMap" + i).c_str()))
    {
      continue;
    }
    program->SetUniformi(("skShadowMap" + i).c_str(), map.Texture->GetTextureUnit());
    program->SetUniformMatrix4x4v(("skShadowView" + i).c_str(), map.Faces, map.ViewFromCamera[0].data());
    float tiles[6][4];
    for (int face = 0; face < map.Faces; ++face)
    {
      std::copy(map.Tiles[face].begin(), map.Tiles[face].end(), tiles[face]);
    }
    program->SetUniform4fv(("skShadowTile" + i).c_str(), map.Faces, tiles);
    const float projection[4] = { map.Perspective ? 1.0f : 0.0f, static_cast<float>(map.Near),
                                  static_cast<float>(map.Far), static_cast<float>(map.Half) };
    program->SetUniform4f(("skShadowProjection" + i).c_str(), projection);
    const float filter[4] = { static_cast<float>(std::max(map.Settings.Filter, 0.0)),
                              static_cast<float>(std::max(map.Settings.LightSize, 0.0)), static_cast<float>(map.Size),
                              0.0f };
    program->SetUniform4f(("skShadowFilter" + i).c_str(), filter);
    if (map.Faces == 6)
    {
      program->SetUniformMatrix4x4v(("skShadowWorld" + i).c_str(), 1, map.WorldFromCamera.data());
    }
  }
  return true;
}

vtkMTimeType vtkShadeKitShadowMapPass::GetShaderStageMTime()
{
  return this->State->ShaderTime.GetMTime();
}

void vtkShadeKitShadowMapPass::ReleaseGraphicsResources(vtkWindow* window)
{
  for (LightMap& map : this->State->Maps)
  {
    if (map.Texture)
    {
      map.Texture->ReleaseGraphicsResources(window);
    }
    map.Texture = nullptr;
  }
  this->State->Framebuffer->ReleaseGraphicsResources(window);
  this->State->Opaque->ReleaseGraphicsResources(window);
  if (this->Delegate)
  {
    this->Delegate->ReleaseGraphicsResources(window);
  }
}

void vtkShadeKitShadowMapPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Casters: " << this->State->Casters.size() << "\n"
     << indent << "Maps: " << this->State->Maps.size() << "\n";
}
