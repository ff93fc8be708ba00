#include "vtkShadeKitSceneParser.h"

#include "vtkShadeKitInputFile.h"
#include "vtkShadeKitMeshFileReader.h"

#include <nlohmann/json.hpp>

#include <dirent.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>

using json = nlohmann::json;

namespace
{
// Thrown with the key path and the problem; turned into "file: path: problem" at the top.
struct SceneError
{
  std::string Path;
  std::string Problem;
};

std::string TypeName(const json& value)
{
  return value.type_name();
}

std::string Join(const std::vector<std::string>& words)
{
  std::string out;
  for (const auto& w : words)
  {
    out += (out.empty() ? "" : ", ") + w;
  }
  return out;
}

// Walks one JSON object: each key must be read by the caller, and Finish() rejects the rest.
class ObjectReader
{
public:
  ObjectReader(const json& value, std::string path)
    : Value(value)
    , Path(std::move(path))
  {
    if (!this->Value.is_object())
    {
      throw SceneError{ this->PathOrRoot(), "expected an object, got " + TypeName(this->Value) };
    }
  }

  const json* Find(const std::string& key)
  {
    this->Known.push_back(key);
    auto it = this->Value.find(key);
    return it == this->Value.end() ? nullptr : &*it;
  }

  std::string Child(const std::string& key) const { return this->Path.empty() ? key : this->Path + "." + key; }

  void Finish() const
  {
    for (auto it = this->Value.begin(); it != this->Value.end(); ++it)
    {
      if (std::find(this->Known.begin(), this->Known.end(), it.key()) == this->Known.end())
      {
        throw SceneError{ this->Child(it.key()), "unknown key (expected one of: " + Join(this->Known) + ")" };
      }
    }
  }

  double Number(const std::string& key, double fallback)
  {
    const json* v = this->Find(key);
    return v ? AsNumber(*v, this->Child(key)) : fallback;
  }

  bool Boolean(const std::string& key, bool fallback)
  {
    const json* v = this->Find(key);
    if (!v)
    {
      return fallback;
    }
    if (!v->is_boolean())
    {
      throw SceneError{ this->Child(key), "expected true or false, got " + TypeName(*v) };
    }
    return v->get<bool>();
  }

  std::string Choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed)
  {
    const json* v = this->Find(key);
    if (!v)
    {
      return fallback;
    }
    if (!v->is_string())
    {
      throw SceneError{ this->Child(key), "expected a string, got " + TypeName(*v) };
    }
    const std::string s = v->get<std::string>();
    if (std::find(allowed.begin(), allowed.end(), s) == allowed.end())
    {
      throw SceneError{ this->Child(key), "'" + s + "' is not one of: " + Join(allowed) };
    }
    return s;
  }

  // One of an enumeration's names in the file (vtkShadeKitSceneNames), as its value.
  template <typename Enum>
  Enum Choice(const std::string& key, Enum fallback)
  {
    Enum value = fallback;
    vtkShadeKitSceneValue(this->Choice(key, vtkShadeKitSceneName(fallback), vtkShadeKitSceneNameList<Enum>()), value);
    return value;
  }

  // An [x, y, z] triple; `greyAllowed` also takes one number for (v, v, v), as colours do.
  std::array<double, 3> Triple(const std::string& key, const std::array<double, 3>& fallback, bool greyAllowed)
  {
    const json* v = this->Find(key);
    return v ? AsTriple(*v, this->Child(key), greyAllowed) : fallback;
  }

  static double AsNumber(const json& v, const std::string& path)
  {
    if (!v.is_number())
    {
      throw SceneError{ path, "expected a number, got " + TypeName(v) };
    }
    const double d = v.get<double>();
    if (!std::isfinite(d))
    {
      throw SceneError{ path, "expected a finite number" };
    }
    // Every number of a scene reaches the GPU as a float: 1e300 would be infinite there.
    if (std::fabs(d) > static_cast<double>(FLT_MAX))
    {
      throw SceneError{ path, "must be within the range of a float (at most 3.4e38 in magnitude)" };
    }
    return d;
  }

  static std::array<double, 3> AsTriple(const json& v, const std::string& path, bool greyAllowed)
  {
    if (greyAllowed && v.is_number())
    {
      const double d = AsNumber(v, path);
      return { { d, d, d } };
    }
    if (!v.is_array() || v.size() != 3)
    {
      throw SceneError{ path,
                        std::string("expected an array of 3 numbers") + (greyAllowed ? " (or one number)" : "") +
                          ", got " + (v.is_array() ? "an array of " + std::to_string(v.size()) : TypeName(v)) };
    }
    std::array<double, 3> out{};
    for (size_t i = 0; i < 3; ++i)
    {
      out[i] = AsNumber(v[i], path + "[" + std::to_string(i) + "]");
    }
    return out;
  }

  const json& Value;
  std::string Path;
  std::vector<std::string> Known;

private:
  std::string PathOrRoot() const { return this->Path.empty() ? "(top level)" : this->Path; }
};

void Require(bool ok, const std::string& path, const std::string& problem)
{
  if (!ok)
  {
    throw SceneError{ path, problem };
  }
}

void RequireColor(const vtkShadeKitColor& c, const std::string& path)
{
  Require(c[0] >= 0 && c[1] >= 0 && c[2] >= 0, path, "colour components must be >= 0");
}

// A share of the light, per channel: each component from 0 to 1.
void RequireShare(const vtkShadeKitColor& c, const std::string& path)
{
  Require(c[0] >= 0 && c[0] <= 1 && c[1] >= 0 && c[1] <= 1 && c[2] >= 0 && c[2] <= 1, path,
          "each component must be from 0 to 1");
}

std::string ChannelName(size_t c)
{
  return c == 0 ? "red" : c == 1 ? "green" : "blue";
}

// A number as a person would write it (0.6, not 0.600000).
std::string Decimal(double d)
{
  std::ostringstream out;
  out << d;
  return out.str();
}

double Length(const vtkShadeKitVector& v)
{
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void ParseImage(const json& value, vtkShadeKitSceneDescription::Image& image)
{
  ObjectReader r(value, "image");
  const double w = r.Number("width", image.Width);
  const double h = r.Number("height", image.Height);
  for (auto [name, d] : { std::make_pair("width", w), std::make_pair("height", h) })
  {
    Require(d == std::floor(d) && d >= 1 && d <= vtkShadeKitSceneParser::MaximumImageSide, r.Child(name),
            "must be a whole number from 1 to " + std::to_string(vtkShadeKitSceneParser::MaximumImageSide));
  }
  const std::string tooLarge =
    vtkShadeKitSceneParser::CheckImageSize(static_cast<long long>(w), static_cast<long long>(h));
  Require(tooLarge.empty(), "image", tooLarge);
  image.Width = static_cast<int>(w);
  image.Height = static_cast<int>(h);
  image.Background = r.Triple("background", image.Background, true);
  RequireColor(image.Background, r.Child("background"));
  const double samples = r.Number("multisamples", image.MultiSamples);
  Require(samples == std::floor(samples) && samples >= 0 && samples <= 64, r.Child("multisamples"),
          "must be a whole number from 0 to 64");
  image.MultiSamples = static_cast<int>(samples);
  r.Finish();
}

void ParseCamera(const json& value, vtkShadeKitSceneDescription::Camera& camera)
{
  ObjectReader r(value, "camera");
  camera.Given = true;
  camera.Position = r.Triple("position", camera.Position, false);
  camera.FocalPoint = r.Triple("focal_point", camera.FocalPoint, false);
  camera.ViewUp = r.Triple("view_up", camera.ViewUp, false);
  camera.ViewAngle = r.Number("view_angle", camera.ViewAngle);
  Require(camera.ViewAngle > 0 && camera.ViewAngle < 180, r.Child("view_angle"),
          "must be between 0 and 180 degrees (exclusive)");
  const vtkShadeKitVector sight{ { camera.FocalPoint[0] - camera.Position[0], camera.FocalPoint[1] - camera.Position[1],
                                   camera.FocalPoint[2] - camera.Position[2] } };
  Require(Length(sight) > 0, r.Child("focal_point"), "must differ from camera.position");
  Require(Length(camera.ViewUp) > 0, r.Child("view_up"), "must not be the zero vector");
  const vtkShadeKitVector cross{ { sight[1] * camera.ViewUp[2] - sight[2] * camera.ViewUp[1],
                                   sight[2] * camera.ViewUp[0] - sight[0] * camera.ViewUp[2],
                                   sight[0] * camera.ViewUp[1] - sight[1] * camera.ViewUp[0] } };
  Require(Length(cross) > 1e-12 * Length(sight) * Length(camera.ViewUp), r.Child("view_up"),
          "must not be parallel to the direction of view");
  if (const json* range = r.Find("clipping_range"))
  {
    const std::string path = r.Child("clipping_range");
    Require(range->is_array() && range->size() == 2, path, "expected [near, far]");
    camera.ClippingRange[0] = ObjectReader::AsNumber((*range)[0], path + "[0]");
    camera.ClippingRange[1] = ObjectReader::AsNumber((*range)[1], path + "[1]");
    Require(camera.ClippingRange[0] > 0 && camera.ClippingRange[1] > camera.ClippingRange[0], path,
            "needs 0 < near < far");
    camera.HasClippingRange = true;
  }
  camera.Parallel = r.Choice("projection", "perspective", { "perspective", "parallel" }) == "parallel";
  camera.ParallelScale = r.Number("parallel_scale", camera.ParallelScale);
  Require(camera.ParallelScale > 0, r.Child("parallel_scale"), "must be > 0");
  r.Finish();
}

void ParseLighting(const json& value, vtkShadeKitSceneDescription::Lighting& lighting)
{
  ObjectReader r(value, "lighting");
  lighting.GlobalAmbient = r.Triple("global_ambient", lighting.GlobalAmbient, true);
  RequireColor(lighting.GlobalAmbient, r.Child("global_ambient"));
  lighting.LocalViewer = r.Boolean("local_viewer", lighting.LocalViewer);
  lighting.Attenuation = r.Choice("attenuation", lighting.Attenuation);
  r.Finish();
}

int WholeNumber(const json& v, const std::string& path, int lo, int hi);

// "lights[i].size" of an area light: a rectangle's [width, height] (one number: a square), a
// disc's or a sphere's diameter; each > 0 (a light of no area emits nothing) and at most 1e6.
void ParseAreaSize(const json& size, const std::string& path, vtkShadeKitSceneDescription::Light& light)
{
  using Shape = vtkShadeKitSceneDescription::AreaShape;
  if (light.Shape == Shape::Rectangle)
  {
    const char* expected = "must be [width, height] or one number (a square), each > 0 and at most 1e6 world units";
    Require(size.is_number() || (size.is_array() && size.size() == 2), path, expected);
    for (size_t i = 0; i < 2; ++i)
    {
      const std::string where = size.is_number() ? path : path + "[" + std::to_string(i) + "]";
      light.Size[i] = ObjectReader::AsNumber(size.is_number() ? size : size[i], where);
      Require(light.Size[i] > 0 && light.Size[i] <= 1e6, where, expected);
    }
    return;
  }
  const std::string shape = vtkShadeKitSceneName(light.Shape);
  Require(!size.is_array(), path,
          "a " + shape + "'s size is one number, its diameter (> 0, at most 1e6 world units), not an array");
  const double diameter = ObjectReader::AsNumber(size, path);
  Require(diameter > 0 && diameter <= 1e6, path, "a " + shape + "'s diameter must be > 0 and at most 1e6 world units");
  light.Size = { { diameter, diameter } };
}

vtkShadeKitSceneDescription::Light ParseLight(const json& value, const std::string& path)
{
  ObjectReader r(value, path);
  vtkShadeKitSceneDescription::Light light;
  Require(r.Find("type") != nullptr, r.Child("type"),
          "missing (one of: " + Join(vtkShadeKitSceneNameList<vtkShadeKitSceneDescription::LightType>()) + ")");
  light.Type = r.Choice("type", light.Type);
  using Type = vtkShadeKitSceneDescription::LightType;
  using Shape = vtkShadeKitSceneDescription::AreaShape;
  const bool area = light.Type == Type::Area;
  if (area)
  {
    light.Shape = r.Choice("shape", light.Shape);
  }
  // A sphere emits from all of itself: it has a centre but no direction.
  const bool positional = light.Type == Type::Point || light.Type == Type::Spot || area;
  const bool directed =
    light.Type == Type::Directional || light.Type == Type::Spot || (area && light.Shape != Shape::Sphere);
  const std::string article = area ? "an " : "a ";
  if (positional)
  {
    Require(r.Find("position") != nullptr, r.Child("position"),
            "missing (" + article + vtkShadeKitSceneName(light.Type) + " light needs one)");
    light.Position = r.Triple("position", light.Position, false);
  }
  if (directed)
  {
    Require(r.Find("direction") != nullptr, r.Child("direction"),
            "missing (" + article + vtkShadeKitSceneName(light.Type) + " light needs one)");
    light.Direction = r.Triple("direction", light.Direction, false);
    Require(Length(light.Direction) > 0, r.Child("direction"), "must not be the zero vector");
  }
  else if (area)
  {
    Require(r.Find("direction") == nullptr, r.Child("direction"),
            "a sphere light emits in every direction: it has no direction key");
  }
  light.Ambient = r.Triple("ambient", light.Ambient, true);
  light.Diffuse = r.Triple("diffuse", light.Diffuse, true);
  light.Specular = r.Triple("specular", light.Specular, true);
  RequireColor(light.Ambient, r.Child("ambient"));
  RequireColor(light.Diffuse, r.Child("diffuse"));
  RequireColor(light.Specular, r.Child("specular"));
  if (area)
  {
    Require(r.Find("attenuation") == nullptr, r.Child("attenuation"),
            "an area light has the physical inverse-square falloff: no attenuation key");
    if (const json* size = r.Find("size"))
    {
      ParseAreaSize(*size, r.Child("size"), light);
    }
    if (const json* up = r.Find("up"))
    {
      const std::string where = r.Child("up");
      Require(light.Shape == Shape::Rectangle, where,
              "applies to a rectangle only (a disc or a sphere is the same about its axis)");
      light.Up = ObjectReader::AsTriple(*up, where, false);
      Require(Length(light.Up) > 0, where, "must not be the zero vector (leave it out for the renderer's choice)");
      const vtkShadeKitVector& d = light.Direction;
      const vtkShadeKitVector& u = light.Up;
      const vtkShadeKitVector cross{ { d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2],
                                       d[0] * u[1] - d[1] * u[0] } };
      Require(Length(cross) > 1e-12 * Length(d) * Length(u), where, "must not be parallel to the light's direction");
    }
  }
  else if (positional)
  {
    light.Attenuation = r.Triple("attenuation", light.Attenuation, false);
    Require(light.Attenuation[0] >= 0 && light.Attenuation[1] >= 0 && light.Attenuation[2] >= 0 &&
              light.Attenuation[0] + light.Attenuation[1] + light.Attenuation[2] > 0,
            r.Child("attenuation"), "[c0, c1, c2] must be >= 0 and not all 0");
  }
  if (light.Type == Type::Spot)
  {
    light.SpotCutoff = r.Number("spot_cutoff", 45.0);
    Require((light.SpotCutoff >= 0 && light.SpotCutoff <= 90) || light.SpotCutoff == 180, r.Child("spot_cutoff"),
            "must be from 0 to 90 degrees, or 180 (no cone), as in OpenGL");
    light.SpotExponent = r.Number("spot_exponent", light.SpotExponent);
    Require(light.SpotExponent >= 0, r.Child("spot_exponent"), "must be >= 0");
  }
  if (const json* shadows = r.Find("shadows"))
  {
    // true, false, or the map's settings (shadows on).
    auto& shadow = light.Shadow;
    const std::string where = r.Child("shadows");
    Require(light.Type != Type::Headlight, where, "a headlight casts its shadows behind what it lights: none");
    if (shadows->is_boolean())
    {
      shadow.On = shadows->get<bool>();
    }
    else
    {
      ObjectReader s(*shadows, where);
      shadow.On = s.Boolean("on", true);
      if (const json* size = s.Find("map_size"))
      {
        // (The driver's own limit, often 16384, is checked when the scene is rendered.)
        const bool automatic = size->is_string() && size->get<std::string>() == "auto";
        Require(automatic || !size->is_string(), s.Child("map_size"), "expected a whole number or \"auto\"");
        shadow.MapSize = automatic ? 0 : WholeNumber(*size, s.Child("map_size"), 1, 65536);
      }
      shadow.Filter = s.Number("filter", shadow.Filter);
      Require(shadow.Filter >= 0 && shadow.Filter <= 64, s.Child("filter"), "must be from 0 to 64 texels");
      shadow.LightSize = s.Number("light_size", shadow.LightSize);
      if (light.Type == Type::Directional)
      {
        Require(shadow.LightSize >= 0 && shadow.LightSize <= 45, s.Child("light_size"),
                "a directional light's angular diameter must be from 0 to 45 degrees");
      }
      else
      {
        Require(shadow.LightSize >= 0 && shadow.LightSize <= 1e6, s.Child("light_size"),
                "must be from 0 (a point source) to 1e6, in the scene's units");
      }
      s.Finish();
    }
  }
  r.Finish();
  return light;
}

std::string ResolveDataFile(std::string reference, const std::string& path, const std::string& baseDirectory,
                            vtkShadeKitPathPolicy& files);

// "texture": a file name, or an object with the file and how it is applied. "normal_map" the
// same without a mode or colour space (its texels are linear data) and with a strength.
void ParseTexture(const json& value, const std::string& path, const std::string& baseDirectory,
                  vtkShadeKitPathPolicy& files, vtkShadeKitSceneDescription::Texture& texture,
                  double* normalStrength = nullptr)
{
  const auto resolve = [&](const json& file, const std::string& where)
  {
    Require(file.is_string(), where, "expected an image file path, got " + TypeName(file));
    texture.File = ResolveDataFile(file.get<std::string>(), where, baseDirectory, files);
    std::string problem;
    Require(vtkShadeKitInputFile::Check(texture.File, "texture image", vtkShadeKitInputFile::ImageLimit, problem),
            where, problem);
  };
  if (value.is_string())
  {
    resolve(value, path);
    return;
  }
  Require(value.is_object(), path, "expected an image file path or an object, got " + TypeName(value));
  ObjectReader r(value, path);
  const json* file = r.Find("file");
  Require(file != nullptr, r.Child("file"), "missing: a texture needs its image file");
  resolve(*file, r.Child("file"));
  if (normalStrength)
  {
    *normalStrength = r.Number("strength", *normalStrength);
    Require(*normalStrength >= 0 && *normalStrength <= 100, r.Child("strength"), "must be from 0 to 100");
  }
  else
  {
    texture.Mode = r.Choice("mode", texture.Mode);
    texture.Space = r.Choice("colour_space", texture.Space);
  }
  texture.Filter = r.Choice("filter", texture.Filter);
  texture.Wrap = r.Choice("wrap", texture.Wrap);
  texture.Coordinates = r.Choice("coordinates", texture.Coordinates);
  if (const json* scale = r.Find("scale"))
  {
    const std::string where = r.Child("scale");
    const char* expected = "must be [su, sv] (or one number), each in (0, 1e6] repeats";
    Require(scale->is_number() || (scale->is_array() && scale->size() == 2), where, expected);
    for (size_t i = 0; i < 2; ++i)
    {
      const json& s = scale->is_number() ? *scale : (*scale)[i];
      texture.Scale[i] = ObjectReader::AsNumber(s, scale->is_number() ? where : where + "[" + std::to_string(i) + "]");
      Require(texture.Scale[i] > 0 && texture.Scale[i] <= 1e6, where, expected);
    }
  }
  r.Finish();
}

void ParseMaterial(const json& value, const std::string& path, const std::string& baseDirectory,
                   vtkShadeKitPathPolicy& files, vtkShadeKitSceneDescription::Material& material)
{
  ObjectReader r(value, path);
  if (const json* texture = r.Find("texture"))
  {
    ParseTexture(*texture, r.Child("texture"), baseDirectory, files, material.Map);
  }
  if (const json* shell = r.Find("thin_shell"))
  {
    ObjectReader t(*shell, r.Child("thin_shell"));
    material.EdgeOpacity = t.Number("edge_opacity", 1.0);
    Require(material.EdgeOpacity >= 0 && material.EdgeOpacity <= 1, t.Child("edge_opacity"), "must be from 0 to 1");
    material.ShellExponent = t.Number("exponent", material.ShellExponent);
    Require(material.ShellExponent > 0 && material.ShellExponent <= 1000, t.Child("exponent"), "must be in (0, 1000]");
    t.Finish();
  }
  if (const json* normalMap = r.Find("normal_map"))
  {
    material.NormalMap.Space = vtkShadeKitSceneDescription::ColourSpace::Linear;
    ParseTexture(*normalMap, r.Child("normal_map"), baseDirectory, files, material.NormalMap, &material.NormalStrength);
    // One set of texture coordinates per mesh: the normal map's must be the texture's.
    if (!material.Map.File.empty())
    {
      Require(material.NormalMap.Coordinates == material.Map.Coordinates &&
                material.NormalMap.Scale == material.Map.Scale,
              r.Child("normal_map"), "must have the texture's 'coordinates' and 'scale' (a mesh has one set)");
    }
  }
  const std::pair<const char*, vtkShadeKitColor*> colours[] = { { "ambient", &material.Ambient },
                                                                { "diffuse", &material.Diffuse },
                                                                { "specular", &material.Specular },
                                                                { "emission", &material.Emission } };
  for (const auto& [key, colour] : colours)
  {
    *colour = r.Triple(key, *colour, true);
    RequireColor(*colour, r.Child(key));
  }
  material.Shininess = r.Number("shininess", material.Shininess);
  Require(material.Shininess >= 0, r.Child("shininess"), "must be >= 0");
  material.Opacity = r.Number("opacity", material.Opacity);
  Require(material.Opacity >= 0 && material.Opacity <= 1, r.Child("opacity"), "must be from 0 to 1");
  material.VertexColours = r.Boolean("vertex_colours", material.VertexColours);
  material.Fresnel = r.Choice("fresnel", material.Fresnel);
  // `ior` is the renderers' short name for the same number: one of the two may be given.
  const bool shortName = r.Find("ior") != nullptr;
  Require(!(shortName && r.Find("index_of_refraction")), r.Child("ior"),
          "is another name of index_of_refraction: give one of the two");
  const char* iorKey = shortName ? "ior" : "index_of_refraction";
  material.IndexOfRefraction = r.Number(iorKey, material.IndexOfRefraction);
  Require(material.IndexOfRefraction > 0, r.Child(iorKey), "must be > 0");
  material.Roughness = r.Number("roughness", material.Roughness);
  Require(material.Roughness >= 0 && material.Roughness <= 1, r.Child("roughness"), "must be from 0 to 1");
  material.Metallic = r.Number("metallic", material.Metallic);
  Require(material.Metallic >= 0 && material.Metallic <= 1, r.Child("metallic"), "must be from 0 to 1");
  // The CPU renderers' global effects: shares of the light mirrored and refracted (one number or
  // [r, g, b], as colours), which together leave nothing over 1; and Beer's absorption.
  material.Reflectivity = r.Triple("reflectivity", material.Reflectivity, true);
  RequireShare(material.Reflectivity, r.Child("reflectivity"));
  material.Transmission = r.Triple("transmission", material.Transmission, true);
  RequireShare(material.Transmission, r.Child("transmission"));
  for (size_t c = 0; c < 3; ++c)
  {
    Require(material.Reflectivity[c] + material.Transmission[c] <= 1, r.Child("transmission"),
            "reflectivity + transmission must be at most 1 in each channel, but the " + ChannelName(c) + " one is " +
              Decimal(material.Reflectivity[c]) + " + " + Decimal(material.Transmission[c]));
  }
  material.Absorption = r.Triple("absorption", material.Absorption, true);
  Require(material.Absorption[0] >= 0 && material.Absorption[1] >= 0 && material.Absorption[2] >= 0,
          r.Child("absorption"), "each component must be >= 0 (Beer's law coefficient, per world unit)");
  for (auto it = value.begin(); it != value.end(); ++it)
  {
    material.Given.insert(it.key() == "ior" ? std::string("index_of_refraction") : it.key());
  }
  r.Finish();
}

// Each source type: its parameters (one number or a triple), defaults and lower bounds.
struct SourceParameter
{
  const char* Name;
  std::vector<double> Default;
  enum Kind
  {
    Positive,   // a number > 0
    Resolution, // a whole number >= Minimum
    Point,      // any [x, y, z]
    Flag        // true or false, stored as 1 or 0
  } Type;
  double Minimum = 0;
};

const std::map<std::string, std::vector<SourceParameter>>& SourceTypes()
{
  using P = SourceParameter;
  static const std::map<std::string, std::vector<SourceParameter>> types = {
    { "sphere",
      { { "radius", { 0.5 }, P::Positive },
        { "center", { 0, 0, 0 }, P::Point },
        { "theta_resolution", { 24 }, P::Resolution, 3 },
        { "phi_resolution", { 16 }, P::Resolution, 3 } } },
    { "plane",
      { { "width", { 1 }, P::Positive },
        { "height", { 1 }, P::Positive },
        { "x_resolution", { 1 }, P::Resolution, 1 },
        { "y_resolution", { 1 }, P::Resolution, 1 } } },
    { "cube",
      { { "x_length", { 1 }, P::Positive },
        { "y_length", { 1 }, P::Positive },
        { "z_length", { 1 }, P::Positive },
        { "center", { 0, 0, 0 }, P::Point } } },
    { "cylinder",
      { { "radius", { 0.5 }, P::Positive },
        { "height", { 1 }, P::Positive },
        { "resolution", { 24 }, P::Resolution, 3 },
        { "capping", { 1 }, P::Flag },
        { "center", { 0, 0, 0 }, P::Point } } },
    { "torus",
      { { "ring_radius", { 1 }, P::Positive },
        { "cross_section_radius", { 0.25 }, P::Positive },
        { "u_resolution", { 48 }, P::Resolution, 3 },
        { "v_resolution", { 24 }, P::Resolution, 3 } } },
  };
  return types;
}

std::vector<double> ParseSourceParameter(const json& v, const std::string& path, const SourceParameter& p)
{
  switch (p.Type)
  {
    case SourceParameter::Flag:
      Require(v.is_boolean(), path, "expected true or false, got " + TypeName(v));
      return { v.get<bool>() ? 1.0 : 0.0 };
    case SourceParameter::Point:
    {
      const auto t = ObjectReader::AsTriple(v, path, false);
      return { t[0], t[1], t[2] };
    }
    case SourceParameter::Positive:
    {
      const double d = ObjectReader::AsNumber(v, path);
      Require(d > 0, path, "must be > 0");
      return { d };
    }
    case SourceParameter::Resolution:
    {
      const double d = ObjectReader::AsNumber(v, path);
      // 4096 x 4096 already makes a 33-million-triangle sphere: more is a typo, not a scene.
      Require(d == std::floor(d) && d >= p.Minimum && d <= 4096, path,
              "must be a whole number from " + std::to_string(static_cast<int>(p.Minimum)) + " to 4096");
      return { d };
    }
  }
  return p.Default;
}

void ParseSource(const json& value, const std::string& path, vtkShadeKitSceneDescription::Object& object)
{
  ObjectReader r(value, path);
  std::vector<std::string> typeNames;
  for (const auto& entry : SourceTypes())
  {
    typeNames.push_back(entry.first);
  }
  Require(r.Find("type") != nullptr, r.Child("type"), "missing (one of: " + Join(typeNames) + ")");
  object.SourceType = r.Choice("type", "", typeNames);
  for (const auto& parameter : SourceTypes().at(object.SourceType))
  {
    const json* v = r.Find(parameter.Name);
    object.SourceParameters[parameter.Name] =
      v ? ParseSourceParameter(*v, r.Child(parameter.Name), parameter) : parameter.Default;
  }
  r.Finish();
}

void ParseTransform(const json& value, const std::string& path, vtkShadeKitSceneDescription::Transform& transform)
{
  ObjectReader r(value, path);
  transform.Translate = r.Triple("translate", transform.Translate, false);
  if (const json* rotate = r.Find("rotate"))
  {
    const std::string child = r.Child("rotate");
    Require(rotate->is_array() && rotate->size() == 4, child, "expected [angle_degrees, x, y, z]");
    transform.RotateAngle = ObjectReader::AsNumber((*rotate)[0], child + "[0]");
    for (size_t i = 0; i < 3; ++i)
    {
      transform.RotateAxis[i] = ObjectReader::AsNumber((*rotate)[i + 1], child + "[" + std::to_string(i + 1) + "]");
    }
    Require(Length(transform.RotateAxis) > 0, child, "the rotation axis must not be zero");
  }
  transform.Scale = r.Triple("scale", transform.Scale, true);
  Require(transform.Scale[0] != 0 && transform.Scale[1] != 0 && transform.Scale[2] != 0, r.Child("scale"),
          "scale factors must not be 0");
  r.Finish();
}

// The data roots: the folders of the external data directory ("cgal", "meshes").
std::vector<std::string> DataRoots()
{
  std::vector<std::string> names;
  if (DIR* dir = opendir(vtkShadeKitSceneParser::ExternalDataDirectory().c_str()))
  {
    while (dirent* entry = readdir(dir))
    {
      const std::string name = entry->d_name;
      if (name != "." && name != ".." &&
          !vtkShadeKitPathPolicy::Canonical(vtkShadeKitSceneParser::ExternalDataDirectory() + "/" + name).empty())
      {
        names.push_back(name);
      }
    }
    closedir(dir);
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A file a scene names, as an absolute path the policy allows: "@cgal/fandisk.off" is
// <external data>/cgal/fandisk.off, and naming a root lets the scene read under it.
std::string ResolveDataFile(std::string reference, const std::string& path, const std::string& baseDirectory,
                            vtkShadeKitPathPolicy& files)
{
  if (!reference.empty() && reference[0] == '@')
  {
    const size_t slash = reference.find('/');
    const std::string root = reference.substr(1, slash == std::string::npos ? std::string::npos : slash - 1);
    Require(!root.empty() && slash != std::string::npos && root != "." && root != "..", path,
            "'" + reference + "': expected @root/file");
    const std::string folder = vtkShadeKitSceneParser::ExternalDataDirectory() + "/" + root;
    if (vtkShadeKitPathPolicy::Canonical(folder).empty())
    {
      std::string known;
      for (const std::string& name : DataRoots())
      {
        known += (known.empty() ? "@" : ", @") + name;
      }
      throw SceneError{ path,
                        "'" + reference + "': unknown data root @" + root + " (the data roots are " +
                          (known.empty()
                             ? std::string("none: ") + vtkShadeKitSceneParser::ExternalDataDirectory() + " is empty"
                             : known) +
                          ")" };
    }
    files.AddRoot(folder, "@" + root);
    reference = folder + reference.substr(slash);
  }
  std::string file, problem;
  Require(files.Resolve(reference, baseDirectory, file, problem), path, problem);
  return file;
}

// A whole number in [lo, hi] at `path`.
int WholeNumber(const json& v, const std::string& path, int lo, int hi)
{
  const double d = ObjectReader::AsNumber(v, path);
  Require(d == std::floor(d) && d >= lo && d <= hi, path,
          "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(d);
}

// "file" or "phantom": where a volume's or an isosurface's grid comes from.
void ParseGrid(ObjectReader& r, const std::string& baseDirectory, vtkShadeKitPathPolicy& files,
               vtkShadeKitSceneDescription::Grid& grid, bool sliceAllowed)
{
  const json* file = r.Find("file");
  const json* phantom = r.Find("phantom");
  Require((file != nullptr) != (phantom != nullptr), r.Child("file"),
          "needs exactly one of 'file' (a volume file or DICOM folder) or 'phantom'");
  if (file)
  {
    Require(file->is_string(), r.Child("file"), "expected a file path, got " + TypeName(*file));
    grid.File = ResolveDataFile(file->get<std::string>(), r.Child("file"), baseDirectory, files);
    return;
  }
  ObjectReader p(*phantom, r.Child("phantom"));
  if (const json* d = p.Find("dimensions"))
  {
    const std::string child = p.Child("dimensions");
    if (d->is_number())
    {
      const int n = WholeNumber(*d, child, 2, 1024);
      grid.PhantomDimensions = { { n, n, n } };
    }
    else
    {
      Require(d->is_array() && d->size() == 3, child, "expected a number or [nx, ny, nz]");
      for (size_t i = 0; i < 3; ++i)
      {
        grid.PhantomDimensions[i] = WholeNumber((*d)[i], child + "[" + std::to_string(i) + "]", 2, 1024);
      }
    }
    const double voxels = 1.0 * grid.PhantomDimensions[0] * grid.PhantomDimensions[1] * grid.PhantomDimensions[2];
    Require(voxels <= 512.0 * 512 * 512, child, "more than 512^3 voxels");
  }
  grid.PhantomSize = p.Number("size", grid.PhantomSize);
  Require(std::isfinite(grid.PhantomSize) && grid.PhantomSize > 0, p.Child("size"), "must be > 0");
  if (const json* n = p.Find("supersampling"))
  {
    grid.PhantomSupersampling = WholeNumber(*n, p.Child("supersampling"), 1, 8);
  }
  if (const json* z = sliceAllowed ? p.Find("slice") : nullptr)
  {
    // One voxel thick: two layers of voxel centres straddling z (a ray caster's box of one layer
    // would be flat), drawn by a volume's maximum (or any) projection.
    grid.PhantomSlice = true;
    grid.PhantomSliceZ = ObjectReader::AsNumber(*z, p.Child("slice"));
    Require(grid.PhantomSliceZ >= -1 && grid.PhantomSliceZ <= 1, p.Child("slice"),
            "must be from -1 to 1 (the phantom's own units)");
    grid.PhantomDimensions[2] = 2;
  }
  p.Finish();
}

// A transfer function's points: [[scalar, v...], ...] with `width` numbers each, scalars
// strictly increasing, values in [0, 1].
template <size_t Width>
std::vector<std::array<double, Width>> ParsePoints(const json& value, const std::string& path)
{
  Require(value.is_array() && !value.empty(), path,
          "expected a non-empty list of [scalar" + std::string(Width == 2 ? ", opacity" : ", r, g, b") + "] points");
  std::vector<std::array<double, Width>> points;
  for (size_t i = 0; i < value.size(); ++i)
  {
    const std::string child = path + "[" + std::to_string(i) + "]";
    Require(value[i].is_array() && value[i].size() == Width, child, "expected " + std::to_string(Width) + " numbers");
    std::array<double, Width> point{};
    for (size_t c = 0; c < Width; ++c)
    {
      point[c] = ObjectReader::AsNumber(value[i][c], child + "[" + std::to_string(c) + "]");
      Require(c == 0 || (point[c] >= 0 && point[c] <= 1), child + "[" + std::to_string(c) + "]", "must be from 0 to 1");
    }
    if (!points.empty() && !(point[0] > points.back()[0]))
    {
      throw SceneError{
        child, "scalars must increase: " + std::to_string(point[0]) + " follows " + std::to_string(points.back()[0])
      };
    }
    points.push_back(point);
  }
  return points;
}

void ParseVolume(ObjectReader& r, vtkShadeKitSceneDescription::Volume& volume)
{
  volume.Mode = r.Choice("mode", volume.Mode);
  const json* colour = r.Find("colour");
  const json* opacity = r.Find("opacity");
  Require(opacity != nullptr, r.Child("opacity"), "missing: a volume needs its opacity transfer function");
  volume.Opacity = ParsePoints<2>(*opacity, r.Child("opacity"));
  if (colour)
  {
    volume.Colour = ParsePoints<4>(*colour, r.Child("colour"));
  }
  else
  {
    // White by default: the shading and the opacity alone show the data.
    volume.Colour = { { { volume.Opacity.front()[0], 1, 1, 1 } } };
  }
  volume.OpacityUnitDistance = r.Number("opacity_unit_distance", volume.OpacityUnitDistance);
  Require(std::isfinite(volume.OpacityUnitDistance) && volume.OpacityUnitDistance > 0, r.Child("opacity_unit_distance"),
          "must be > 0");
  volume.SampleDistance = r.Number("sample_distance", volume.SampleDistance);
  Require(std::isfinite(volume.SampleDistance) && volume.SampleDistance >= 0, r.Child("sample_distance"),
          "must be >= 0 (0: half the smallest voxel spacing)");
  volume.Interpolation = r.Choice("interpolation", volume.Interpolation);
  volume.Shade = r.Boolean("shade", volume.Shade);
  const json* iso = r.Find("iso_value");
  Require((iso != nullptr) == (volume.Mode == vtkShadeKitSceneDescription::VolumeMode::Isosurface),
          r.Child("iso_value"), "is given exactly when the mode is 'isosurface'");
  if (iso)
  {
    volume.IsoValue = ObjectReader::AsNumber(*iso, r.Child("iso_value"));
  }
  volume.Jitter = r.Boolean("jitter", volume.Jitter);
  volume.PreIntegrated = r.Boolean("pre_integrated", volume.PreIntegrated);
  volume.Shadows = r.Boolean("shadows", volume.Shadows);
  if (const json* scattering = r.Find("scattering"))
  {
    ObjectReader s(*scattering, r.Child("scattering"));
    volume.ScatteringBlend = s.Number("blend", 0.5);
    Require(volume.ScatteringBlend >= 0 && volume.ScatteringBlend <= 1, s.Child("blend"), "must be from 0 to 1");
    volume.Anisotropy = s.Number("anisotropy", volume.Anisotropy);
    Require(volume.Anisotropy > -1 && volume.Anisotropy < 1, s.Child("anisotropy"), "must be in (-1, 1)");
    s.Finish();
  }
}

void ParseIsosurface(ObjectReader& r, vtkShadeKitSceneDescription::Isosurface& extraction)
{
  const json* iso = r.Find("iso_value");
  const json* labels = r.Find("labels");
  Require((iso != nullptr) != (labels != nullptr), r.Child("iso_value"),
          "needs exactly one of 'iso_value' or 'labels' (a label map's labels, or \"all\")");
  if (iso)
  {
    extraction.IsoValue = ObjectReader::AsNumber(*iso, r.Child("iso_value"));
  }
  else
  {
    extraction.ByLabel = true;
    const std::string child = r.Child("labels");
    if (!(labels->is_string() && labels->get<std::string>() == "all"))
    {
      Require(labels->is_array() && !labels->empty(), child, "expected \"all\" or a non-empty list of labels");
      for (size_t i = 0; i < labels->size(); ++i)
      {
        extraction.Labels.push_back(WholeNumber((*labels)[i], child + "[" + std::to_string(i) + "]", 1, 65535));
      }
    }
  }
  extraction.Method = r.Choice("method", extraction.Method);
  if (const json* smoothing = r.Find("smoothing"))
  {
    extraction.SmoothingIterations = WholeNumber(*smoothing, r.Child("smoothing"), 0, 1000);
  }
  extraction.Normals = r.Choice("normals", extraction.Normals);
}

vtkShadeKitSceneDescription::Object ParseObject(const json& value, const std::string& path,
                                                const std::string& baseDirectory, vtkShadeKitPathPolicy& files)
{
  ObjectReader r(value, path);
  vtkShadeKitSceneDescription::Object object;
  if (const json* name = r.Find("name"))
  {
    Require(name->is_string(), r.Child("name"), "expected a string, got " + TypeName(*name));
    object.Name = name->get<std::string>();
  }
  const json* mesh = r.Find("mesh");
  const json* source = r.Find("source");
  const json* volume = r.Find("volume");
  const json* isosurface = r.Find("isosurface");
  Require((mesh != nullptr) + (source != nullptr) + (volume != nullptr) + (isosurface != nullptr) == 1, path,
          "needs exactly one of 'mesh', 'source', 'volume' or 'isosurface'");
  if (mesh)
  {
    Require(mesh->is_string(), r.Child("mesh"), "expected a file path, got " + TypeName(*mesh));
    const std::string file = ResolveDataFile(mesh->get<std::string>(), r.Child("mesh"), baseDirectory, files);
    std::string problem;
    Require(vtkShadeKitMeshFileReader::CheckReadable(file, problem), r.Child("mesh"), problem);
    object.Mesh = file;
    if (object.Name.empty())
    {
      object.Name = file.substr(file.find_last_of('/') + 1);
    }
  }
  else if (source)
  {
    ParseSource(*source, r.Child("source"), object);
    if (object.Name.empty())
    {
      object.Name = object.SourceType;
    }
  }
  else
  {
    const bool isVolume = volume != nullptr;
    const std::string key = isVolume ? "volume" : "isosurface";
    object.Kind =
      isVolume ? vtkShadeKitSceneDescription::ObjectKind::Volume : vtkShadeKitSceneDescription::ObjectKind::Isosurface;
    ObjectReader g(isVolume ? *volume : *isosurface, r.Child(key));
    ParseGrid(g, baseDirectory, files, object.Data, isVolume); // (a slice has no isosurface)
    if (isVolume)
    {
      ParseVolume(g, object.VolumeStyle);
    }
    else
    {
      ParseIsosurface(g, object.Extraction);
    }
    g.Finish();
    if (object.Name.empty())
    {
      object.Name =
        object.Data.File.empty() ? "phantom" : object.Data.File.substr(object.Data.File.find_last_of('/') + 1);
    }
  }
  if (object.Kind == vtkShadeKitSceneDescription::ObjectKind::Volume)
  {
    // A ray-cast volume has no polygons: the surface keys would be silently ignored.
    for (const char* key : { "shading", "error_budget", "flat_rule", "normals", "interpolation", "representation",
                             "line_width", "point_size", "edge_colour", "culling" })
    {
      Require(!value.contains(key), r.Child(key), "does not apply to a volume (it has no surface)");
    }
  }
  if (const json* material = r.Find("material"))
  {
    if (object.Kind == vtkShadeKitSceneDescription::ObjectKind::Volume)
    {
      for (const char* key :
           { "texture", "normal_map", "thin_shell", "vertex_colours", "reflectivity", "transmission", "absorption" })
      {
        Require(!material->is_object() || !material->contains(key), r.Child("material") + "." + key,
                "does not apply to a volume (it has no surface)");
      }
    }
    ParseMaterial(*material, r.Child("material"), baseDirectory, files, object.Surface);
  }
  object.Shading = r.Choice("shading", object.Shading);
  object.ErrorBudget = r.Number("error_budget", object.ErrorBudget);
  Require(object.ErrorBudget > 0 && object.ErrorBudget <= 1, r.Child("error_budget"), "must be in (0, 1]");
  object.Reflection = r.Choice("reflection", object.Reflection);
  object.FlatRule = r.Choice("flat_rule", object.FlatRule);
  if (const json* normals = r.Find("normals"))
  {
    ObjectReader n(*normals, r.Child("normals"));
    auto& normal = object.Normal;
    normal.Given = true;
    normal.Method = n.Choice("method", normal.Method);
    normal.Weighting = n.Choice("weighting", normal.Weighting);
    normal.FeatureAngle = n.Number("feature_angle", normal.FeatureAngle);
    Require(n.Find("feature_angle") == nullptr || (normal.FeatureAngle >= 0 && normal.FeatureAngle <= 180),
            n.Child("feature_angle"), "must be from 0 to 180 degrees");
    n.Finish();
  }
  object.Interpolation = r.Choice("interpolation", object.Interpolation);
  object.HiddenFaces = r.Choice("culling", object.HiddenFaces);
  object.Drawn = r.Choice("representation", object.Drawn);
  object.LineWidth = r.Number("line_width", object.LineWidth);
  Require(object.LineWidth > 0 && object.LineWidth <= 100, r.Child("line_width"), "must be in (0, 100] pixels");
  object.PointSize = r.Number("point_size", object.PointSize);
  Require(object.PointSize > 0 && object.PointSize <= 100, r.Child("point_size"), "must be in (0, 100] pixels");
  object.EdgeColour = r.Triple("edge_colour", object.EdgeColour, true);
  RequireColor(object.EdgeColour, r.Child("edge_colour"));
  if (const json* transform = r.Find("transform"))
  {
    ParseTransform(*transform, r.Child("transform"), object.Placement);
  }
  r.Finish();
  return object;
}

// "seed": a whole number from 0 to 2^53 (every such number is exact in a double); an integer in
// the file is read as one, so that 2^53 + 1 is not rounded into range.
unsigned long long Seed(const json& v, const std::string& path)
{
  const double d = ObjectReader::AsNumber(v, path);
  const char* expected = "must be a whole number from 0 to 2^53 (9007199254740992)";
  constexpr unsigned long long most = 1ULL << 53;
  if (v.is_number_unsigned())
  {
    const auto n = v.get<std::uint64_t>();
    Require(n <= most, path, expected);
    return n;
  }
  Require(d == std::floor(d) && d >= 0 && d <= static_cast<double>(most), path, expected);
  return static_cast<unsigned long long>(d);
}

// "radiosity": the radiosity renderer's solver.
void ParseRadiosity(const json& value, vtkShadeKitSceneDescription::Radiosity& solver)
{
  ObjectReader r(value, "radiosity");
  solver.FormFactors = r.Choice("form_factors", solver.FormFactors);
  if (const json* n = r.Find("hemicube_resolution"))
  {
    solver.HemicubeResolution = WholeNumber(*n, r.Child("hemicube_resolution"), 4, 2048);
    Require(solver.HemicubeResolution % 2 == 0, r.Child("hemicube_resolution"),
            "must be even (each side face is half of the top face): " + std::to_string(solver.HemicubeResolution) +
              " is odd");
  }
  if (const json* n = r.Find("rays"))
  {
    solver.Rays = WholeNumber(*n, r.Child("rays"), 1, 65536);
  }
  solver.PatchSize = r.Number("patch_size", solver.PatchSize);
  Require(solver.PatchSize >= 0, r.Child("patch_size"),
          "must be > 0 (an initial patch's longest edge, in world units), or 0 for automatic");
  solver.Subdivision = r.Number("subdivision", solver.Subdivision);
  Require(solver.Subdivision >= 0 && solver.Subdivision <= 1, r.Child("subdivision"),
          "must be from 0 (no adaptive subdivision) to 1");
  solver.Convergence = r.Number("convergence", solver.Convergence);
  Require(solver.Convergence > 0 && solver.Convergence < 1, r.Child("convergence"), "must be in (0, 1)");
  if (const json* n = r.Find("max_iterations"))
  {
    solver.MaxIterations = WholeNumber(*n, r.Child("max_iterations"), 1, 10000000);
  }
  r.Finish();
}

void ParseScene(const json& root, const std::string& baseDirectory, vtkShadeKitSceneDescription& scene)
{
  scene.Files.AddRoot(baseDirectory, "the scene's folder");
  ObjectReader r(root, "");
  if (const json* v = r.Find("$schema"))
  {
    Require(v->is_string(), "$schema", "expected a string");
  }
  if (const json* v = r.Find("image"))
  {
    ParseImage(*v, scene.Output);
  }
  if (const json* v = r.Find("camera"))
  {
    ParseCamera(*v, scene.View);
  }
  if (const json* v = r.Find("lighting"))
  {
    ParseLighting(*v, scene.Model);
  }
  if (const json* v = r.Find("lights"))
  {
    Require(v->is_array(), "lights", "expected a list of lights, got " + TypeName(*v));
    scene.LightsGiven = true;
    for (size_t i = 0; i < v->size(); ++i)
    {
      scene.Lights.push_back(ParseLight((*v)[i], "lights[" + std::to_string(i) + "]"));
    }
  }
  scene.HiddenLineRemoval = r.Boolean("hidden_line_removal", scene.HiddenLineRemoval);
  if (const json* transparency = r.Find("transparency"))
  {
    ObjectReader t(*transparency, "transparency");
    auto& translucency = scene.Translucency;
    translucency.Method = t.Choice("method", translucency.Method);
    if (const json* peels = t.Find("peels"))
    {
      Require(translucency.Method == vtkShadeKitSceneDescription::TransparencyMethod::Peeling, t.Child("peels"),
              "applies to the 'peeling' method only");
      translucency.Peels = WholeNumber(*peels, t.Child("peels"), 0, 1000);
    }
    if (const json* budget = t.Find("error_budget"))
    {
      Require(translucency.Method == vtkShadeKitSceneDescription::TransparencyMethod::Auto, t.Child("error_budget"),
              "applies to the 'auto' method only");
      translucency.ErrorBudget = ObjectReader::AsNumber(*budget, t.Child("error_budget"));
      Require(translucency.ErrorBudget > 0 && translucency.ErrorBudget <= 1, t.Child("error_budget"),
              "must be in (0, 1]");
    }
    t.Finish();
  }
  // Who renders it, and the CPU renderers' settings.
  auto& global = scene.Global;
  global.Method = r.Choice("renderer", global.Method);
  if (const json* samples = r.Find("samples_per_pixel"))
  {
    global.SamplesPerPixel = WholeNumber(*samples, "samples_per_pixel", 1, 65536);
  }
  if (const json* depth = r.Find("max_depth"))
  {
    global.MaxDepth = WholeNumber(*depth, "max_depth", 1, 64);
  }
  if (const json* seed = r.Find("seed"))
  {
    global.Seed = Seed(*seed, "seed");
  }
  if (const json* budget = r.Find("error_budget"))
  {
    Require(global.Method == vtkShadeKitSceneDescription::Renderer::Auto, "error_budget",
            "applies to the 'auto' renderer only");
    global.ErrorBudget = ObjectReader::AsNumber(*budget, "error_budget");
    Require(global.ErrorBudget > 0 && global.ErrorBudget <= 1, "error_budget", "must be in (0, 1]");
  }
  if (const json* radiosity = r.Find("radiosity"))
  {
    ParseRadiosity(*radiosity, scene.RadiositySolver);
  }
  const json* objects = r.Find("objects");
  Require(objects != nullptr, "objects", "missing (a scene needs at least one object)");
  Require(objects->is_array(), "objects", "expected a list of objects, got " + TypeName(*objects));
  Require(!objects->empty(), "objects", "is empty (a scene needs at least one object)");
  for (size_t i = 0; i < objects->size(); ++i)
  {
    scene.Objects.push_back(
      ParseObject((*objects)[i], "objects[" + std::to_string(i) + "]", baseDirectory, scene.Files));
  }
  r.Finish();
}

std::string LineAndColumn(const std::string& text, size_t byte)
{
  // nlohmann reports the 1-based offset of the last byte it read.
  size_t line = 1, column = 1;
  for (size_t i = 0; i + 1 < byte && i < text.size(); ++i)
  {
    if (text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
    {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

} // namespace

//------------------------------------------------------------------------------
bool vtkShadeKitSceneParser::ParseFile(const std::string& fileName, vtkShadeKitSceneDescription& scene,
                                       std::string& error, bool allowAnyPath)
{
  std::string text;
  if (!vtkShadeKitInputFile::Read(fileName, "scene file", vtkShadeKitInputFile::SceneLimit, text, error))
  {
    return false;
  }
  return ParseText(text, fileName, vtkShadeKitPathPolicy::FolderOf(fileName), scene, error, allowAnyPath);
}

//------------------------------------------------------------------------------
std::string vtkShadeKitSceneParser::CheckImageSize(long long width, long long height)
{
  if (width < 1 || height < 1 || width > MaximumImageSide || height > MaximumImageSide)
  {
    return std::to_string(width) + "x" + std::to_string(height) + ": each side must be from 1 to " +
      std::to_string(MaximumImageSide);
  }
  if (width * height > MaximumImagePixels)
  {
    return std::to_string(width) + "x" + std::to_string(height) + " is " + std::to_string(width * height) +
      " pixels, more than the " + std::to_string(MaximumImagePixels) + " (8192x8192) ShadeKit renders in one image";
  }
  return std::string();
}

//------------------------------------------------------------------------------
std::string vtkShadeKitSceneParser::ExternalDataDirectory()
{
  const char* given = std::getenv("SHADEKIT_EXTERNAL_DATA");
  return given && *given ? given : SHADEKIT_EXTERNAL_DATA_DIR;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneParser::ParseText(const std::string& text, const std::string& fileName,
                                       const std::string& baseDirectory, vtkShadeKitSceneDescription& scene,
                                       std::string& error, bool allowAnyPath)
{
  json root;
  try
  {
    root = json::parse(text);
  }
  catch (const json::parse_error& e)
  {
    std::string what = e.what();
    const size_t detail = what.find("syntax error");
    error = fileName + ":" + LineAndColumn(text, e.byte) +
      ": invalid JSON: " + (detail == std::string::npos ? what : what.substr(detail));
    return false;
  }
  catch (const json::exception& e)
  {
    // A number too large for a double (1e400): nlohmann reports no position for it.
    std::string what = e.what();
    const size_t detail = what.find("] ");
    error = fileName + ": invalid JSON: " + (detail == std::string::npos ? what : what.substr(detail + 2)) +
      " (not a finite double)";
    return false;
  }
  vtkShadeKitSceneDescription parsed;
  parsed.FileName = fileName;
  parsed.Files.SetAllowAnyPath(allowAnyPath);
  try
  {
    ParseScene(root, baseDirectory, parsed);
  }
  catch (const SceneError& e)
  {
    error = fileName + ": " + e.Path + ": " + e.Problem;
    return false;
  }
  scene = parsed;
  return true;
}

//------------------------------------------------------------------------------
bool vtkShadeKitSceneParser::DescribeMesh(const std::string& meshFile, vtkShadeKitSceneDescription& scene,
                                          std::string& error, bool allowAnyPath)
{
  std::string problem;
  if (!vtkShadeKitMeshFileReader::CheckReadable(meshFile, problem))
  {
    error = problem;
    return false;
  }
  vtkShadeKitSceneDescription parsed;
  parsed.FileName = meshFile;
  // The mesh itself is the user's choice; the files it names must lie beside it.
  parsed.Files.AddRoot(vtkShadeKitPathPolicy::FolderOf(meshFile), "the mesh's folder");
  parsed.Files.SetAllowAnyPath(allowAnyPath);
  vtkShadeKitSceneDescription::Object object;
  object.Mesh = meshFile;
  object.Name = meshFile.substr(meshFile.find_last_of('/') + 1);
  // A mesh shown alone gets a visible highlight; the scene format's default (OpenGL's) has none.
  object.Surface.Specular = { { 0.3, 0.3, 0.3 } };
  object.Surface.Shininess = 32;
  object.Surface.Given = { "specular", "shininess" };
  parsed.Objects.push_back(object);
  scene = parsed;
  return true;
}
