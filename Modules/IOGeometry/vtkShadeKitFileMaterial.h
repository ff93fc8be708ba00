/**
 * @file vtkShadeKitFileMaterial.h
 * @brief The material a mesh file carries (an OBJ's .mtl: the first material its faces use; a
 * glTF's first primitive's base colour texture).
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
  // The diffuse texture (an MTL's map_Kd, a glTF's baseColorTexture): its resolved path, within
  // the folders the reader may read, checked to be a readable file; empty: none.
  std::string DiffuseMap;
};

#endif
