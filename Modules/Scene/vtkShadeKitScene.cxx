#include "vtkShadeKitScene.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkColorTransferFunction.h"
#include "vtkContourValues.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkLight.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPiecewiseFunction.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataTangents.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitImageIsosurface.h"
#include "vtkShadeKitMeshFileReader.h"
#include "vtkShadeKitMipmapTexture.h"
#include "vtkShadeKitOpenImageIOReader.h"
#include "vtkShadeKitPolyDataMapper.h"
#include "vtkShadeKitPolyDataNormals.h"
#include "vtkShadeKitRayTracingKeys.h"
#include "vtkShadeKitSceneParser.h"
#include "vtkShadeKitSheppLoganSource.h"
#include "vtkShadeKitTextureCoordinates.h"
#include "vtkShadeKitVolumeFileReader.h"
#include "vtkShadeKitVolumeRayCastMapper.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkTexture.h"
#include "vtkTransform.h"
#include "vtkTriangleFilter.h"
#include "vtkVolume.h"
#include "vtkVolumeProperty.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkShadeKitScene);

namespace
{
using Object = vtkShadeKitSceneDescription::Object;

double Parameter(const Object& object, const char* name, size_t i = 0)
{
  return object.SourceParameters.at(name).at(i);
}

vtkSmartPointer<vtkPolyData> MakeSource(const Object& object)
{
  vtkSmartPointer<vtkAlgorithm> source;
  if (object.SourceType == "sphere")
  {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(Parameter(object, "radius"));
    sphere->SetCenter(Parameter(object, "center", 0), Parameter(object, "center", 1), Parameter(object, "center", 2));
    sphere->SetThetaResolution(static_cast<int>(Parameter(object, "theta_resolution")));
    sphere->SetPhiResolution(static_cast<int>(Parameter(object, "phi_resolution")));
    source = sphere;
  }
  else if (object.SourceType == "plane")
  {
    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    const double w = Parameter(object, "width") / 2, h = Parameter(object, "height") / 2;
    plane->SetOrigin(-w, -h, 0);
    plane->SetPoint1(w, -h, 0);
    plane->SetPoint2(-w, h, 0);
    plane->SetXResolution(static_cast<int>(Parameter(object, "x_resolution")));
    plane->SetYResolution(static_cast<int>(Parameter(object, "y_resolution")));
    source = plane;
  }
  else if (object.SourceType == "cube")
  {
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(Parameter(object, "x_length"));
    cube->SetYLength(Parameter(object, "y_length"));
    cube->SetZLength(Parameter(object, "z_length"));
    cube->SetCenter(Parameter(object, "center", 0), Parameter(object, "center", 1), Parameter(object, "center", 2));
    source = cube;
  }
  else if (object.SourceType == "cylinder")
  {
    auto cylinder = vtkSmartPointer<vtkCylinderSource>::New();
    cylinder->SetRadius(Parameter(object, "radius"));
    cylinder->SetHeight(Parameter(object, "height"));
    cylinder->SetResolution(static_cast<int>(Parameter(object, "resolution")));
    cylinder->SetCapping(Parameter(object, "capping") != 0);
    cylinder->SetCenter(Parameter(object, "center", 0), Parameter(object, "center", 1), Parameter(object, "center", 2));
    source = cylinder;
  }
  else // torus: the parser admits nothing else
  {
    vtkNew<vtkParametricTorus> torus;
    torus->SetRingRadius(Parameter(object, "ring_radius"));
    torus->SetCrossSectionRadius(Parameter(object, "cross_section_radius"));
    auto surface = vtkSmartPointer<vtkParametricFunctionSource>::New();
    surface->SetParametricFunction(torus);
    surface->SetUResolution(static_cast<int>(Parameter(object, "u_resolution")));
    surface->SetVResolution(static_cast<int>(Parameter(object, "v_resolution")));
    surface->GenerateTextureCoordinatesOn();
    source = surface;
  }
  // Every source becomes triangles, so that later shading modes see the same mesh.
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> out = triangles->GetOutput();
  return out;
}

void ApplyMaterial(const vtkShadeKitSceneDescription::Material& m, vtkProperty* property)
{
  // vtkProperty keeps a coefficient and a colour per term; the scene's colour is their product.
  property->SetAmbient(1.0);
  property->SetAmbientColor(m.Ambient.data());
  property->SetDiffuse(1.0);
  property->SetDiffuseColor(m.Diffuse.data());
  property->SetSpecular(1.0);
  property->SetSpecularColor(m.Specular.data());
  property->SetSpecularPower(m.Shininess);
  property->SetOpacity(m.Opacity);
}

// Fills the keys that the scene did not give from the mesh file's own material (.mtl).
void MergeFileMaterial(const vtkShadeKitMeshFileReader::FileMaterial& file,
                       vtkShadeKitSceneDescription::Material& material)
{
  if (!file.Present)
  {
    return;
  }
  auto take = [&material](const char* key, bool has, const vtkShadeKitColor& from, vtkShadeKitColor& to)
  {
    if (has && !material.Given.count(key))
    {
      to = from;
    }
  };
  take("ambient", file.HasAmbient, file.Ambient, material.Ambient);
  take("diffuse", file.HasDiffuse, file.Diffuse, material.Diffuse);
  take("specular", file.HasSpecular, file.Specular, material.Specular);
  take("emission", file.HasEmission, file.Emission, material.Emission);
  if (file.HasShininess && !material.Given.count("shininess"))
  {
    material.Shininess = file.Shininess;
  }
  if (file.HasOpacity && !material.Given.count("opacity"))
  {
    material.Opacity = file.Opacity;
  }
  // The file's diffuse texture (map_Kd, baseColorTexture) with its own coordinates, unless the
  // scene gives one.
  if (!file.DiffuseMap.empty() && !material.Given.count("texture"))
  {
    material.Map = vtkShadeKitSceneDescription::Texture();
    material.Map.File = file.DiffuseMap;
  }
}

using Shading = vtkShadeKitSceneDescription::Shading;

int FaceMethodOf(vtkShadeKitSceneDescription::NormalMethod method)
{
  switch (method)
  {
    case vtkShadeKitSceneDescription::NormalMethod::Triangle:
      return vtkShadeKitPolyDataNormals::TRIANGLE;
    case vtkShadeKitSceneDescription::NormalMethod::ThreeVertex:
      return vtkShadeKitPolyDataNormals::THREE_VERTEX;
    default: // Newell's, also for the file's own normals where a mesh lacks them
      return vtkShadeKitPolyDataNormals::NEWELL;
  }
}

int WeightingOf(vtkShadeKitSceneDescription::NormalWeighting weighting)
{
  switch (weighting)
  {
    case vtkShadeKitSceneDescription::NormalWeighting::Uniform:
      return vtkShadeKitPolyDataNormals::UNIFORM;
    case vtkShadeKitSceneDescription::NormalWeighting::Area:
      return vtkShadeKitPolyDataNormals::AREA;
    default:
      return vtkShadeKitPolyDataNormals::ANGLE;
  }
}

vtkSmartPointer<vtkLight> MakeLight(const vtkShadeKitSceneDescription::Light& l)
{
  auto light = vtkSmartPointer<vtkLight>::New();
  light->SetAmbientColor(l.Ambient.data());
  light->SetDiffuseColor(l.Diffuse.data());
  light->SetSpecularColor(l.Specular.data());
  light->SetIntensity(1.0);
  if (l.Type == vtkShadeKitSceneDescription::LightType::Headlight)
  {
    light->SetLightTypeToHeadlight();
    return light;
  }
  light->SetLightTypeToSceneLight();
  if (l.Shadow.On)
  {
    vtkShadeKitRayTracingKeys::SetShadows(light, true);
  }
  if (l.Type == vtkShadeKitSceneDescription::LightType::Area)
  {
    // For the ray tracers, the shape; for the raster renderer, a light of the same power at its
    // centre: a flat emitter of radiance L and area A is, from afar, a spot of intensity L A
    // cos(angle) (cutoff 90 degrees, exponent 1), a sphere a point light of intensity L pi r^2;
    // a light's colour c is an intensity of pi c, so c = L A / pi and L r^2, with the inverse
    // square law.
    using Shape = vtkShadeKitSceneDescription::AreaShape;
    const double pi = 3.14159265358979323846;
    const double r = 0.5 * l.Size[0];
    const double area = l.Shape == Shape::Rectangle ? l.Size[0] * l.Size[1] : pi * r * r;
    const double scale = l.Shape == Shape::Sphere ? r * r : area / pi;
    double diffuse[3], specular[3];
    for (int c = 0; c < 3; ++c)
    {
      diffuse[c] = l.Diffuse[c] * scale;
      specular[c] = l.Specular[c] * scale;
    }
    light->SetDiffuseColor(diffuse);
    light->SetSpecularColor(specular);
    light->PositionalOn();
    light->SetPosition(l.Position.data());
    light->SetFocalPoint(l.Position[0] + l.Direction[0], l.Position[1] + l.Direction[1],
                         l.Position[2] + l.Direction[2]);
    light->SetAttenuationValues(0.0, 0.0, 1.0);
    light->SetConeAngle(l.Shape == Shape::Sphere ? 180.0 : 90.0);
    light->SetExponent(l.Shape == Shape::Sphere ? 0.0 : 1.0);
    const int shape = l.Shape == Shape::Rectangle ? 0 : l.Shape == Shape::Disc ? 1 : 2;
    const double size[2] = { l.Size[0], l.Shape == Shape::Rectangle ? l.Size[1] : l.Size[0] };
    vtkShadeKitRayTracingKeys::SetAreaLight(light, shape, size, l.Up.data(), l.Diffuse.data());
    return light;
  }
  if (l.Type == vtkShadeKitSceneDescription::LightType::Directional)
  {
    // VTK aims a directional light from Position towards FocalPoint.
    light->PositionalOff();
    light->SetFocalPoint(0, 0, 0);
    light->SetPosition(-l.Direction[0], -l.Direction[1], -l.Direction[2]);
    return light;
  }
  light->PositionalOn();
  light->SetPosition(l.Position.data());
  light->SetAttenuationValues(l.Attenuation.data());
  if (l.Type == vtkShadeKitSceneDescription::LightType::Spot)
  {
    light->SetFocalPoint(l.Position[0] + l.Direction[0], l.Position[1] + l.Direction[1],
                         l.Position[2] + l.Direction[2]);
    light->SetConeAngle(l.SpotCutoff);
    light->SetExponent(l.SpotExponent);
  }
  else
  {
    light->SetFocalPoint(l.Position[0], l.Position[1], l.Position[2] - 1);
    light->SetConeAngle(180.0);
  }
  return light;
}

// The object's "transform": scale, then rotate, then translate.
vtkSmartPointer<vtkTransform> PlacementOf(const vtkShadeKitSceneDescription::Object& object)
{
  const auto& placement = object.Placement;
  auto transform = vtkSmartPointer<vtkTransform>::New();
  transform->PostMultiply();
  transform->Scale(placement.Scale.data());
  transform->RotateWXYZ(placement.RotateAngle, placement.RotateAxis.data());
  transform->Translate(placement.Translate.data());
  return transform;
}

// The actor of one object: ShadeKit's mapper with the object's shading, reflection and material,
// and its placement.
vtkSmartPointer<vtkActor> MakeActor(const vtkShadeKitSceneDescription::Object& object, vtkPolyData* geometry,
                                    const vtkShadeKitSceneDescription::Material& material,
                                    const vtkShadeKitLightingModel& lightingModel, vtkTexture* texture)
{
  // ShadeKit's mapper draws what the scene says: true Gouraud, the chosen reflection model,
  // emission, shininess without VTK's clamp at 128, and OpenGL's light model.
  vtkNew<vtkShadeKitPolyDataMapper> mapper;
  mapper->SetInputData(geometry);
  mapper->ScalarVisibilityOff();
  if (material.VertexColours)
  {
    // The mesh's bytes as they are: colour for ambient and diffuse, alpha times the opacity.
    mapper->ScalarVisibilityOn();
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
  }
  mapper->SetReflection(object.Reflection);
  mapper->SetPhysicalMaterial(material.Fresnel, material.IndexOfRefraction, material.Roughness, material.Metallic);
  mapper->SetEmission(material.Emission[0], material.Emission[1], material.Emission[2]);
  mapper->SetShininess(material.Shininess);
  mapper->SetThinShell(material.EdgeOpacity, material.ShellExponent);
  mapper->SetLightingModel(lightingModel);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  ApplyMaterial(material, property);
  const auto any = [](const vtkShadeKitColor& c) { return c[0] > 0.0 || c[1] > 0.0 || c[2] > 0.0; };
  if (any(material.Reflectivity) || any(material.Transmission) || any(material.Absorption))
  {
    vtkShadeKitRayTracingKeys::SetGlobalMaterial(property, material.Reflectivity.data(), material.Transmission.data(),
                                                 material.Absorption.data());
  }
  if (texture)
  {
    actor->SetTexture(texture);
    mapper->SetTextureMode(material.Map.Mode);
  }
  switch (object.Shading)
  {
    case Shading::Constant:
      mapper->SetShadingModelToConstant(); // VTK's unlit colour: ambient + diffuse
      if (material.VertexColours)
      {
        // Lit, a vertex's colour is its ambient and diffuse colour (OpenGL's colour material);
        // unlit, it is the colour, once.
        property->SetAmbient(0.0);
      }
      break;
    case Shading::Auto:
      property->SetInterpolationToPhong();
      mapper->SetShadingModelToAuto();
      mapper->SetErrorBudget(object.ErrorBudget);
      break;
    case Shading::Flat:
      property->SetInterpolationToFlat();
      mapper->SetShadingModelToFlat();
      break;
    case Shading::Gouraud:
      property->SetInterpolationToGouraud();
      mapper->SetShadingModelToGouraud();
      break;
    case Shading::Phong:
      property->SetInterpolationToPhong();
      mapper->SetShadingModelToPhong();
      break;
  }
  if (object.FlatRule == vtkShadeKitSceneDescription::FlatRule::ProvokingVertex)
  {
    mapper->SetFlatShadingRule(vtkShadeKitPolyDataMapper::FlatShadingRule::ProvokingVertex);
  }
  mapper->SetPerspectiveCorrectInterpolation(object.Interpolation ==
                                             vtkShadeKitSceneDescription::Interpolation::Perspective);
  mapper->SetClosedSurfaceCulling(object.HiddenFaces == vtkShadeKitSceneDescription::Culling::Auto);
  using Drawn = vtkShadeKitSceneDescription::Representation;
  property->SetRepresentation(object.Drawn == Drawn::Wireframe  ? VTK_WIREFRAME
                                : object.Drawn == Drawn::Points ? VTK_POINTS
                                                                : VTK_SURFACE);
  property->SetEdgeVisibility(object.Drawn == Drawn::SurfaceWithEdges);
  property->SetEdgeColor(object.EdgeColour.data());
  property->SetLineWidth(static_cast<float>(object.LineWidth));
  property->SetPointSize(static_cast<float>(object.PointSize));
  if (object.Shading == Shading::Flat && (object.Drawn == Drawn::Wireframe || object.Drawn == Drawn::Points))
  {
    // Flat lines and points are lit per vertex (each takes its provoking vertex's colour), and
    // VTK uploads no point normals under its flat interpolation: the property keeps Gouraud's.
    property->SetInterpolationToGouraud();
  }
  actor->SetUserTransform(PlacementOf(object));
  return actor;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitScene::LoadFile(const std::string& fileName)
{
  vtkShadeKitSceneDescription parsed;
  if (!vtkShadeKitSceneParser::ParseFile(fileName, parsed, this->ErrorMessage, this->AllowAnyPath))
  {
    return false;
  }
  this->SetDescription(parsed);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::LoadMesh(const std::string& fileName)
{
  vtkShadeKitSceneDescription parsed;
  if (!vtkShadeKitSceneParser::DescribeMesh(fileName, parsed, this->ErrorMessage, this->AllowAnyPath))
  {
    return false;
  }
  this->SetDescription(parsed);
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitScene::SetDescription(const vtkShadeKitSceneDescription& description)
{
  this->Description = description;
  this->ErrorMessage.clear();
  this->Modified();
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::Populate(vtkRenderer* renderer)
{
  const vtkShadeKitSceneDescription& scene = this->Description;
  this->Warnings.clear();
  vtkShadeKitLightingModel lightingModel;
  const auto& ambient = scene.Model.GlobalAmbient;
  lightingModel.GlobalAmbient = vtkShadeKitGLSL::vec3(ambient[0], ambient[1], ambient[2]);
  lightingModel.LocalViewer = scene.Model.LocalViewer;
  lightingModel.AttenuationConvention = scene.Model.Attenuation;
  lightingModel.TwoSided = false; // OpenGL's default (GL_LIGHT_MODEL_TWO_SIDE)

  // Read every mesh and grid first: a scene with one bad file adds nothing.
  std::vector<vtkSmartPointer<vtkActor>> actors;
  std::vector<vtkSmartPointer<vtkVolume>> volumes;
  for (size_t index = 0; index < scene.Objects.size(); ++index)
  {
    const auto& object = scene.Objects[index];
    vtkSmartPointer<vtkPolyData> geometry;
    vtkShadeKitSceneDescription::Material material = object.Surface;
    if (object.Kind == vtkShadeKitSceneDescription::ObjectKind::Surface)
    {
      if (!this->ReadGeometry(index, geometry, material))
      {
        return false;
      }
    }
    else
    {
      vtkSmartPointer<vtkImageData> grid;
      if (!this->ReadGrid(index, grid))
      {
        return false;
      }
      if (object.Kind == vtkShadeKitSceneDescription::ObjectKind::Volume)
      {
        vtkSmartPointer<vtkVolume> volume;
        if (!this->MakeVolume(index, grid, lightingModel, volume))
        {
          return false;
        }
        volumes.push_back(volume);
        continue;
      }
      if (!this->ExtractIsosurface(index, grid, geometry))
      {
        return false;
      }
    }
    if (!this->GiveNormals(index, geometry))
    {
      return false;
    }
    vtkSmartPointer<vtkTexture> texture, normalMap;
    if (!material.Map.File.empty() && !this->MakeTexture(index, material.Map, geometry, texture))
    {
      return false;
    }
    if (!material.NormalMap.File.empty() && !this->MakeNormalMap(index, material, geometry, normalMap))
    {
      return false;
    }
    if (material.VertexColours)
    {
      vtkDataArray* colours = geometry->GetPointData()->GetScalars();
      if (!colours || colours->GetDataType() != VTK_UNSIGNED_CHAR || colours->GetNumberOfComponents() < 3)
      {
        this->ErrorMessage = scene.FileName + ": objects[" + std::to_string(index) +
          "].material.vertex_colours: " + (object.Mesh.empty() ? "the " + object.SourceType + " source" : object.Mesh) +
          " has no per-vertex colours (a PLY file's red, green, blue and alpha)";
        return false;
      }
    }
    auto actor = MakeActor(object, geometry, material, lightingModel, texture);
    if (normalMap)
    {
      actor->GetProperty()->SetNormalTexture(normalMap);
      actor->GetProperty()->SetNormalScale(material.NormalStrength);
    }
    actors.push_back(actor);
  }

  renderer->SetBackground(scene.Output.Background.data());
  renderer->SetUseHiddenLineRemoval(scene.HiddenLineRemoval);
  renderer->SetBackgroundAlpha(1.0); // opaque images: a viewer shows what the scene says
  renderer->SetAmbient(scene.Model.GlobalAmbient.data());
  for (const auto& actor : actors)
  {
    renderer->AddActor(actor);
  }
  for (const auto& volume : volumes)
  {
    renderer->AddVolume(volume);
  }
  this->AddLights(renderer);
  this->PlaceCamera(renderer);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::ReadGeometry(size_t index, vtkSmartPointer<vtkPolyData>& geometry,
                                    vtkShadeKitSceneDescription::Material& material)
{
  const vtkShadeKitSceneDescription& scene = this->Description;
  const auto& object = scene.Objects[index];
  if (object.Mesh.empty())
  {
    geometry = MakeSource(object);
    return true;
  }
  vtkNew<vtkShadeKitMeshFileReader> reader;
  reader->SetFileName(object.Mesh);
  reader->SetPathPolicy(scene.Files);
  if (!reader->Read())
  {
    this->ErrorMessage = scene.FileName == object.Mesh
      ? reader->GetErrorMessage()
      : scene.FileName + ": objects[" + std::to_string(index) + "]: " + reader->GetErrorMessage();
    return false;
  }
  geometry = reader->GetOutput();
  MergeFileMaterial(reader->GetMaterial(), material);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::GiveNormals(size_t index, vtkSmartPointer<vtkPolyData>& geometry)
{
  const vtkShadeKitSceneDescription& scene = this->Description;
  const auto& object = scene.Objects[index];
  const auto& normal = object.Normal;
  if (normal.Given && normal.Method == vtkShadeKitSceneDescription::NormalMethod::File)
  {
    if (!geometry->GetPointData()->GetNormals())
    {
      this->ErrorMessage = scene.FileName + ": objects[" + std::to_string(index) + "].normals.method: 'file', but " +
        (object.Mesh.empty() ? "the source" : object.Mesh) + " has no normals";
      return false;
    }
    return true;
  }
  // (Flat surfaces light faces; flat lines and points light their vertices.)
  const bool facesOnly = object.Drawn == vtkShadeKitSceneDescription::Representation::Surface ||
    object.Drawn == vtkShadeKitSceneDescription::Representation::SurfaceWithEdges;
  if (!normal.Given &&
      (geometry->GetPointData()->GetNormals() || (object.Shading == Shading::Flat && facesOnly) ||
       object.Shading == Shading::Constant))
  {
    return true; // the file's or the source's normals, or none needed
  }
  // As the scene says; or, where smooth shading needs vertex normals the file lacks,
  // Newell's, angle-weighted, split at 30 degrees (VTK's default feature angle).
  vtkNew<vtkShadeKitPolyDataNormals> normals;
  normals->SetInputData(geometry);
  normals->SetFaceMethod(FaceMethodOf(normal.Method));
  normals->SetWeighting(WeightingOf(normal.Weighting));
  normals->SetFeatureAngle(normal.Given ? normal.FeatureAngle : 30.0);
  // ShadeKit's mapper makes face normals itself (flat: in its geometry shader); per-cell normals
  // would only cost 12 bytes a face, and a texture buffer on the GPU.
  normals->ComputeCellNormalsOff();
  normals->Update();
  geometry = normals->GetOutput();
  std::string report;
  const std::pair<vtkIdType, const char*> counts[] = { { normals->GetDegenerateFaces(), "zero-area faces skipped" },
                                                       { normals->GetRepeatedVertices(), "repeated vertices ignored" },
                                                       { normals->GetNonManifoldEdges(), "non-manifold edges" },
                                                       { normals->GetFlippedFaces(), "faces re-oriented" },
                                                       { normals->GetVerticesWithoutNormal(),
                                                         "vertices with no valid face, given (0, 0, 1)" } };
  for (const auto& [count, what] : counts)
  {
    if (count > 0)
    {
      report += (report.empty() ? "" : ", ") + std::to_string(count) + " " + what;
    }
  }
  if (!report.empty())
  {
    this->Warnings.push_back(scene.FileName + ": objects[" + std::to_string(index) + "] (" + object.Name +
                             "): normals: " + report);
  }
  return true;
}

//------------------------------------------------------------------------------
namespace
{
// sRGB's transfer function, decoded (IEC 61966-2-1).
double LinearFromSRGB(double c)
{
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// A texture image VTK uploads as read: 8-bit images as they are (VTK maps one and two channels to
// RGBA); others as float RGB or RGBA (luminance spread to three channels), linearised on the CPU
// when they are sRGB (the GPU decodes only 8-bit sRGB). Non-finite texels are refused.
vtkSmartPointer<vtkImageData> TextureImage(vtkImageData* read, bool sRGB, std::string& problem)
{
  vtkDataArray* texels = read->GetPointData()->GetScalars();
  if (!texels || texels->GetNumberOfTuples() == 0)
  {
    problem = "the image has no pixels";
    return nullptr;
  }
  if (texels->GetDataType() == VTK_UNSIGNED_CHAR)
  {
    return read;
  }
  const int channels = texels->GetNumberOfComponents();
  const int out = channels <= 2 ? channels + 2 : channels;
  vtkNew<vtkFloatArray> converted;
  converted->SetNumberOfComponents(out);
  converted->SetNumberOfTuples(texels->GetNumberOfTuples());
  // 16-bit samples are normalised as the GPU would normalise them.
  const double scale = texels->GetDataType() == VTK_UNSIGNED_SHORT ? 1.0 / 65535.0 : 1.0;
  for (vtkIdType i = 0; i < texels->GetNumberOfTuples(); ++i)
  {
    for (int c = 0; c < out; ++c)
    {
      const bool alpha = (out == 4 && c == 3);
      const int from = channels <= 2 ? (alpha ? 1 : 0) : c;
      double v = texels->GetComponent(i, from) * scale;
      if (!std::isfinite(v))
      {
        int dims[3];
        read->GetDimensions(dims);
        // Named as image tools name pixels: column, then row from the top.
        problem = "texel (" + std::to_string(i % dims[0]) + ", " + std::to_string(dims[1] - 1 - i / dims[0]) + ") is " +
          (std::isnan(v) ? "NaN" : "infinite");
        return nullptr;
      }
      converted->SetComponent(i, c, static_cast<float>(sRGB && !alpha ? LinearFromSRGB(v) : v));
    }
  }
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->CopyStructure(read);
  image->GetPointData()->SetScalars(converted);
  return image;
}
} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitScene::MakeTexture(size_t index, const vtkShadeKitSceneDescription::Texture& map,
                                   vtkSmartPointer<vtkPolyData>& geometry, vtkSmartPointer<vtkTexture>& texture,
                                   const char* key)
{
  using Coordinates = vtkShadeKitSceneDescription::TextureCoordinates;
  const vtkShadeKitSceneDescription& scene = this->Description;
  const auto& object = scene.Objects[index];
  const std::string where = scene.FileName + ": objects[" + std::to_string(index) + "].material." + key + ": ";
  // The coordinates: the mesh's own, or projected; scaled for repeats.
  vtkNew<vtkShadeKitTextureCoordinates> coordinates;
  coordinates->SetInputData(geometry);
  coordinates->SetProjection(
    map.Coordinates == Coordinates::Planar          ? vtkShadeKitTextureCoordinates::Projection::Planar
      : map.Coordinates == Coordinates::Cylindrical ? vtkShadeKitTextureCoordinates::Projection::Cylindrical
      : map.Coordinates == Coordinates::Spherical   ? vtkShadeKitTextureCoordinates::Projection::Spherical
                                                    : vtkShadeKitTextureCoordinates::Projection::Keep);
  coordinates->SetScale(map.Scale[0], map.Scale[1]);
  coordinates->Update();
  if (!coordinates->GetProblem().empty())
  {
    this->ErrorMessage = where + (object.Mesh.empty() ? "the " + object.SourceType + " source" : object.Mesh) + ": " +
      coordinates->GetProblem();
    return false;
  }
  geometry = coordinates->GetOutput();

  vtkNew<vtkShadeKitOpenImageIOReader> reader;
  reader->SetFileName(map.File);
  reader->Update();
  if (!reader->GetErrorMessage().empty())
  {
    this->ErrorMessage = where + reader->GetErrorMessage();
    return false;
  }
  using Space = vtkShadeKitSceneDescription::ColourSpace;
  const bool sRGB = map.Space == Space::SRGB || (map.Space == Space::File && reader->GetColorSpace() == "sRGB");
  std::string problem;
  vtkSmartPointer<vtkImageData> image = TextureImage(reader->GetOutput(), sRGB, problem);
  if (!image)
  {
    this->ErrorMessage = where + map.File + ": " + problem;
    return false;
  }
  using Filter = vtkShadeKitSceneDescription::TextureFilter;
  const bool mipmaps = map.Filter == Filter::Mipmap || map.Filter == Filter::Anisotropic;
  if (mipmaps && reader->GetNumberOfMipLevels() > 1)
  {
    // A multi-resolution file's own levels are its mipmaps (each prepared as level 0 is).
    auto stored = vtkSmartPointer<vtkShadeKitMipmapTexture>::New();
    stored->SetInputData(image);
    std::vector<vtkSmartPointer<vtkImageData>> levels;
    for (int level = 1; level < reader->GetNumberOfMipLevels(); ++level)
    {
      vtkNew<vtkShadeKitOpenImageIOReader> below;
      below->SetFileName(map.File);
      below->SetMipLevel(level);
      below->Update();
      vtkSmartPointer<vtkImageData> converted =
        below->GetErrorMessage().empty() ? TextureImage(below->GetOutput(), sRGB, problem) : nullptr;
      if (!converted)
      {
        this->ErrorMessage = where +
          (below->GetErrorMessage().empty() ? map.File + ": MIP level " + std::to_string(level) + ": " + problem
                                            : below->GetErrorMessage());
        return false;
      }
      levels.push_back(converted);
    }
    if (!stored->SetLevels(levels, problem))
    {
      this->ErrorMessage = where + map.File + ": " + problem;
      return false;
    }
    texture = stored;
  }
  else
  {
    texture = vtkSmartPointer<vtkTexture>::New();
    texture->SetInputData(image);
  }
  const bool eightBit = image->GetScalarType() == VTK_UNSIGNED_CHAR;
  // 8-bit sRGB is decoded by the GPU's sRGB formats, before filtering, as it should be.
  texture->SetUseSRGBColorSpace(sRGB && eightBit);
  if (!eightBit)
  {
    texture->SetColorModeToDirectScalars(); // float texels as they are, above 1 included
  }
  texture->SetInterpolate(map.Filter != Filter::Nearest);
  texture->SetMipmap(map.Filter == Filter::Mipmap || map.Filter == Filter::Anisotropic);
  // (VTK's default is 4 samples: plain trilinear filtering asks for one.)
  texture->SetMaximumAnisotropicFiltering(map.Filter == Filter::Anisotropic ? 16.0f : 1.0f);
  using Wrap = vtkShadeKitSceneDescription::TextureWrap;
  texture->SetWrap(map.Wrap == Wrap::Clamp      ? vtkTexture::ClampToEdge
                     : map.Wrap == Wrap::Mirror ? vtkTexture::MirroredRepeat
                                                : vtkTexture::Repeat);
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::MakeNormalMap(size_t index, const vtkShadeKitSceneDescription::Material& material,
                                     vtkSmartPointer<vtkPolyData>& geometry, vtkSmartPointer<vtkTexture>& texture)
{
  // With a texture, its coordinates are already there (the parser made both maps' the same).
  vtkShadeKitSceneDescription::Texture map = material.NormalMap;
  if (!material.Map.File.empty())
  {
    map.Coordinates = vtkShadeKitSceneDescription::TextureCoordinates::Mesh;
    map.Scale = { { 1.0, 1.0 } };
  }
  if (!this->MakeTexture(index, map, geometry, texture, "normal_map"))
  {
    return false;
  }
  // Tangents along u, from the coordinates (VTK's filter takes triangles); the mapper's normal
  // mapping makes them orthogonal to the interpolated normal per fragment.
  vtkSmartPointer<vtkPolyData> triangles = geometry;
  if (geometry->GetPolys()->GetMaxCellSize() > 3 || geometry->GetNumberOfStrips() > 0)
  {
    vtkNew<vtkTriangleFilter> triangulate;
    triangulate->SetInputData(geometry);
    triangulate->Update();
    triangles = triangulate->GetOutput();
  }
  vtkNew<vtkPolyDataTangents> tangents;
  tangents->SetInputData(triangles);
  tangents->Update();
  geometry = tangents->GetOutput();
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::ReadGrid(size_t index, vtkSmartPointer<vtkImageData>& grid)
{
  const vtkShadeKitSceneDescription& scene = this->Description;
  const auto& object = scene.Objects[index];
  const std::string where = scene.FileName + ": objects[" + std::to_string(index) + "]: ";
  if (!object.Data.File.empty())
  {
    vtkNew<vtkShadeKitVolumeFileReader> reader;
    reader->SetFileName(object.Data.File);
    reader->Update();
    if (!reader->GetErrorMessage().empty())
    {
      this->ErrorMessage = where + reader->GetErrorMessage();
      return false;
    }
    grid = reader->GetOutput();
    return true;
  }
  // The phantom's [-1, 1]^3 box, `size` wide and centred at the origin, cut into voxels whose
  // centres are the samples.
  const auto& dims = object.Data.PhantomDimensions;
  const double size = object.Data.PhantomSize;
  vtkNew<vtkShadeKitSheppLoganSource> phantom;
  phantom->SetDimensions(dims[0], dims[1], dims[2]);
  const double slab = size / dims[0]; // a slice's thickness: one voxel of x
  phantom->SetSpacing(size / dims[0], size / dims[1], object.Data.PhantomSlice ? slab : size / dims[2]);
  if (object.Data.PhantomSlice)
  {
    // Two layers of voxel centres half a voxel either side of the slice's height.
    phantom->CenterGridOff();
    phantom->SetOrigin(0.5 * size * (1.0 / dims[0] - 1.0), 0.5 * size * (1.0 / dims[1] - 1.0),
                       0.5 * size * object.Data.PhantomSliceZ - 0.5 * slab);
  }
  else
  {
    phantom->CenterGridOn();
  }
  phantom->SetHalfSize(0.5 * size);
  phantom->SetSupersampling(object.Data.PhantomSupersampling);
  phantom->Update();
  if (!phantom->GetErrorMessage().empty())
  {
    this->ErrorMessage = where + "phantom: " + phantom->GetErrorMessage();
    return false;
  }
  grid = phantom->GetOutput();
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::ExtractIsosurface(size_t index, vtkImageData* grid, vtkSmartPointer<vtkPolyData>& geometry)
{
  using D = vtkShadeKitSceneDescription;
  const vtkShadeKitSceneDescription& scene = this->Description;
  const auto& extraction = scene.Objects[index].Extraction;
  vtkNew<vtkShadeKitImageIsosurface> isosurface;
  isosurface->SetInputData(grid);
  isosurface->SetMethod(extraction.Method == D::IsosurfaceMethod::FlyingEdges ? vtkShadeKitImageIsosurface::FLYING_EDGES
                          : extraction.Method == D::IsosurfaceMethod::MarchingCubes
                          ? vtkShadeKitImageIsosurface::MARCHING_CUBES
                          : vtkShadeKitImageIsosurface::CGAL_MESHER);
  if (extraction.ByLabel)
  {
    isosurface->LabelModeOn();
    for (int label : extraction.Labels)
    {
      isosurface->AddLabel(label);
    }
  }
  else
  {
    isosurface->SetIsoValue(extraction.IsoValue);
  }
  if (extraction.SmoothingIterations > 0)
  {
    isosurface->SmoothingOn();
    isosurface->SetSmoothingIterations(extraction.SmoothingIterations);
  }
  isosurface->SetNormalMethod(extraction.Normals == D::IsosurfaceNormals::Gradient
                                ? vtkShadeKitImageIsosurface::GRADIENT_NORMALS
                                : vtkShadeKitImageIsosurface::MESH_NORMALS);
  isosurface->Update();
  const std::string where = scene.FileName + ": objects[" + std::to_string(index) + "].isosurface: ";
  if (!isosurface->GetErrorMessage().empty())
  {
    this->ErrorMessage = where + isosurface->GetErrorMessage();
    return false;
  }
  geometry = isosurface->GetOutput();
  if (geometry->GetNumberOfCells() == 0)
  {
    this->ErrorMessage = where + "the surface is empty (the isovalue or labels miss the data's values)";
    return false;
  }
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitScene::MakeVolume(size_t index, vtkImageData* grid, const vtkShadeKitLightingModel& model,
                                  vtkSmartPointer<vtkVolume>& volume)
{
  using D = vtkShadeKitSceneDescription;
  const auto& object = this->Description.Objects[index];
  const auto& style = object.VolumeStyle;
  vtkNew<vtkColorTransferFunction> colour;
  for (const auto& p : style.Colour)
  {
    colour->AddRGBPoint(p[0], p[1], p[2], p[3]);
  }
  vtkNew<vtkPiecewiseFunction> opacity;
  for (const auto& p : style.Opacity)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  vtkNew<vtkVolumeProperty> property;
  property->SetColor(colour);
  property->SetScalarOpacity(opacity);
  property->SetScalarOpacityUnitDistance(style.OpacityUnitDistance);
  property->SetInterpolationType(style.Interpolation == D::VolumeInterpolation::Nearest ? VTK_NEAREST_INTERPOLATION
                                                                                        : VTK_LINEAR_INTERPOLATION);
  property->SetShade(style.Shade ? 1 : 0);
  const auto& m = object.Surface;
  property->SetAmbient(m.Ambient[0]);
  property->SetDiffuse(m.Diffuse[0]);
  property->SetSpecular(m.Specular[0]);
  property->SetSpecularPower(m.Shininess);
  if (style.Mode == D::VolumeMode::Isosurface)
  {
    property->GetIsoSurfaceValues()->SetValue(0, style.IsoValue);
  }

  vtkNew<vtkShadeKitVolumeRayCastMapper> mapper;
  mapper->SetInputData(grid);
  switch (style.Mode)
  {
    case D::VolumeMode::Composite:
      mapper->SetBlendModeToComposite();
      break;
    case D::VolumeMode::Maximum:
      mapper->SetBlendModeToMaximumIntensity();
      break;
    case D::VolumeMode::Minimum:
      mapper->SetBlendModeToMinimumIntensity();
      break;
    case D::VolumeMode::Average:
      mapper->SetBlendModeToAverageIntensity();
      break;
    case D::VolumeMode::Isosurface:
      mapper->SetBlendModeToIsoSurface();
      break;
  }
  mapper->SetSampleDistance(style.SampleDistance);
  mapper->SetTricubic(style.Interpolation == D::VolumeInterpolation::Tricubic);
  mapper->SetJitter(style.Jitter);
  mapper->SetPreIntegrated(style.PreIntegrated);
  mapper->SetShadows(style.Shadows);
  mapper->SetScatteringBlend(style.ScatteringBlend);
  mapper->SetAnisotropy(style.Anisotropy);
  mapper->SetReflection(object.Reflection);
  mapper->SetLightingModel(model); // the scene's local viewer and attenuation convention too

  volume = vtkSmartPointer<vtkVolume>::New();
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  volume->SetUserTransform(PlacementOf(object));
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitScene::AddLights(vtkRenderer* renderer) const
{
  renderer->AutomaticLightCreationOff();
  renderer->RemoveAllLights();
  if (!this->Description.LightsGiven)
  {
    vtkShadeKitSceneDescription::Light headlight;
    headlight.Type = vtkShadeKitSceneDescription::LightType::Headlight;
    renderer->AddLight(MakeLight(headlight));
  }
  for (const auto& light : this->Description.Lights)
  {
    renderer->AddLight(MakeLight(light));
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitScene::PlaceCamera(vtkRenderer* renderer) const
{
  const vtkShadeKitSceneDescription& scene = this->Description;
  vtkCamera* camera = renderer->GetActiveCamera();
  if (scene.View.Given)
  {
    camera->SetPosition(scene.View.Position.data());
    camera->SetFocalPoint(scene.View.FocalPoint.data());
    camera->SetViewUp(scene.View.ViewUp.data());
    camera->SetViewAngle(scene.View.ViewAngle);
    camera->SetParallelProjection(scene.View.Parallel);
    camera->SetParallelScale(scene.View.ParallelScale);
    if (scene.View.HasClippingRange)
    {
      camera->SetClippingRange(scene.View.ClippingRange[0], scene.View.ClippingRange[1]);
    }
    else
    {
      renderer->ResetCameraClippingRange();
    }
  }
  else
  {
    // Framed by VTK, seen from a little to the right and above so that a box shows three faces.
    camera->SetViewAngle(scene.View.ViewAngle);
    renderer->ResetCamera();
    camera->Azimuth(30.0);
    camera->Elevation(20.0);
    camera->OrthogonalizeViewUp();
    renderer->ResetCamera();
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitScene::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << this->Description.FileName << "\n";
  os << indent << "Objects: " << this->Description.Objects.size() << "\n";
  os << indent << "Lights: " << this->Description.Lights.size() << "\n";
}
