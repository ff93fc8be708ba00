#include "vtkShadingPolyDataMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkLight.h"
#include "vtkLightCollection.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLHelper.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShadeKitShaderBuilder.h"
#include "vtkShaderProgram.h"

vtkStandardNewMacro(vtkShadingPolyDataMapper);

using vtkShadeKitGLSL::vec3;

namespace
{
vec3 Times(const double* colour, double coefficient)
{
  return vec3(colour[0], colour[1], colour[2]) * coefficient;
}

vec3 TransformPoint(vtkMatrix4x4* m, const double* p)
{
  double in[4] = { p[0], p[1], p[2], 1.0 }, out[4];
  m->MultiplyPoint(in, out);
  return vec3(out[0] / out[3], out[1] / out[3], out[2] / out[3]);
}

} // namespace

vtkShadingPolyDataMapper::vtkShadingPolyDataMapper() = default;

//------------------------------------------------------------------------------
void vtkShadingPolyDataMapper::SetShadingModel(Shading model)
{
  this->ShadingModel = model;
  this->ShadingModelSet = true;
  this->Modified();
}

vtkShadingPolyDataMapper::Shading vtkShadingPolyDataMapper::GetShadingModelFor(vtkActor* actor) const
{
  if (this->ShadingModelSet)
  {
    return this->ShadingModel;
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

void vtkShadingPolyDataMapper::SetShininess(double n)
{
  this->Shininess = n;
  this->Modified();
}

void vtkShadingPolyDataMapper::SetReflection(Reflection model)
{
  this->Extras.Model = model;
  this->Modified();
}

void vtkShadingPolyDataMapper::SetEmission(double r, double g, double b)
{
  this->Extras.Emission = vec3(r, g, b);
  this->Modified();
}

void vtkShadingPolyDataMapper::SetLightingModel(const vtkShadeKitLightingModel& model)
{
  this->Model = model;
  this->ModelGiven = true;
  this->Modified();
}

void vtkShadingPolyDataMapper::SetPhysicalMaterial(
  vtkShadeKitMaterial::Fresnel fresnel, double indexOfRefraction, double roughness, double metallic)
{
  this->Extras.FresnelModel = fresnel;
  this->Extras.IndexOfRefraction = indexOfRefraction;
  this->Extras.Roughness = roughness;
  this->Extras.Metallic = metallic;
  this->Modified();
}

//------------------------------------------------------------------------------
vtkShadeKitMaterial vtkShadingPolyDataMapper::MaterialOf(vtkActor* actor) const
{
  vtkShadeKitMaterial m = this->Extras;
  vtkProperty* p = actor->GetProperty();
  m.Ambient = Times(p->GetAmbientColor(), p->GetAmbient());
  m.Diffuse = Times(p->GetDiffuseColor(), p->GetDiffuse());
  m.Specular = Times(p->GetSpecularColor(), p->GetSpecular());
  m.Shininess = this->Shininess >= 0.0 ? this->Shininess : p->GetSpecularPower();
  m.Opacity = p->GetOpacity();
  return m;
}

//------------------------------------------------------------------------------
vtkShadeKitLightingModel vtkShadingPolyDataMapper::LightingModelOf(vtkRenderer* renderer) const
{
  if (this->ModelGiven)
  {
    return this->Model;
  }
  vtkShadeKitLightingModel model;
  const double* ambient = renderer->GetAmbient();
  model.GlobalAmbient = vec3(ambient[0], ambient[1], ambient[2]);
  model.TwoSided = renderer->GetTwoSidedLighting() != 0;
  return model;
}

//------------------------------------------------------------------------------
std::vector<vtkShadeKitLight> vtkShadingPolyDataMapper::LightsOf(vtkRenderer* renderer) const
{
  std::vector<vtkShadeKitLight> lights;
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetModelViewTransformMatrix();
  vtkLightCollection* collection = renderer->GetLights();
  vtkCollectionSimpleIterator it;
  collection->InitTraversal(it);
  while (vtkLight* light = collection->GetNextLight(it))
  {
    if (!light->GetSwitch())
    {
      continue;
    }
    vtkShadeKitLight l;
    const double intensity = light->GetIntensity();
    l.Ambient = Times(light->GetAmbientColor(), intensity);
    l.Diffuse = Times(light->GetDiffuseColor(), intensity);
    l.Specular = Times(light->GetSpecularColor(), intensity);
    const vec3 position = TransformPoint(view, light->GetTransformedPosition());
    const vec3 focal = TransformPoint(view, light->GetTransformedFocalPoint());
    l.Direction = focal - position;
    if (!light->GetPositional())
    {
      l.Kind = vtkShadeKitLight::Type::Directional;
    }
    else
    {
      l.Position = position;
      const double* k = light->GetAttenuationValues();
      l.Attenuation = vec3(k[0], k[1], k[2]);
      l.SpotCutoff = light->GetConeAngle();
      l.SpotExponent = light->GetExponent();
      l.Kind = l.SpotCutoff < 180.0 ? vtkShadeKitLight::Type::Spot : vtkShadeKitLight::Type::Point;
    }
    lights.push_back(l);
  }
  return lights;
}

//------------------------------------------------------------------------------
vtkShadingPolyDataMapper::Draw vtkShadingPolyDataMapper::DrawFor(vtkRenderer* ren, vtkActor* act) const
{
  Draw d{ this->LightingModelOf(ren), this->LightsOf(ren), this->MaterialOf(act), {} };
  d.Features = vtkShadeKitShaderFeatures::FromScene(d.Model, d.Lights, d.Material, this->GetShadingModelFor(act));
  // Lit per fragment, the colours are VTK's own per-fragment ones (scalars, colour textures,
  // backface properties). Per vertex (Gouraud) they are the property's.
  const bool vertexNormals =
    this->CurrentInput && this->CurrentInput->GetPointData()->GetNormals() != nullptr;
  d.Features.ExternalColours = d.Features.ShadingModel != Shading::Constant &&
    !(d.Features.ShadingModel == Shading::Gouraud && vertexNormals);
  return d;
}

//------------------------------------------------------------------------------
bool vtkShadingPolyDataMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  // The base class also refreshes its record of the lighting; always let it run.
  const bool base = this->Superclass::GetNeedToRebuildShaders(cellBO, ren, act);
  Draw draw = this->DrawFor(ren, act);
  auto previous = this->Draws.find(&cellBO);
  const bool changed =
    previous == this->Draws.end() || previous->second.Features.Key() != draw.Features.Key();
  this->Draws[&cellBO] = std::move(draw);
  return base || changed;
}

//------------------------------------------------------------------------------
void vtkShadingPolyDataMapper::ReplaceShaderLight(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  if (this->PrimitiveInfo[this->LastBoundBO].LastLightComplexity == 0)
  {
    // Lighting off (or lines and points without normals): VTK's unlit colour.
    this->LastFeatures = vtkShadeKitShaderFeatures();
    this->LastFeatures.ShadingModel = Shading::Constant;
    this->Superclass::ReplaceShaderLight(shaders, ren, act);
    return;
  }
  // GetNeedToRebuildShaders() has just gathered this draw (VTK calls it first).
  const vtkShadeKitShaderFeatures& features = this->Draws[this->LastBoundBO].Features;
  this->LastFeatures = features;
  const std::string& lighting = vtkShadeKitShaderBuilder::LightingSource(features);
  const std::string viewer =
    features.LocalViewer ? "normalize(-vertexVC.xyz)" : "vec3(0.0, 0.0, 1.0)";
  std::string vs = shaders[vtkShader::Vertex]->GetSource();
  std::string fs = shaders[vtkShader::Fragment]->GetSource();
  // Per-vertex lighting needs per-vertex normals; without them VTK derives the normal per
  // fragment from the surface itself, and the lighting is per fragment too (DrawFor()).
  if (!features.ExternalColours)
  {
    // Per vertex, front and back (the fragment picks by facing, as OpenGL's two-sided lighting).
    vtkShaderProgram::Substitute(vs, "//VTK::Light::Dec",
      lighting + "\nout vec3 skFrontColour;\nout vec3 skBackColour;\n");
    const std::string vsViewer =
      features.LocalViewer ? "normalize(-vertexVCVSOutput.xyz)" : "vec3(0.0, 0.0, 1.0)";
    vtkShaderProgram::Substitute(vs, "//VTK::Light::Impl",
      // (Only sk_shade and what it calls are in the variant: no helper of the formulas here.)
      "  vec3 skN = length(normalVCVSOutput) > 0.0 ? normalize(normalVCVSOutput) : vec3(0.0, 0.0, 1.0);\n"
      "  vec3 skV = " + vsViewer + ";\n"
      // OpenGL clamps each vertex's colour to [0, 1] before interpolating it (2.14.1).
      "  skFrontColour = clamp(sk_shade(vertexVCVSOutput.xyz, skN, skV), 0.0, 1.0);\n"
      "  skBackColour = " + std::string(features.TwoSided ? "clamp(sk_shade(vertexVCVSOutput.xyz, -skN, skV), 0.0, 1.0)" : "skFrontColour") + ";\n");
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", "in vec3 skFrontColour;\nin vec3 skBackColour;\n");
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
      "  gl_FragData[0] = vec4(gl_FrontFacing ? skFrontColour : skBackColour, opacity);\n"
      "  //VTK::Light::Impl\n",
      false);
  }
  else
  {
    // VTK has turned normalVCVSOutput towards the viewer on back faces (two-sided lighting);
    // one-sided lighting turns it back.
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Dec", lighting);
    vtkShaderProgram::Substitute(fs, "//VTK::Light::Impl",
      std::string("  vec3 skN = ") +
        (features.TwoSided ? "normalVCVSOutput" : "gl_FrontFacing ? normalVCVSOutput : -normalVCVSOutput") +
        ";\n  skDiffuse = diffuseColor;\n  skAmbient = ambientColor;\n"
        "  gl_FragData[0] = vec4(sk_shade(vertexVC.xyz, skN, " + viewer + "), opacity);\n"
        "  //VTK::Light::Impl\n",
      false);
  }
  shaders[vtkShader::Vertex]->SetSource(vs);
  shaders[vtkShader::Fragment]->SetSource(fs);
}

//------------------------------------------------------------------------------
void vtkShadingPolyDataMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act)
{
  this->Superclass::ReplaceShaderValues(shaders, ren, act);
  if (this->LastBoundBO == &this->Primitives[PrimitiveTris])
  {
    this->LastVertexShader = shaders[vtkShader::Vertex]->GetSource();
    this->LastFragmentShader = shaders[vtkShader::Fragment]->GetSource();
  }
}

//------------------------------------------------------------------------------
void vtkShadingPolyDataMapper::SetLightingShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act)
{
  if (this->PrimitiveInfo[&cellBO].LastLightComplexity == 0)
  {
    this->Superclass::SetLightingShaderParameters(cellBO, ren, act);
    return;
  }
  const Draw& draw = this->Draws[&cellBO]; // gathered this frame by GetNeedToRebuildShaders()
  vtkShaderProgram* program = cellBO.Program;
  for (const auto& u :
    vtkShadeKitShaderBuilder::Uniforms(draw.Features, draw.Model, draw.Lights, draw.Material))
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
}

//------------------------------------------------------------------------------
void vtkShadingPolyDataMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastFeatures: " << this->LastFeatures.Describe() << "\n";
}
