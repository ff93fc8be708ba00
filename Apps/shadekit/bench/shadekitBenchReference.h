// shadekit bench: the reference, the exact image of a scene that every method's error is
// measured against.
#ifndef shadekitBenchReference_h
#define shadekitBenchReference_h

#include "shadekitBenchScene.h"

#include "vtkShadeKitGLSLMath.h"

#include <vector>

namespace shadekit::bench
{
struct ReferencePixel
{
  enum class Coverage
  {
    Background, // the exact surface does not cover the pixel
    Surface,    // it does: Colour is the exact colour there
    Edge        // on an edge of the reference mesh (no single triangle): left out of the errors
  };
  Coverage What = Coverage::Background;
  vtkShadeKitGLSL::vec3 Colour{ 0.0 };
};

// The lighting core evaluated at each pixel's point of the exact surface (the analytic sphere or
// torus, or a real mesh's finest tessellation with its normals interpolated), row by row from the
// bottom, spec.Size x spec.Size.
std::vector<ReferencePixel> Reference(const SceneSpec& spec);
} // namespace shadekit::bench

#endif
