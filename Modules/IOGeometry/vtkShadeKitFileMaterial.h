/**
 * @file vtkShadeKitFileMaterial.h
 * @brief The material a mesh file carries (an OBJ's .mtl: the first material its faces use).
 */
#ifndef vtkShadeKitFileMaterial_h
#define vtkShadeKitFileMaterial_h

#include <array>  // for colours
#include <string> // for the name

struct vtkShadeKitFileMaterial
{
  bool Present = false;
  bool HasAmbient = false, HasDiffuse = false, HasSpecular = false, HasEmission = false;
  bool HasShininess = false, HasOpacity = false;
  std::array<double, 3> Ambient{}, Diffuse{}, Specular{}, Emission{};
  double Shininess = 0, Opacity = 1;
  std::string Name;
};

#endif
