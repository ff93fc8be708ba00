#include "vtkShadeKitVolumeRayCastMapper.h"

#include "vtkShadeKitVTKAdapter.h"

#include "vtkCamera.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLRenderer.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPointData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtkType.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"
#include "vtk_glew.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <vector>

namespace
{
namespace caster = vtkShadeKitVolumeRayCaster;

// Entries of the sampled transfer functions: fine enough that a step in a table is far below
// an 8-bit level for any transfer function a user draws by hand. Pre-integration tabulates every
// pair of entries, up to 256 x 256 (vtkShadeKitVolumeRayCaster), composited through every entry
// between them: more entries only cost time there (4096 took 5.5 s a table on the skull).
constexpr int TableSize = 4096;
constexpr int PreIntegratedTableSize = 256;

// Draws the ray caster's image over the viewport: premultiplied colour blended over what is
// there, and the hit depth (isosurface mode) written in a second pass.
const char* const BlendShader = R"GLSL(//VTK::System::Dec
in vec2 texCoord;
uniform sampler2D skVolumeColour;
uniform sampler2D skVolumeDepth;
//VTK::Output::Dec
void main()
{
  gl_FragData[0] = texture2D(skVolumeColour, texCoord);
  gl_FragDepth = texture2D(skVolumeDepth, texCoord).r;
}
)GLSL";

std::array<double, 16> RowMajor(vtkMatrix4x4* m)
{
  std::array<double, 16> out{};
  std::copy(m->GetData(), m->GetData() + 16, out.begin());
  return out;
}

caster::Mode ModeOf(int blendMode, bool& known)
{
  known = true;
  switch (blendMode)
  {
    case vtkVolumeMapper::COMPOSITE_BLEND:
      return caster::Mode::Composite;
    case vtkVolumeMapper::MAXIMUM_INTENSITY_BLEND:
      return caster::Mode::Maximum;
    case vtkVolumeMapper::MINIMUM_INTENSITY_BLEND:
      return caster::Mode::Minimum;
    case vtkVolumeMapper::AVERAGE_INTENSITY_BLEND:
      return caster::Mode::Average;
    case vtkVolumeMapper::ISOSURFACE_BLEND:
      return caster::Mode::Isosurface;
    default:
      known = false;
      return caster::Mode::Composite;
  }
}
} // namespace

struct vtkShadeKitVolumeRayCastMapper::Internals
{
  // The scalars as float, converted once per change of the input's array.
  std::vector<float> Scalars;
  vtkDataArray* ScalarArray = nullptr;
  vtkMTimeType ScalarTime = 0;
  std::array<double, 2> ScalarRange{ { 0.0, 1.0 } };

  caster::Image Image;
  std::vector<float> Depth; // of the framebuffer, read before the rays are cast
  caster::Counts Counts;
  vtkShadeKitVolumeSampling::Choice Choice;
  caster::TransferFunction Transfer; // the sampled tables, kept while nothing they come from changes
  vtkMTimeType TransferTime = 0;
  vtkMTimeType TransferScalars = 0;
  vtkMTimeType ChoiceTime = 0; // the newest of input, property and mapper when it was made

  std::unique_ptr<vtkOpenGLQuadHelper> Quad;
  vtkNew<vtkTextureObject> ColourTexture;
  vtkNew<vtkTextureObject> DepthTexture;
};

vtkStandardNewMacro(vtkShadeKitVolumeRayCastMapper);

vtkShadeKitVolumeRayCastMapper::vtkShadeKitVolumeRayCastMapper()
  : Internal(new Internals)
{
}

vtkShadeKitVolumeRayCastMapper::~vtkShadeKitVolumeRayCastMapper() = default;

void vtkShadeKitVolumeRayCastMapper::SetReflection(vtkShadeKitMaterial::Reflection model)
{
  if (this->Reflection != model)
  {
    this->Reflection = model;
    this->Modified();
  }
}

void vtkShadeKitVolumeRayCastMapper::SetLightingModel(const vtkShadeKitLightingModel& model)
{
  this->LightingModel = model;
  this->HasLightingModel = true;
  this->Modified();
}

const vtkShadeKitVolumeRayCaster::Image& vtkShadeKitVolumeRayCastMapper::GetLastImage() const
{
  return this->Internal->Image;
}

const vtkShadeKitVolumeSampling::Choice& vtkShadeKitVolumeRayCastMapper::GetLastChoice() const
{
  return this->Internal->Choice;
}

const vtkShadeKitVolumeRayCaster::Counts& vtkShadeKitVolumeRayCastMapper::GetLastCounts() const
{
  return this->Internal->Counts;
}

bool vtkShadeKitVolumeRayCastMapper::RenderImage(vtkRenderer* ren, vtkVolume* vol, const float* depth)
{
  this->ErrorMessage.clear();
  auto fail = [this](const std::string& why)
  {
    this->ErrorMessage = why;
    this->Internal->Image = caster::Image{};
    return false;
  };
  if (!ren || !vol || !vol->GetProperty())
  {
    return fail("no renderer, volume or volume property");
  }
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return fail("no input image");
  }
  this->GetInputAlgorithm()->Update();
  vtkImageData* input = vtkImageData::SafeDownCast(this->GetInput());
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return fail("the input image is empty");
  }
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    return fail("the input image has no point scalars");
  }
  if (scalars->GetNumberOfComponents() != 1)
  {
    return fail("the input scalars have " + std::to_string(scalars->GetNumberOfComponents()) +
                " components; the ray caster renders one");
  }

  // The float copy the ray caster reads, and the range the transfer function tables span.
  Internals& in = *this->Internal;
  if (in.ScalarArray != scalars || in.ScalarTime < scalars->GetMTime())
  {
    const vtkIdType n = scalars->GetNumberOfTuples();
    in.Scalars.resize(static_cast<std::size_t>(n));
    vtkIdType nonFinite = 0;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double v = scalars->GetComponent(i, 0);
      if (!std::isfinite(v))
      {
        ++nonFinite;
        continue;
      }
      in.Scalars[static_cast<std::size_t>(i)] = static_cast<float>(v);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    if (nonFinite > 0)
    {
      in.ScalarArray = nullptr;
      return fail("the input image has " + std::to_string(nonFinite) + " NaN or infinite voxels");
    }
    in.ScalarRange = { { lo, hi > lo ? hi : lo + 1.0 } };
    in.ScalarArray = scalars;
    in.ScalarTime = scalars->GetMTime();
  }

  vtkVolumeProperty* property = vol->GetProperty();
  bool known = false;
  caster::Settings settings;
  settings.Mode = ModeOf(this->GetBlendMode(), known);
  if (!known)
  {
    return fail("blend mode " + std::to_string(this->GetBlendMode()) +
                " is not drawn by the ray caster (composite, maximum, minimum, average and isosurface are)");
  }
  settings.Interpolation = this->Tricubic                           ? caster::Interpolation::Tricubic
    : property->GetInterpolationType() == VTK_NEAREST_INTERPOLATION ? caster::Interpolation::Nearest
                                                                    : caster::Interpolation::Trilinear;
  double spacing[3];
  input->GetSpacing(spacing);
  settings.SampleDistance = this->SampleDistance > 0.0
    ? this->SampleDistance
    : 0.5 * std::min({ std::abs(spacing[0]), std::abs(spacing[1]), std::abs(spacing[2]) });
  settings.PreIntegrated = this->PreIntegrated;
  settings.Shade = property->GetShade(0) != 0;
  if (settings.Mode == caster::Mode::Isosurface)
  {
    if (property->GetIsoSurfaceValues()->GetNumberOfContours() < 1)
    {
      return fail("isosurface blending needs an isovalue (vtkVolumeProperty::GetIsoSurfaceValues)");
    }
    settings.IsoValue = property->GetIsoSurfaceValues()->GetValue(0);
  }
  settings.Jitter = this->Jitter;
  settings.Seed = this->Seed;
  settings.EarlyTermination = this->EarlyTermination;
  settings.EmptySpaceSkipping = this->EmptySpaceSkipping;
  settings.Shadows = this->Shadows;
  settings.ScatteringBlend = this->ScatteringBlend;
  settings.Anisotropy = this->Anisotropy;

  // The transfer functions, sampled over the data's range: again only when they, the property,
  // the range or the table's size change (every frame would cost a table per frame).
  vtkPiecewiseFunction* opacity = property->GetScalarOpacity(0);
  if (!opacity || opacity->GetSize() == 0)
  {
    return fail("the scalar opacity function has no points");
  }
  const bool grey = property->GetColorChannels() == 1;
  vtkColorTransferFunction* colour = grey ? nullptr : property->GetRGBTransferFunction(0);
  if (colour && colour->GetSize() == 0)
  {
    return fail("the colour transfer function has no points");
  }
  const int entries = this->PreIntegrated && this->GetBlendMode() == vtkVolumeMapper::COMPOSITE_BLEND
    ? PreIntegratedTableSize
    : TableSize;
  const vtkMTimeType tablesTime =
    std::max({ property->GetMTime(), opacity->GetMTime(),
               grey ? property->GetGrayTransferFunction(0)->GetMTime() : colour->GetMTime() });
  caster::TransferFunction& transfer = in.Transfer;
  if (in.TransferTime < tablesTime || transfer.Range != in.ScalarRange ||
      transfer.Opacity.size() != static_cast<size_t>(entries) || in.TransferScalars != in.ScalarTime)
  {
    transfer.Range = in.ScalarRange;
    transfer.Opacity.resize(entries);
    opacity->GetTable(transfer.Range[0], transfer.Range[1], entries, transfer.Opacity.data());
    transfer.Colour.resize(entries);
    if (grey)
    {
      std::vector<float> levels(entries);
      property->GetGrayTransferFunction(0)->GetTable(transfer.Range[0], transfer.Range[1], entries, levels.data());
      for (int i = 0; i < entries; ++i)
      {
        transfer.Colour[i] = { { levels[i], levels[i], levels[i] } };
      }
    }
    else
    {
      colour->GetTable(transfer.Range[0], transfer.Range[1], entries, transfer.Colour.front().data());
    }
    in.TransferTime = tablesTime;
    in.TransferScalars = in.ScalarTime;
  }
  transfer.UnitDistance = property->GetScalarOpacityUnitDistance(0);

  // Everything in eye coordinates: the lights' frame (vtkShadeKitVTKAdapter::LightsOf).
  vtkCamera* camera = ren->GetActiveCamera();
  int width = 0, height = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  const double aspect = height > 0 ? static_cast<double>(width) / height : 1.0;
  vtkNew<vtkMatrix4x4> indexToFrame;
  {
    // The core's index 0 is the extent's first point.
    int extent[6];
    input->GetExtent(extent);
    vtkNew<vtkMatrix4x4> shift;
    for (int a = 0; a < 3; ++a)
    {
      shift->SetElement(a, 3, extent[2 * a]);
    }
    vtkNew<vtkMatrix4x4> physicalFromIndex;
    vtkMatrix4x4::Multiply4x4(input->GetIndexToPhysicalMatrix(), shift, physicalFromIndex);
    vtkNew<vtkMatrix4x4> worldFromIndex;
    vtkMatrix4x4::Multiply4x4(vol->GetMatrix(), physicalFromIndex, worldFromIndex);
    vtkMatrix4x4::Multiply4x4(camera->GetViewTransformMatrix(), worldFromIndex, indexToFrame);
  }
  vtkNew<vtkMatrix4x4> deviceToFrame;
  deviceToFrame->DeepCopy(camera->GetProjectionTransformMatrix(aspect, -1.0, 1.0));
  deviceToFrame->Invert();

  caster::Grid grid;
  int dimensions[3];
  input->GetDimensions(dimensions);
  grid.Dimensions = { { dimensions[0], dimensions[1], dimensions[2] } };
  grid.Scalars = in.Scalars.data();
  if (scalars->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    // The input's own bytes, the same values as the float copy: the composite march reads a
    // quarter of the memory.
    grid.Bytes = static_cast<const std::uint8_t*>(scalars->GetVoidPointer(0));
  }
  grid.Version = static_cast<std::uint64_t>(in.ScalarTime); // the float copy changes with it
  grid.IndexToFrame = RowMajor(indexToFrame);

  caster::View view;
  view.Width = width;
  view.Height = height;
  view.DeviceToFrame = RowMajor(deviceToFrame);
  view.Depth = depth;

  caster::Lighting lighting;
  lighting.Model = this->HasLightingModel ? this->LightingModel : vtkShadeKitVTKAdapter::LightingModelOf(ren);
  lighting.Lights = vtkShadeKitVTKAdapter::LightsOf(ren);
  lighting.Material.Ambient = vtkShadeKitMaterial::vec3(property->GetAmbient(0));
  lighting.Material.Diffuse = vtkShadeKitMaterial::vec3(property->GetDiffuse(0));
  lighting.Material.Specular = vtkShadeKitMaterial::vec3(property->GetSpecular(0));
  lighting.Material.Shininess = property->GetSpecularPower(0);
  lighting.Material.Model = this->Reflection;

  const std::string problem = caster::Check(grid, transfer, settings, view);
  if (!problem.empty())
  {
    return fail(problem);
  }
  if (this->AutomaticSampling)
  {
    const vtkMTimeType changed =
      std::max({ this->GetMTime(), property->GetMTime(), scalars->GetMTime(), opacity->GetMTime(), input->GetMTime() });
    if (in.ChoiceTime < changed || in.Choice.Estimates.empty())
    {
      // The smallest voxel side in the frame (the volume's matrix may scale it).
      double voxel = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a)
      {
        const double* m = grid.IndexToFrame.data();
        voxel = std::min(voxel, std::sqrt(m[a] * m[a] + m[4 + a] * m[4 + a] + m[8 + a] * m[8 + a]));
      }
      in.Choice = vtkShadeKitVolumeSampling::Choose(grid, transfer, settings, view, lighting, voxel, this->ErrorBudget);
      in.ChoiceTime = changed;
    }
    settings.SampleDistance = in.Choice.Chosen.SampleDistance;
    settings.Interpolation = in.Choice.Chosen.Interpolation;
  }
  const auto start = std::chrono::steady_clock::now();
  in.Counts = caster::Counts{};
  caster::Render(grid, transfer, settings, view, lighting, in.Image, &in.Counts);
  this->LastRayCastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return true;
}

void vtkShadeKitVolumeRayCastMapper::Render(vtkRenderer* ren, vtkVolume* vol)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren ? ren->GetRenderWindow() : nullptr);
  if (!window)
  {
    this->ErrorMessage = "the ray caster draws into an OpenGL render window only";
    return;
  }
  int width = 0, height = 0, x0 = 0, y0 = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x0, &y0);
  if (width < 1 || height < 1)
  {
    return;
  }
  // The depth of the opaque geometry drawn before the volume: rays end there. It is read from
  // the framebuffer being drawn (a render pass's own, or the window's), in the viewport.
  std::vector<float>& depth = this->Internal->Depth; // kept: no fresh pages each frame
  depth.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  {
    vtkOpenGLState* state = window->GetState();
    GLint viewport[4] = { x0, y0, width, height };
    GLint drawFramebuffer = 0, sampleBuffers = 0;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    glGetIntegerv(GL_SAMPLE_BUFFERS, &sampleBuffers);
    if (sampleBuffers > 0)
    {
      // A multisampled target cannot be read directly: VTK resolves it.
      window->GetZbufferData(x0, y0, x0 + width - 1, y0 + height - 1, depth.data());
    }
    else
    {
      state->PushReadFramebufferBinding();
      state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<unsigned int>(drawFramebuffer));
      state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
      glReadPixels(viewport[0], viewport[1], width, height, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
      state->PopReadFramebufferBinding();
    }
  }
  if (!this->RenderImage(ren, vol, depth.data()))
  {
    vtkWarningMacro(<< this->ErrorMessage);
    return;
  }

  Internals& in = *this->Internal;
  // The depth is drawn in isosurface mode only; otherwise the shader's depth is never used.
  const bool writesDepth = this->GetBlendMode() == vtkVolumeMapper::ISOSURFACE_BLEND;
  in.ColourTexture->SetContext(window);
  in.ColourTexture->Create2DFromRaw(width, height, 4, VTK_FLOAT, const_cast<float*>(in.Image.RGBA.data()));
  vtkTextureObject* depthTexture = in.ColourTexture;
  if (writesDepth)
  {
    in.DepthTexture->SetContext(window);
    in.DepthTexture->Create2DFromRaw(width, height, 1, VTK_FLOAT, const_cast<float*>(in.Image.Depth.data()));
    depthTexture = in.DepthTexture;
  }
  for (vtkTextureObject* texture : { in.ColourTexture.Get(), depthTexture })
  {
    texture->SetMinificationFilter(vtkTextureObject::Nearest);
    texture->SetMagnificationFilter(vtkTextureObject::Nearest);
    texture->SetWrapS(vtkTextureObject::ClampToEdge);
    texture->SetWrapT(vtkTextureObject::ClampToEdge);
  }

  if (!in.Quad)
  {
    in.Quad = std::make_unique<vtkOpenGLQuadHelper>(window, nullptr, BlendShader, "");
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(in.Quad->Program);
  }
  if (!in.Quad->Program || !in.Quad->Program->GetCompiled())
  {
    this->ErrorMessage = "the shader that draws the ray-cast image did not compile";
    vtkWarningMacro(<< this->ErrorMessage);
    return;
  }

  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blend(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunc(state);
  vtkOpenGLState::ScopedglDepthMask depthMask(state);
  vtkOpenGLState::ScopedglColorMask colourMask(state);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);

  in.ColourTexture->Activate();
  if (writesDepth)
  {
    in.DepthTexture->Activate();
  }
  in.Quad->Program->SetUniformi("skVolumeColour", in.ColourTexture->GetTextureUnit());
  in.Quad->Program->SetUniformi("skVolumeDepth", depthTexture->GetTextureUnit());

  // The colour: premultiplied, over what the window holds (the rays already ended at its depth).
  state->vtkglDisable(GL_DEPTH_TEST);
  state->vtkglDepthMask(GL_FALSE);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  in.Quad->Render();

  // The isosurface's depth, where it is in front, for geometry drawn after the volume.
  if (writesDepth)
  {
    state->vtkglDisable(GL_BLEND);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthFunc(GL_LESS);
    state->vtkglDepthMask(GL_TRUE);
    in.Quad->Render();
  }
  in.ColourTexture->Deactivate();
  if (writesDepth)
  {
    in.DepthTexture->Deactivate();
  }
}

void vtkShadeKitVolumeRayCastMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  if (this->Internal->Quad)
  {
    this->Internal->Quad->ReleaseGraphicsResources(window);
    this->Internal->Quad.reset();
  }
  this->Internal->ColourTexture->ReleaseGraphicsResources(window);
  this->Internal->DepthTexture->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkShadeKitVolumeRayCastMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SampleDistance: " << this->SampleDistance << "\n"
     << indent << "Tricubic: " << this->Tricubic << "\n"
     << indent << "PreIntegrated: " << this->PreIntegrated << "\n"
     << indent << "Jitter: " << this->Jitter << " (seed " << this->Seed << ")\n"
     << indent << "EarlyTermination: " << this->EarlyTermination << "\n"
     << indent << "EmptySpaceSkipping: " << this->EmptySpaceSkipping << "\n"
     << indent << "Shadows: " << this->Shadows << "\n"
     << indent << "ScatteringBlend: " << this->ScatteringBlend << ", Anisotropy: " << this->Anisotropy << "\n";
}
