/**
 * @file vtkShadeKitLightingModel.h
 * @brief What applies to every light and surface: OpenGL's light model and ShadeKit's choices.
 */
#ifndef vtkShadeKitLightingModel_h
#define vtkShadeKitLightingModel_h

#include "vtkShadeKitGLSLMath.h"

struct vtkShadeKitLightingModel
{
  enum class Attenuation
  {
    OpenGL, // attenuation and spot factor scale the light's ambient term too (OpenGL 2.1 eq. 2.4)
    Lecture // they scale only diffuse and specular: C = Amb + E + sum(A_i + att_i (D_i + S_i))
  };
  using vec3 = vtkShadeKitGLSL::vec3;

  vec3 GlobalAmbient{ 0.2, 0.2, 0.2 }; // GL_LIGHT_MODEL_AMBIENT
  bool LocalViewer = false;            // GL_LIGHT_MODEL_LOCAL_VIEWER
  bool TwoSided = false;               // GL_LIGHT_MODEL_TWO_SIDE: back faces lit with -N
  Attenuation AttenuationConvention = Attenuation::OpenGL;
};

#endif
