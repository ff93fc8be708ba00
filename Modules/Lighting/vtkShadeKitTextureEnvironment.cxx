#include "vtkShadeKitTextureEnvironment.h"

#include <cstring>
#include <iterator>

//------------------------------------------------------------------------------
vtkShadeKitTextureEnvironment::Colour vtkShadeKitTextureEnvironment::Apply(Mode mode, const Colour& primary,
                                                                           const Texel& texel, const vec3& secondary)
{
  Colour out = primary;
  switch (mode)
  {
    case Mode::Modulate:
      out.RGB = primary.RGB * texel.Colour;
      out.Alpha = texel.HasAlpha ? primary.Alpha * texel.Alpha : primary.Alpha;
      break;
    case Mode::Replace:
      out.RGB = texel.Colour;
      out.Alpha = texel.HasAlpha ? texel.Alpha : primary.Alpha;
      break;
    case Mode::Decal:
    {
      const double a = texel.HasAlpha ? texel.Alpha : 1.0;
      out.RGB = primary.RGB * (1.0 - a) + texel.Colour * a;
      break;
    }
  }
  out.RGB = out.RGB + secondary;
  return out;
}

//------------------------------------------------------------------------------
bool vtkShadeKitTextureEnvironment::ModeFromName(const char* name, Mode& mode)
{
  for (size_t i = 0; name && i < std::size(ModeNames); ++i)
  {
    if (std::strcmp(name, ModeNames[i]) == 0)
    {
      mode = static_cast<Mode>(i);
      return true;
    }
  }
  return false;
}
