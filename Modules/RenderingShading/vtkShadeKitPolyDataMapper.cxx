#include "vtkShadeKitPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkLightingMapPass.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLTexture.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitProvokingMesh.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShadeKitShaderChunks.h"
#include "vtkShadeKitShadingPredictor.h"
#include "vtkShadeKitShadowingPass.h"
#include "vtkShadeKitVTKAdapter.h"
#include "vtkShaderProgram.h"
#include "vtkShadowMapPass.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h" // for GL_TRIANGLES

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

vtkStandardNewMacro(vtkShadeKitPolyDataMapper);

using vtkShadeKitGLSL::vec3;

namespace
{
// The pass that shadows this actor, if any: VTK's vtkShadowMapPass (which declares factor<i>, a
// vec2 whose .r is the renderer's i-th light's share) or a ShadeKit shadowing pass.
vtkOpenGLRenderPass* ShadowPassOf(vtkActor* act)
{
  vtkInformation* info = act->GetPropertyKeys();
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
  {
    return nullptr;
  }
  for (int i = 0; i < info->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
  {
    vtkObjectBase* pass = info->Get(vtkOpenGLRenderPass::RenderPasses(), i);
    if (vtkShadowMapPass::SafeDownCast(pass) || vtkShadeKitShadowingPass::SafeDownCast(pass))
    {
      return static_cast<vtkOpenGLRenderPass*>(pass);
    }
  }
  return nullptr;
}

// Whether vtkLightingMapPass draws this actor: its normal or luminance image is VTK's own
// lighting information, which VTK's mapper writes.
bool LightingMapped(vtkActor* act)
{
  vtkInformation* info = act->GetPropertyKeys();
  return info && (info->Has(vtkLightingMapPass::RENDER_LUMINANCE()) || info->Has(vtkLightingMapPass::RENDER_NORMALS()));
}

// A plain float or vector varying: what follows "in " or "out " is "vec3 name;" (possibly with a
// comment after it). Arrays and flat varyings are not.
bool PlainVarying(const std::string& declaration, std::string& type, std::string& name)
{
  size_t at = 0;
  for (const char* candidate : { "float ", "vec2 ", "vec3 ", "vec4 " })
  {
    if (declaration.compare(0, std::strlen(candidate), candidate) == 0)
    {
      at = std::strlen(candidate);
      type = std::string(candidate, at - 1);
    }
  }
  const size_t nameStart = at;
  while (at < declaration.size() &&
         (std::isalnum(static_cast<unsigned char>(declaration[at])) || declaration[at] == '_'))
  {
    ++at;
  }
  if (nameStart == 0 || at == nameStart || at >= declaration.size() || declaration[at] != ';')
  {
    return false;
  }
  name = declaration.substr(nameStart, at - nameStart);
  return true;
}

// Screen-space (affine) interpolation of every smooth varying, the lecture's anomaly, without
// GLSL's `noperspective`: Mesa's clipper turns noperspective varyings of a clipped triangle into
// NaN. The stage that feeds the rasteriser writes a * w and w, interpolated perspective-correctly
// (clipping handles those exactly); the fragment shader divides them, which gives the
// screen-space interpolation of a: sum(l_i a_i w_i / w_i) / sum(l_i / w_i) over sum(l_i) / sum(l_i / w_i).
// `stage` is the last stage before the rasteriser (vertex, or geometry when there is one) or the
// fragment shader.
std::string ScreenSpaceVaryings(const std::string& source, vtkShader::Type stage)
{
  const bool fragment = stage == vtkShader::Fragment;
  const std::string qualifier = fragment ? "in " : "out ";
  std::istringstream in(source);
  std::ostringstream out;
  std::string conversions; // "name_skW = name * gl_Position.w;" or "name = name_skW / skScreenW;"
  bool declared = false;
  for (std::string line; std::getline(in, line);)
  {
    const size_t start = line.find_first_not_of(" \t");
    std::string type, name;
    if (start != std::string::npos && line.compare(start, qualifier.size(), qualifier) == 0 &&
        PlainVarying(line.substr(start + qualifier.size()), type, name))
    {
      // The varying carries a * w; `name` becomes a global the shader reads or writes as before.
      out << qualifier << type << " " << name << "_skW;\n" << type << " " << name << ";\n";
      conversions += fragment ? "  " + name + " = " + name + "_skW / skScreenW;\n"
                              : "  " + name + "_skW = " + name + " * gl_Position.w;\n";
      continue;
    }
    if (!declared && line.compare(0, 11, "void main()") == 0)
    {
      out << qualifier << "float skScreenW;\n";
      declared = true;
    }
    out << line << "\n";
  }
  std::string result = out.str();
  if (conversions.empty() || !declared)
  {
    return source;
  }
  if (fragment)
  {
    // Before anything in main() reads them.
    const size_t body = result.find('{', result.find("void main()"));
    result.insert(body + 1, "\n" + conversions);
  }
  else if (stage == vtkShader::Geometry)
  {
    const std::string emit = "EmitVertex();";
    const std::string writes = conversions + "  skScreenW = gl_Position.w;\n";
    for (size_t at = result.find(emit); at != std::string::npos;
         at = result.find(emit, at + writes.size() + emit.size()))
    {
      result.insert(at, writes);
    }
  }
  else
  {
    // The end of main(), the last function of VTK's vertex shader: gl_Position is final there.
    const size_t end = result.find_last_of('}');
    result.insert(end, conversions + "  skScreenW = gl_Position.w;\n");
  }
  return result;
}

} // namespace

vtkShadeKitPolyDataMapper::vtkShadeKitPolyDataMapper()
{
  // Uploaded where the input has them: only the provoking-vertex copy does.
  this->MapDataArrayToVertexAttribute("skFaceNormalMC", vtkShadeKitProvokingMesh::FaceNormalArrayName(),
                                      vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
  this->MapDataArrayToVertexAttribute("skFaceCentroidMC", vtkShadeKitProvokingMesh::FaceCentroidArrayName(),
                                      vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::SetFlatShadingRule(FlatShadingRule rule)
{
  this->FlatRule = rule;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetFlatLighting(FlatLighting where)
{
  this->FlatWhere = where;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetShaderSpecialization(bool on)
{
  this->Specialize = on;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetTextureMode(TextureMode mode)
{
  this->EnvironmentMode = mode;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetPerspectiveCorrectInterpolation(bool on)
{
  this->PerspectiveCorrect = on;
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::SetShadingModel(Shading model)
{
  this->ShadingModel = model;
  this->ShadingModelSet = true;
  this->AutoShading = false;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetShadingModelToAuto()
{
  this->ShadingModelSet = true;
  this->AutoShading = true;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetErrorBudget(double rmse)
{
  this->ErrorBudget = rmse;
  this->Modified();
}

vtkShadeKitPolyDataMapper::Shading vtkShadeKitPolyDataMapper::GetShadingModelFor(vtkActor* actor) const
{
  if (this->ShadingModelSet)
  {
    return this->AutoShading ? this->AutoChoice : this->ShadingModel;
  }
  switch (actor->GetProperty()->GetInterpolation())
  {
    case VTK_FLAT:
      return Shading::Flat;
    case VTK_GOURAUD:
      return Shading::Gouraud;
    default:
      return Shading::Phong;
  }
}

void vtkShadeKitPolyDataMapper::SetShininess(double n)
{
  this->Shininess = n;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetThinShell(double edgeOpacity, double exponent)
{
  this->Extras.EdgeOpacity = edgeOpacity;
  this->Extras.ShellExponent = exponent;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetReflection(Reflection model)
{
  this->Extras.Model = model;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetEmission(double r, double g, double b)
{
  this->Extras.Emission = vec3(r, g, b);
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetLightingModel(const vtkShadeKitLightingModel& model)
{
  this->Model = model;
  this->ModelGiven = true;
  this->Modified();
}

void vtkShadeKitPolyDataMapper::SetPhysicalMaterial(vtkShadeKitMaterial::Fresnel fresnel, double indexOfRefraction,
                                                    double roughness, double metallic)
{
  this->Extras.FresnelModel = fresnel;
  this->Extras.IndexOfRefraction = indexOfRefraction;
  this->Extras.Roughness = roughness;
  this->Extras.Metallic = metallic;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkShadeKitMaterial vtkShadeKitPolyDataMapper::MaterialOf(vtkActor* actor) const
{
  return vtkShadeKitVTKAdapter::MaterialOf(actor->GetProperty(), this->Extras, this->Shininess);
}

//------------------------------------------------------------------------------
vtkShadeKitLightingModel vtkShadeKitPolyDataMapper::LightingModelOf(vtkRenderer* renderer) const
{
  return this->ModelGiven ? this->Model : vtkShadeKitVTKAdapter::LightingModelOf(renderer);
}

//------------------------------------------------------------------------------
std::vector<vtkShadeKitLight> vtkShadeKitPolyDataMapper::LightsOf(vtkRenderer* renderer) const
{
  return vtkShadeKitVTKAdapter::LightsOf(renderer);
}

//------------------------------------------------------------------------------
vtkShadeKitPolyDataMapper::Draw vtkShadeKitPolyDataMapper::DrawFor(vtkOpenGLHelper& cellBO, vtkRenderer* ren,
                                                                   vtkActor* act)
{
  Draw d{ this->LightingModelOf(ren), this->LightsOf(ren), this->MaterialOf(act), {} };
  if (this->AutoShading)
  {
    // (Of the input as given, not of the provoking-vertex copy drawn in its place.)
    vtkPolyData* input = this->UserInput ? this->UserInput : this->CurrentInput;
    if (input && input->GetMTime() != this->DeviationTime)
    {
      this->NormalDeviation = vtkShadeKitShadingPredictor::MeanNormalDeviation(input);
      this->DeviationTime = input->GetMTime();
    }
    // The object's radius on screen, for the silhouette's share of the error.
    const double radiusPixels =
      this->CurrentInput && ren->GetRenderWindow() ? vtkShadeKitShadingPredictor::ScreenRadius(act, ren) : 0.0;
    const double ambient =
      std::max({ d.Material.Ambient.x * d.Model.GlobalAmbient.x, d.Material.Ambient.y * d.Model.GlobalAmbient.y,
                 d.Material.Ambient.z * d.Model.GlobalAmbient.z });
    this->PredictedErrors =
      vtkShadeKitShadingPredictor::PredictErrors(d.Material, d.Lights, this->NormalDeviation, radiusPixels, ambient);
    this->AutoChoice = vtkShadeKitShadingPredictor::Choose(this->PredictedErrors, this->ErrorBudget);
  }
  vtkShadeKitShaderFeatures& f = d.Features;
  f = vtkShadeKitShaderFeatures::FromScene(d.Model, d.Lights, d.Material, this->GetShadingModelFor(act));
  this->TextureFeatures(act, f);
  // With the back faces culled (RenderPieceDraw has just decided, SetClosedSurfaceCulling), no
  // back-facing fragment is drawn, and two-sided lighting's front colours are the one-sided
  // ones: the back colours are neither computed nor interpolated.
  f.TwoSided = f.TwoSided && this->LastCulling != Culling::BackFaces;
  // (Constant shading interpolates texture coordinates too.)
  f.ScreenSpaceInterpolation = !this->PerspectiveCorrect;
  // (A thin shell computes its own opacity.)
  f.Opaque = this->OpaqueDraw(act) && !f.ThinShell;
  // Where the colours come from decides where the lighting can be evaluated: colours that
  // exist only per fragment (cell scalars, textures, a backface property) make flat and
  // Gouraud light per fragment, with the face's or the interpolated normal.
  // (The actor's texture, where ShadeKit applies it, is read per fragment but lit per vertex.)
  const bool otherTextures = this->GetNumberOfTextures(act) > (f.Texture ? 1u : 0u);
  const bool pointColours = this->VBOs->GetNumberOfComponents("scalarColor") != 0;
  const bool perFragmentColours = this->HaveCellScalars || otherTextures || act->GetBackfaceProperty() != nullptr;
  if (f.ShadingModel == Shading::Constant)
  {
    // VTK's colours where they vary, else the material's one colour, a uniform.
    f.ExternalColours = pointColours || perFragmentColours;
    return d;
  }
  f.ProvokingVertex = f.ShadingModel == Shading::Flat && this->FlatRule == FlatShadingRule::ProvokingVertex;
  // Shadow maps are looked up per fragment too.
  f.Shadows = ShadowPassOf(act) != nullptr;
  const bool fragmentColours = perFragmentColours || f.Shadows;
  const bool vertexNormals = this->VBOs->GetNumberOfComponents("normalMC") == 3;
  // What the draw rasterises: polygons drawn as a wireframe or as points are lines or points.
  const bool triangles =
    this->GetOpenGLMode(act->GetProperty()->GetRepresentation(), cellBO.PrimitiveType) == GL_TRIANGLES;
  f.LinesOrPoints = !triangles;
  // (As vtkOpenGLPolyDataMapper::DrawingEdges, for this draw rather than the one last bound.)
  f.Edges = triangles && act->GetProperty()->GetEdgeVisibility() && !this->PointPicking;
  switch (f.ShadingModel)
  {
    case Shading::Flat:
      // Lines and points are lit per vertex with the mesh's normals; without them, per fragment.
      f.LitPerFragment = fragmentColours || (!triangles && !vertexNormals) ||
        (triangles && !pointColours && this->FlatPerFragment(f, ren, act));
      f.LitPerVertex = triangles && !f.LitPerFragment && this->FlatPerVertex(f, pointColours, vertexNormals);
      break;
    case Shading::Gouraud:
      f.LitPerFragment = fragmentColours || !vertexNormals;
      break;
    default:
      break;
  }
  // VTK's colours where they vary over the surface (point scalars; per fragment: cell scalars,
  // textures, a backface property); else the material's, multiplied into the lights' uniforms.
  f.ExternalColours = pointColours || ((f.ShadingModel == Shading::Phong || f.LitPerFragment) && fragmentColours);
  if (!this->Specialize)
  {
    f = vtkShadeKitShaderFeatures::AllFeaturesOf(f);
  }
  return d;
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::OneColourPerFace(const vtkShadeKitShaderFeatures& f)
{
  return !f.ProvokingVertex && !f.Texture && !f.ThinShell && !f.Edges;
}

bool vtkShadeKitPolyDataMapper::LitWhereTheFaceIs(const vtkShadeKitShaderFeatures& f)
{
  return f.PointLights > 0 || f.SpotLights > 0 || f.LocalViewer;
}

bool vtkShadeKitPolyDataMapper::NormalAlone(const vtkShadeKitShaderFeatures& f)
{
  return OneColourPerFace(f) && !LitWhereTheFaceIs(f);
}

bool vtkShadeKitPolyDataMapper::UsesFaceCentroids(const vtkShadeKitShaderFeatures& f)
{
  return f.ShadingModel == Shading::Flat && f.LitPerVertex && !f.ProvokingVertex && LitWhereTheFaceIs(f);
}

bool vtkShadeKitPolyDataMapper::DenseOnScreen(vtkRenderer* ren, vtkActor* act, double trianglesPerPixel) const
{
  const double radius = this->CurrentInput ? vtkShadeKitShadingPredictor::ScreenRadius(act, ren) : 0.0;
  const double pixels = 3.14159265358979323846 * radius * radius;
  const vtkIdType triangles = this->CurrentInput ? this->CurrentInput->GetNumberOfPolys() : 0;
  return triangles > 0 && static_cast<double>(triangles) >= trianglesPerPixel * pixels;
}

bool vtkShadeKitPolyDataMapper::FlatPerFragment(const vtkShadeKitShaderFeatures& f, vtkRenderer* ren, vtkActor* act)
{
  // The same colour at every fragment of a face only where it depends on the normal alone.
  if (!NormalAlone(f) || this->FlatWhere == FlatLighting::PerFace || this->FlatWhere == FlatLighting::PerVertex)
  {
    return false;
  }
  if (this->FlatWhere == FlatLighting::PerFragment)
  {
    return true;
  }
  // Auto. Lit per vertex (the provoking-vertex copy drawn: WantsProvokingCopy() has judged the
  // density), or, without the copy, per fragment from a triangle for every 2 pixels, where the
  // geometry shader's cost per triangle exceeds the lighting of the few fragments (llvmpipe).
  const bool perVertex = this->ProvokingCopy && this->CurrentInput == this->ProvokingCopy.Get();
  return !perVertex && this->DenseOnScreen(ren, act, 0.5);
}

bool vtkShadeKitPolyDataMapper::FlatPerVertex(const vtkShadeKitShaderFeatures& f, bool pointColours,
                                              bool vertexNormals) const
{
  if (this->FlatWhere == FlatLighting::PerFace)
  {
    return false;
  }
  if (f.ProvokingVertex)
  {
    // OpenGL's GL_FLAT is this: each vertex lit with its own normal, the last one's colour kept.
    return vertexNormals;
  }
  // The centroid rule, on the copy whose provoking vertices carry the faces' normals, and their
  // centroids where the colour depends on where the face is lit: the same colour, where no
  // vertex colours are averaged.
  return OneColourPerFace(f) && !pointColours && this->CurrentInput != nullptr &&
    this->CurrentInput == this->ProvokingCopy.Get() && this->BuffersSource == this->CurrentInput &&
    this->VBOs->GetNumberOfComponents("skFaceNormalMC") == 3 &&
    (!LitWhereTheFaceIs(f) || this->VBOs->GetNumberOfComponents("skFaceCentroidMC") == 3);
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::WantsProvokingCopy(vtkRenderer* ren, vtkActor* act) const
{
  // What FlatPerVertex() will ask of the draw, as far as it can be told before the buffers are
  // built. (A wrong guess costs only memory: the copy is the same surface, and draws the same
  // image by every path.)
  if (this->GetShadingModelFor(act) != Shading::Flat || this->FlatRule != FlatShadingRule::FaceCentroid ||
      this->FlatWhere == FlatLighting::PerFace || this->FlatWhere == FlatLighting::PerFragment ||
      !this->CopyAccepts(this->CurrentInput) || ren->GetSelector() || LightingMapped(act) || ShadowPassOf(act))
  {
    return false;
  }
  vtkProperty* property = act->GetProperty();
  if (property->GetRepresentation() != VTK_SURFACE || property->GetEdgeVisibility() || !property->GetLighting() ||
      act->GetTexture() || property->GetNumberOfTextures() > 0 || act->GetBackfaceProperty() ||
      this->Extras.EdgeOpacity >= 0.0 ||
      (this->ScalarVisibility &&
       (this->CurrentInput->GetPointData()->GetScalars() || this->CurrentInput->GetCellData()->GetScalars())))
  {
    return false;
  }
  if (this->CopyNeedsCentroids(ren))
  {
    // Where the face's colour depends on where it is lit, the alternative is the geometry
    // shader, which costs more at every density (on llvmpipe 1.87 of stock VTK's frame against
    // 1.13 per vertex at 32 triangles a pixel).
    return true;
  }
  // Auto: per vertex below 4 triangles a pixel, where it costs less than per fragment (on
  // llvmpipe, 0.83 of stock VTK against 0.91 at 2 triangles a pixel, 0.91 against 0.93 at 3,
  // 1.13 against 0.91 at 30). A copy already made is kept up to 8, so that a zoom about the
  // threshold does not build it again and again.
  const bool made = this->ProvokingCopy && this->ProvokingSource == this->CurrentInput;
  return this->FlatWhere == FlatLighting::PerVertex || !this->DenseOnScreen(ren, act, made ? 8.0 : 4.0);
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::CopyNeedsCentroids(vtkRenderer* ren) const
{
  if (this->LightingModelOf(ren).LocalViewer)
  {
    return true;
  }
  const std::vector<vtkShadeKitLight> lights = this->LightsOf(ren);
  return std::any_of(lights.begin(), lights.end(), [](const vtkShadeKitLight& light) { return light.IsPositional(); });
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::CopyAccepts(vtkPolyData* input) const
{
  // Whether the cells are all triangles takes a pass over them: once per input and change, not
  // per frame.
  if (input != this->AcceptedInput || !input || input->GetMTime() != this->AcceptedTime)
  {
    this->AcceptedInput = input;
    this->AcceptedTime = input ? input->GetMTime() : 0;
    this->Accepted = vtkShadeKitProvokingMesh::Accepts(input);
  }
  return this->Accepted;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::RenderPieceStart(vtkRenderer* ren, vtkActor* act)
{
  this->UserInput = this->CurrentInput;
  if (this->WantsProvokingCopy(ren, act))
  {
    // The centroids only where the lights or the viewer need them; once added, kept.
    const bool centroids = this->CopyNeedsCentroids(ren);
    if (!this->ProvokingCopy || this->ProvokingSource != this->CurrentInput ||
        this->ProvokingSourceTime != this->CurrentInput->GetMTime() ||
        (centroids &&
         !this->ProvokingCopy->GetPointData()->GetArray(vtkShadeKitProvokingMesh::FaceCentroidArrayName())))
    {
      this->ProvokingCopy = vtkShadeKitProvokingMesh::Build(this->CurrentInput, centroids);
      this->ProvokingSource = this->CurrentInput;
      this->ProvokingSourceTime = this->CurrentInput->GetMTime();
    }
    if (this->ProvokingCopy)
    {
      this->CurrentInput = this->ProvokingCopy;
    }
  }
  else if (this->ProvokingCopy && !ren->GetSelector())
  {
    // Not kept for later: it is about as large as the input. (Kept through a hardware
    // selection, which draws the input itself for its ids, and is over in a frame.)
    this->ProvokingCopy = nullptr;
    this->ProvokingSource = nullptr;
  }
  this->Superclass::RenderPieceStart(ren, act);
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::OpaqueDraw(vtkActor* act)
{
  // VTK's test of the opacity, the actor's texture and the colours. (A forced-opaque actor may
  // still have an opacity of 0, a property's texture alpha.)
  return !act->GetForceOpaque() && act->HasOpaqueGeometry() &&
    this->GetNumberOfTextures(act) == (act->GetTexture() ? 1u : 0u);
}

void vtkShadeKitPolyDataMapper::SetClosedSurfaceCulling(bool on)
{
  this->CullClosed = on;
  this->Modified();
}

vtkShadeKitClosedSurface::Facing vtkShadeKitPolyDataMapper::FacingOf(vtkPolyData* input) const
{
  // A pass over the polygons and points: once per input and change, not per frame.
  if (input != this->FacingInput || !input || input->GetMTime() != this->FacingTime)
  {
    this->FacingInput = input;
    this->FacingTime = input ? input->GetMTime() : 0;
    this->Facing = vtkShadeKitClosedSurface::Classify(input);
  }
  return this->Facing;
}

vtkShadeKitPolyDataMapper::Culling vtkShadeKitPolyDataMapper::HiddenFaces(vtkRenderer* ren, vtkActor* act)
{
  // (The input as given: the provoking-vertex copy is the same surface, its points duplicated.)
  vtkPolyData* input = this->UserInput ? this->UserInput : this->CurrentInput;
  vtkProperty* property = act->GetProperty();
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  // Where a face turned away could show: through a translucent front, in a wireframe, past a
  // clipping plane, without the depth test; what a selection or the property decides is theirs.
  if (!this->CullClosed || !input || !window || ren->GetSelector() || !this->OpaqueDraw(act) ||
      this->Extras.EdgeOpacity >= 0.0 || property->GetRepresentation() != VTK_SURFACE ||
      property->GetEdgeVisibility() || property->GetVertexVisibility() || property->GetBackfaceCulling() ||
      property->GetFrontfaceCulling() || (this->ClippingPlanes && this->ClippingPlanes->GetNumberOfItems() > 0) ||
      !window->GetState()->GetEnumState(GL_DEPTH_TEST) || input->GetNumberOfVerts() > 0 ||
      input->GetNumberOfLines() > 0 || input->GetNumberOfStrips() > 0)
  {
    return Culling::None;
  }
  const vtkShadeKitClosedSurface::Facing facing = this->FacingOf(input);
  if (facing == vtkShadeKitClosedSurface::Facing::None)
  {
    return Culling::None;
  }
  // The viewer outside every volume, and the near plane cutting none: the bounding box wholly
  // beyond the near plane, in clip coordinates (w > 0 and z > -w at every corner), which holds
  // for any projection, an explicit one included (a shadow pass's light views). For a parallel
  // projection the rays start at the plane.
  vtkCamera* camera = ren->GetActiveCamera();
  vtkNew<vtkMatrix4x4> modelClip;
  vtkMatrix4x4::Multiply4x4(camera->GetCompositeProjectionTransformMatrix(ren->GetTiledAspectRatio(), -1, 1),
                            act->GetMatrix(), modelClip);
  double bounds[6];
  input->GetBounds(bounds);
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[4] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)], bounds[4 + ((corner >> 2) & 1)], 1.0 };
    double clip[4];
    modelClip->MultiplyPoint(p, clip);
    if (!(clip[3] > 0.0) || !(clip[2] + clip[3] > 1e-6 * clip[3]) || !std::isfinite(clip[2]))
    {
      return Culling::None;
    }
  }
  // Which side GL calls front: an outward face seen from outside is counter-clockwise on screen,
  // GL's front, where model to clip coordinates reverse handedness (VTK's camera does: the
  // Jacobian of a projective map has the sign of its matrix's determinant); a mirroring actor or
  // projection turns it the other way.
  const double determinant = modelClip->Determinant();
  if (!(determinant != 0.0) || !std::isfinite(determinant))
  {
    return Culling::None;
  }
  const bool outwardIsFront = determinant < 0.0;
  const bool outward = facing == vtkShadeKitClosedSurface::Facing::Outward;
  return outward == outwardIsFront ? Culling::BackFaces : Culling::FrontFaces;
}

void vtkShadeKitPolyDataMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act)
{
  this->LastCulling = this->HiddenFaces(ren, act);
  if (this->LastCulling == Culling::None)
  {
    this->Superclass::RenderPieceDraw(ren, act);
    return;
  }
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(ren->GetRenderWindow())->GetState();
  vtkOpenGLState::ScopedglEnableDisable culling(state, GL_CULL_FACE);
  int mode = GL_BACK;
  state->vtkglGetIntegerv(GL_CULL_FACE_MODE, &mode);
  state->vtkglCullFace(this->LastCulling == Culling::BackFaces ? GL_BACK : GL_FRONT);
  state->vtkglEnable(GL_CULL_FACE);
  this->Superclass::RenderPieceDraw(ren, act);
  state->vtkglCullFace(static_cast<unsigned int>(mode));
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  // Going from the input to its copy or back rebuilds them whatever the times say.
  return this->Superclass::GetNeedToRebuildBufferObjects(ren, act) || this->BuffersSource != this->CurrentInput;
}

void vtkShadeKitPolyDataMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::BuildBufferObjects(ren, act);
  this->BuffersSource = this->CurrentInput;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::TextureFeatures(vtkActor* act, vtkShadeKitShaderFeatures& f)
{
  // ShadeKit applies the actor's own 2-D texture when it is the draw's only one, with its
  // coordinates in the mesh; every other combination (a property's textures, scalars coloured
  // through a texture, cube maps, VTK's seamless coordinates) is VTK's per-fragment modulation.
  vtkTexture* texture = act->GetTexture();
  const int coordinates = this->VBOs->GetNumberOfComponents(this->GetTextureCoordinateName("actortexture").c_str());
  // (A normal map is VTK's: it bends the interpolated normal, which ShadeKit then lights.)
  const unsigned int normalMaps = act->GetProperty()->GetTexture("normalTex") ? 1 : 0;
  if (!texture || texture->GetCubeMap() || this->GetNumberOfTextures(act) != 1 + normalMaps || this->ColorTextureMap ||
      this->SeamlessU || this->SeamlessV || (coordinates != 1 && coordinates != 2) || this->DrawingVertices)
  {
    return;
  }
  // What the sampler returns: the components VTK uploaded (the actor has loaded its texture before
  // it draws). VTK maps one and two components to RGBA, so that the texels are already OpenGL's
  // (L, L, L, 1) and (L, L, L, A).
  auto* gl = vtkOpenGLTexture::SafeDownCast(texture);
  const int uploaded = gl && gl->GetTextureObject() ? gl->GetTextureObject()->GetComponents() : 0;
  // Whether the texture has alpha (for GL_REPLACE, which keeps the fragment's alpha otherwise):
  // the image's own components.
  const int own = texture->GetInput() ? texture->GetInput()->GetNumberOfScalarComponents() : uploaded;
  if (uploaded < 1 || uploaded > 4 || own < 1 || own > 4)
  {
    return;
  }
  f.Texture = true;
  f.TextureAlpha = own == 2 || own == 4;
  f.TextureLuminance = uploaded <= 2;
  f.TextureMode = this->EnvironmentMode;
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  // Constant shading is drawn as VTK draws unlit surfaces (no normals in the shaders): it lowers
  // the light complexity VTK records; restore it first so that VTK sees no change of its own.
  auto& info = this->PrimitiveInfo[&cellBO];
  auto lowered = this->LoweredLightComplexity.find(&cellBO);
  if (lowered != this->LoweredLightComplexity.end())
  {
    info.LastLightComplexity = lowered->second;
    this->LoweredLightComplexity.erase(lowered);
  }
  // The base class also refreshes its record of the lighting; always let it run.
  const bool base = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  Draw draw;
  draw.Owned = !LightingMapped(act);
  if (draw.Owned)
  {
    draw = this->DrawFor(cellBO, ren, act);
  }
  if (draw.Owned && draw.Features.ShadingModel == Shading::Constant && info.LastLightComplexity > 0)
  {
    this->LoweredLightComplexity[&cellBO] = info.LastLightComplexity;
    info.LastLightComplexity = 0;
  }
  auto previous = this->Draws.find(&cellBO);
  const bool changed = previous == this->Draws.end() || previous->second.Owned != draw.Owned ||
    previous->second.Features.Key() != draw.Features.Key();
  this->Draws[&cellBO] = std::move(draw);
  return base || changed;
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolyDataMapper::LitPerFace(const vtkShadeKitShaderFeatures& f)
{
  return f.ShadingModel == Shading::Flat && !f.LitPerFragment && !f.LinesOrPoints && !f.LitPerVertex;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                                                  vtkActor* act)
{
  this->Superclass::GetShaderTemplate(shaders, ren, act);
  // Flat shading lights each triangle once, in a geometry shader. VTK's own one (for edges)
  // has the same tags and is kept; a user's shader code is left alone.
  const auto draw = this->Draws.find(this->LastBoundBO);
  if (draw != this->Draws.end() && draw->second.Owned && LitPerFace(draw->second.Features) &&
      this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0 &&
      shaders[vtkShader::Geometry]->GetSource().empty())
  {
    shaders[vtkShader::Geometry]->SetSource(vtkShadeKitShaderChunk("flat_face_geometry"));
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                                                   vtkActor* act)
{
  if (!this->Draws[this->LastBoundBO].Owned)
  {
    // Not a shading model: vtkLightingMapPass's normal or luminance image, VTK's own code.
    this->Superclass::ReplaceShaderLight(shaders, ren, act);
    return;
  }
  if (this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity == 0)
  {
    // Unlit (constant shading, lighting off, lines and points without normals).
    this->Superclass::ReplaceShaderLight(shaders, ren, act);
    // Constant shading is this colour: ambient plus diffuse, VTK's colour with lighting off.
    const vtkShadeKitShaderFeatures& drawn = this->Draws[this->LastBoundBO].Features;
    this->LastFeatures = vtkShadeKitShaderFeatures();
    this->LastFeatures.ShadingModel = Shading::Constant;
    this->LastFeatures.Texture = drawn.Texture;
    this->LastFeatures.TextureAlpha = drawn.TextureAlpha;
    this->LastFeatures.TextureLuminance = drawn.TextureLuminance;
    this->LastFeatures.TextureMode = drawn.TextureMode;
    this->LastFeatures.ScreenSpaceInterpolation = drawn.ScreenSpaceInterpolation;
    this->LastFeatures.Opaque = drawn.Opaque;
    this->LastFeatures.ExternalColours = drawn.ExternalColours;
    if (drawn.ShadingModel == Shading::Constant && !drawn.ExternalColours)
    {
      // The material's colour, one uniform (skUnlitColour, what sk_shade() returns), rather than
      // VTK's sum of two products of uniforms, which a software rasteriser computes at every
      // fragment.
      std::string fs = shaders[vtkShader::Fragment]->GetSource();
      vtkShaderProgram::Substitute(fs, "//VTK::TCoord::Dec",
                                   vtkShadeKitShaderBuilder::Declarations(this->LastFeatures) + "\n//VTK::TCoord::Dec");
      vtkShaderProgram::Substitute(fs, "gl_FragData[0] = vec4(ambientColor + diffuseColor, opacity);",
                                   "gl_FragData[0] = vec4(skUnlitColour, opacity);");
      shaders[vtkShader::Fragment]->SetSource(fs);
    }
    return;
  }
  // GetNeedToRebuildShaders() has just gathered this draw (VTK calls it first).
  const vtkShadeKitShaderFeatures& features = this->Draws[this->LastBoundBO].Features;
  this->LastFeatures = features;
  if (LitPerFace(features))
  {
    this->LightPerFace(shaders, features);
  }
  else if ((features.ShadingModel == Shading::Gouraud ||
            (features.ShadingModel == Shading::Flat && (features.LinesOrPoints || features.LitPerVertex))) &&
           !features.LitPerFragment)
  {
    this->LightPerVertex(shaders, features);
  }
  else
  {
    this->LightPerFragment(shaders, features, ren, act);
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::LightPerVertex(std::map<vtkShader::Type, vtkShader*> shaders,
                                               const vtkShadeKitShaderFeatures& features)
{
  // Front and back colours per vertex (glsl/vertex_colours.glsl); the fragment picks by facing.
  // Flat lines and points keep their provoking vertex's colours (flat varyings).
  const std::string qualifier = features.ShadingModel == Shading::Flat ? "flat " : "";
  // With a texture, the specular sums travel apart (skFrontSecondary...), to be added after it.
  const std::vector<std::string> varyings = FacingVaryings(features);
  std::string outputs, copies, gsInputs, gsOutputs, gsCopies;
  for (const std::string& v : varyings)
  {
    outputs += qualifier + "out vec3 " + v + "VSOutput;\n";
    gsInputs += "in vec3 " + v + "VSOutput[];\n";
    gsOutputs += qualifier + "out vec3 " + v + "GSOutput;\n";
    gsCopies += "    " + v + "GSOutput = " + v + "VSOutput[i];\n";
  }
  if (features.Texture)
  {
    copies = "  skFrontSecondaryVSOutput = skFrontSecondary;\n" +
      std::string(features.TwoSided ? "  skBackSecondaryVSOutput = skBackSecondary;\n" : "");
  }
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  // Flat triangles under the centroid rule: the provoking-vertex copy's face normals.
  const bool faceNormals = features.ShadingModel == Shading::Flat && features.LitPerVertex && !features.ProvokingVertex;
  if (faceNormals)
  {
    outputs += "in vec3 skFaceNormalMC;\n";
    if (vs.find("uniform mat3 normalMatrix;") == std::string::npos)
    {
      outputs += "uniform mat3 normalMatrix;\n";
    }
  }
  // Lit at the face's centroid where that matters: the copy's offset to it, scaled as VTK
  // scaled the positions it uploaded (skVertexScale), added to the provoking vertex's.
  const bool centroids = UsesFaceCentroids(features);
  if (centroids)
  {
    outputs += "in vec3 skFaceCentroidMC;\nuniform vec3 skVertexScale;\n";
  }
  vtkShaderProgram::Substitute(vs, "//VTK::Light::Dec",
                               vtkShadeKitShaderBuilder::LightingSource(features) + "\n" + outputs);
  vtkShaderProgram::Substitute(
    vs, "//VTK::Light::Impl",
    std::string(features.TwoSided ? "" : "  vec3 skBackColour;\n") + "  sk_vertex_colours(" +
      (centroids ? "(MCVCMatrix * vec4(vertexMC.xyz + skVertexScale * skFaceCentroidMC, 1.0)).xyz"
                 : "vertexVCVSOutput.xyz") +
      ", " + (faceNormals ? "normalMatrix * skFaceNormalMC" : "normalVCVSOutput") + ", " +
      (features.ExternalColours ? "scalarColor.rgb" : "vec3(0.0)") + ", skFrontColourVSOutput, " +
      (features.TwoSided ? "skBackColourVSOutput" : "skBackColour") + ");\n" + copies);
  shaders[vtkShader::Vertex]->SetSource(vs);
  // VTK's edge geometry shader, where edges are drawn, passes the colours on to the fragments.
  std::string gs = shaders[vtkShader::Geometry]->GetSource();
  if (!gs.empty())
  {
    vtkShaderProgram::Substitute(gs, "//VTK::Light::Dec", gsInputs + gsOutputs);
    vtkShaderProgram::Substitute(gs, "//VTK::Light::Impl", gsCopies);
    shaders[vtkShader::Geometry]->SetSource(gs);
  }
  UseFacingColours(shaders[vtkShader::Fragment], qualifier.c_str(), features);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::LightPerFace(std::map<vtkShader::Type, vtkShader*> shaders,
                                             const vtkShadeKitShaderFeatures& features)
{
  // Each triangle's colours, once, in the geometry shader (glsl/face_colours.glsl), from its
  // corners, the provoking vertex's normal where the mesh has normals, and its point scalars.
  std::string gs = shaders[vtkShader::Geometry]->GetSource();
  const bool vertexNormals = gs.find("in vec3 normalVCVSOutput[]") != std::string::npos;
  const std::string colour = features.ExternalColours ? "vertexColorVSOutput[" : "";
  const auto corner = [&](int i)
  { return features.ExternalColours ? colour + std::to_string(i) + "].rgb" : std::string("vec3(0.0)"); };
  std::string outputs;
  for (const std::string& v : FacingVaryings(features))
  {
    outputs += "flat out vec3 " + v + "GSOutput;\n";
  }
  vtkShaderProgram::Substitute(gs, "//VTK::Light::Dec",
                               vtkShadeKitShaderBuilder::LightingSource(features) + "\n" + outputs);
  vtkShaderProgram::Substitute(
    gs, "//VTK::Normal::Start",
    "//VTK::Normal::Start\n  vec3 skFaceFront, skFaceBack;\n"
    "  sk_face_colours(vertexVCVSOutput[0].xyz, vertexVCVSOutput[1].xyz, vertexVCVSOutput[2].xyz, " +
      std::string(vertexNormals ? "normalVCVSOutput[2]" : "vec3(0.0)") + ", " + corner(0) + ", " + corner(1) + ", " +
      corner(2) + ", skFaceFront, skFaceBack);");
  vtkShaderProgram::Substitute(
    gs, "//VTK::Light::Impl",
    std::string("skFrontColourGSOutput = skFaceFront;\n") +
      (features.TwoSided ? "    skBackColourGSOutput = skFaceBack;\n" : "") +
      (features.Texture ? "    skFrontSecondaryGSOutput = skFrontSecondary;\n" : "") +
      (features.Texture && features.TwoSided ? "    skBackSecondaryGSOutput = skBackSecondary;\n" : ""));
  shaders[vtkShader::Geometry]->SetSource(gs);
  // (VTK's shader cache renames the fragment shader's VSOutput inputs to GSOutput.)
  UseFacingColours(shaders[vtkShader::Fragment], "flat ", features);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::UseFacingColours(vtkShader* fragment, const char* qualifier,
                                                 const vtkShadeKitShaderFeatures& features)
{
  // The front colour on front faces, the back one on back faces, as OpenGL's two-sided lighting.
  std::string fs = fragment->GetSource();
  std::string inputs;
  for (const std::string& v : FacingVaryings(features))
  {
    inputs += std::string(qualifier) + "in vec3 " + v + "VSOutput;\n";
  }
  if (features.ThinShell || features.Texture)
  {
    // What the fragment itself computes (the texture environment, a thin shell's opacity) needs
    // the variant's defines, formulas and uniforms here too.
    inputs += vtkShadeKitShaderBuilder::Preamble(features) + vtkShadeKitShaderChunk("texture_environment") +
      vtkShadeKitShaderChunk("thin_shell");
  }
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", inputs);
  vtkShaderProgram::Substitute(
    fs, "//VTK::Light::Impl",
    std::string(features.TwoSided ? "  gl_FragData[0] = vec4(gl_FrontFacing ? skFrontColourVSOutput : "
                                    "skBackColourVSOutput, "
                                  : "  gl_FragData[0] = vec4(skFrontColourVSOutput, ") +
      FragmentOpacity(features) + ");\n" +
      std::string(!features.Texture ? ""
                    : features.TwoSided
                    ? "  vec3 skSecondary = gl_FrontFacing ? skFrontSecondaryVSOutput : skBackSecondaryVSOutput;\n"
                    : "  vec3 skSecondary = skFrontSecondaryVSOutput;\n") +
      EdgeBlend(features) + "  //VTK::Light::Impl\n",
    false);
  fragment->SetSource(fs);
}

//------------------------------------------------------------------------------
std::string vtkShadeKitPolyDataMapper::EdgeBlend(const vtkShadeKitShaderFeatures& features, bool textured)
{
  // Edges are drawn over the finished surface: after its texture, where it has one.
  return features.Edges && features.Texture == textured
    ? "  gl_FragData[0].rgb = mix(gl_FragData[0].rgb, edgeColor, skEdgeCoverage);\n"
    : "";
}

//------------------------------------------------------------------------------
std::string vtkShadeKitPolyDataMapper::FragmentOpacity(const vtkShadeKitShaderFeatures& features)
{
  // VTK's opacity (the property's, times a scalar's alpha), or a thin shell's from it.
  return features.ThinShell ? "sk_fragment_opacity(opacity, normalVCVSOutput, vertexVC.xyz, cameraParallel == 1)"
                            : "opacity";
}

//------------------------------------------------------------------------------
std::vector<std::string> vtkShadeKitPolyDataMapper::FacingVaryings(const vtkShadeKitShaderFeatures& features)
{
  // Back colours differ from the front ones only under two-sided lighting: else one set, a
  // varying less to interpolate (or for the geometry shader to emit) at every vertex.
  std::vector<std::string> names = { "skFrontColour" };
  if (features.Texture)
  {
    names.emplace_back("skFrontSecondary");
  }
  if (features.TwoSided)
  {
    names.emplace_back("skBackColour");
    if (features.Texture)
    {
      names.emplace_back("skBackSecondary");
    }
  }
  return names;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::ReplaceShaderTCoord(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                                                    vtkActor* act)
{
  const auto draw = this->Draws.find(this->LastBoundBO);
  if (draw != this->Draws.end() && draw->second.Owned && draw->second.Features.Texture)
  {
    // OpenGL's order: lighting gave the primary colour (gl_FragData[0]) and, when lit, the
    // specular sum (skSecondary); the texture acts on the first, the second is added after
    // (glsl/texture_environment.glsl). Its tag taken, VTK only declares the sampler and the
    // coordinates. Unlit draws (constant shading) have no specular sum.
    const vtkShadeKitShaderFeatures& f = draw->second.Features;
    const bool lit = this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0;
    const std::string name = this->GetTextureCoordinateName("actortexture");
    const std::string coordinates =
      this->VBOs->GetNumberOfComponents(name.c_str()) == 1 ? "vec2(" + name + "VCVSOutput, 0.0)" : name + "VCVSOutput";
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    // The lit paths have the chunk already; an unlit draw gets it with the defines.
    if (fs.find("vec4 sk_texture_environment(") == std::string::npos)
    {
      vtkShaderProgram::Substitute(
        fs, "//VTK::TCoord::Dec", f.Defines() + vtkShadeKitShaderChunk("texture_environment") + "\n//VTK::TCoord::Dec");
    }
    vtkShaderProgram::Substitute(
      fs, "//VTK::TCoord::Impl",
      "  if (gl_FrontFacing || showTexturesOnBackface)\n  {\n"
      "    gl_FragData[0] = sk_texture_environment(gl_FragData[0], sk_texel(texture(actortexture, " +
        coordinates + ")), " + (lit ? "skSecondary" : "vec3(0.0)") + ");\n  }\n" +
        (lit ? "  else\n  {\n    gl_FragData[0].rgb += skSecondary;\n  }\n" : "") + EdgeBlend(f, true));
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderTCoord(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::ReplaceShaderEdges(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                                                   vtkActor* act)
{
  const auto draw = this->Draws.find(this->LastBoundBO);
  if (draw != this->Draws.end() && draw->second.Owned && draw->second.Features.Edges &&
      this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity > 0)
  {
    // VTK darkens the diffuse colour and replaces the ambient one near an edge, then lights the
    // result, so that its edges are lit; ShadeKit lights the surface's own colours and blends
    // the edge colour over them (glsl/edge_coverage.glsl). Its tag taken, VTK keeps only its
    // geometry shader and declarations.
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "//VTK::Edges::Dec",
                                 vtkShadeKitShaderChunk("edge_coverage") + "\n//VTK::Edges::Dec");
    vtkShaderProgram::Substitute(fs, "//VTK::Edges::Impl",
                                 "  float skEdgeCoverage = sk_edge_coverage(edgeEqn, lineWidth, gl_FragCoord.xy);\n");
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  this->Superclass::ReplaceShaderEdges(shaders, ren, act);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::LightPerFragment(std::map<vtkShader::Type, vtkShader*> shaders,
                                                 const vtkShadeKitShaderFeatures& features, vtkRenderer* ren,
                                                 vtkActor* act)
{
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  std::string shadowFactors;
  if (features.Shadows)
  {
    // The shadow pass's factor of the renderer's i-th light (switched on or not) goes to that
    // light's place in ShadeKit's per-type arrays, in the order LightsOf() lists them; a light
    // a ShadeKit pass does not shadow is lit in full.
    auto* shadeKitPass = vtkShadeKitShadowingPass::SafeDownCast(ShadowPassOf(act));
    int counts[3] = { 0, 0, 0 };
    vtkMatrix4x4* view = ren->GetActiveCamera()->GetModelViewTransformMatrix();
    vtkCollectionSimpleIterator it;
    ren->GetLights()->InitTraversal(it);
    int index = 0;
    for (vtkLight* light = ren->GetLights()->GetNextLight(it); light;
         light = ren->GetLights()->GetNextLight(it), ++index)
    {
      if (!light->GetSwitch())
      {
        continue;
      }
      const int loop = features.LoopOf(vtkShadeKitVTKAdapter::LightOf(light, view));
      std::string factor = "factor" + std::to_string(index) + ".r";
      if (shadeKitPass)
      {
        factor = shadeKitPass->GetShadowFactor(index);
        factor = factor.empty() ? "1.0" : factor;
      }
      shadowFactors += std::string("  ") + vtkShadeKitShaderFeatures::LoopPrefix(loop) + "Shadow[" +
        std::to_string(counts[loop]++) + "] = " + factor + ";\n";
    }
  }
  // (vtkShadowMapPass keeps the tag when it adds its declarations: ours come after them.)
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", vtkShadeKitShaderBuilder::LightingSource(features));
  vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
                               shadowFactors +
                                 "  gl_FragData[0] = vec4(sk_fragment_colour(vertexVC.xyz, normalVCVSOutput, "
                                 "cameraParallel == 1, diffuseColor, ambientColor), " +
                                 FragmentOpacity(features) + ");\n" + EdgeBlend(features) + "  //VTK::Light::Impl\n",
                               false);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren,
                                                    vtkActor* act)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  const auto draw = this->Draws.find(this->LastBoundBO);
  if (draw != this->Draws.end() && draw->second.Owned && draw->second.Features.Opaque)
  {
    // VTK's template discards fragments of alpha 0, which an opaque draw has none of. (Left
    // as it is if VTK's text differs.)
    std::string fs = shaders[vtkShader::Fragment]->GetSource();
    vtkShaderProgram::Substitute(fs, "  if (gl_FragData[0].a <= 0.0)\n    {\n    discard;\n    }\n", "");
    shaders[vtkShader::Fragment]->SetSource(fs);
  }
  if (draw != this->Draws.end() && draw->second.Owned && draw->second.Features.ScreenSpaceInterpolation)
  {
    // The lecture's anomaly: every varying interpolated linearly in screen space.
    const bool geometry = !shaders[vtkShader::Geometry]->GetSource().empty();
    const auto last = geometry ? vtkShader::Geometry : vtkShader::Vertex;
    shaders[last]->SetSource(ScreenSpaceVaryings(shaders[last]->GetSource(), last));
    shaders[vtkShader::Fragment]->SetSource(
      ScreenSpaceVaryings(shaders[vtkShader::Fragment]->GetSource(), vtkShader::Fragment));
  }
  if (this->LastBoundBO == &this->Primitives[PrimitiveTris])
  {
    this->LastVertexShader = shaders[vtkShader::Vertex]->GetSource();
    this->LastGeometryShader = shaders[vtkShader::Geometry]->GetSource();
    this->LastFragmentShader = shaders[vtkShader::Fragment]->GetSource();
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  const Draw& draw = this->Draws[&cellBO]; // gathered this frame by GetNeedToRebuildShaders()
  const bool ownConstant = draw.Owned && draw.Features.ShadingModel == Shading::Constant &&
    !draw.Features.ExternalColours && this->PrimitiveInfo[&cellBO].LastLightComplexity == 0;
  if ((this->PrimitiveInfo[&cellBO].LastLightComplexity == 0 || !draw.Owned) && !ownConstant)
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, act);
    return;
  }
  vtkShaderProgram* program = cellBO.Program;
  vtkProperty* property = act->GetProperty();
  for (const auto& u : vtkShadeKitShaderBuilder::Uniforms(draw.Features, draw.Model, draw.Lights, draw.Material,
                                                          property->GetAmbient(), property->GetDiffuse()))
  {
    const int count = static_cast<int>(u.Values.size()) / u.Components;
    if (u.Components == 3)
    {
      program->SetUniform3fv(u.Name.c_str(), count, u.Values.data());
    }
    else
    {
      program->SetUniform1fv(u.Name.c_str(), count, u.Values.data());
    }
  }
  if (UsesFaceCentroids(draw.Features))
  {
    // The scale VTK applied to the positions it uploaded (vtkOpenGLVertexBufferObject's
    // coordinate shift and scale, for precision far from the origin), per axis.
    vtkOpenGLVertexBufferObject* positions = this->VBOs->GetVBO("vertexMC");
    float scale[3] = { 1.0f, 1.0f, 1.0f };
    if (positions && positions->GetCoordShiftAndScaleEnabled() && positions->GetScale().size() == 3)
    {
      for (int c = 0; c < 3; ++c)
      {
        scale[c] = static_cast<float>(positions->GetScale()[static_cast<size_t>(c)]);
      }
    }
    program->SetUniform3f("skVertexScale", scale);
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastFeatures: " << this->LastFeatures.Describe() << "\n";
}
