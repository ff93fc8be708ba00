/**
 * @class vtkMeshFileReader
 * @brief Reads any mesh file ShadeKit knows, chosen by extension, into checked vtkPolyData.
 *
 * .vtp, .vtk (legacy; non-polygonal data sets are reduced to their surface), .stl, .ply,
 * .obj (with the material its .mtl gives: Ka Kd Ks Ns Ke d), .off, .gltf and .glb (all meshes
 * of the file, merged). Normals in the file are kept. Errors name the file and the problem:
 * missing or unreadable file, unknown extension, a reader's own error, no faces, NaN or Inf
 * coordinates. Nothing is returned on error.
 */
#ifndef vtkMeshFileReader_h
#define vtkMeshFileReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for the output

#include <array>  // for colours
#include <string> // for names

class vtkPolyData;

class SHADEKITIOGEOMETRY_EXPORT vtkMeshFileReader : public vtkObject
{
public:
  static vtkMeshFileReader* New();
  vtkTypeMacro(vtkMeshFileReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The material a mesh file carries (OBJ's .mtl, first material used). */
  struct FileMaterial
  {
    bool Present = false;
    bool HasAmbient = false, HasDiffuse = false, HasSpecular = false, HasEmission = false;
    bool HasShininess = false, HasOpacity = false;
    std::array<double, 3> Ambient{}, Diffuse{}, Specular{}, Emission{};
    double Shininess = 0, Opacity = 1;
    std::string Name;
  };

  void SetFileName(const std::string& fileName) { this->FileName = fileName; }
  const std::string& GetFileName() const { return this->FileName; }

  /** Read the file. False on any error (see GetErrorMessage()). */
  bool Read();

  vtkPolyData* GetOutput();
  const FileMaterial& GetMaterial() const { return this->Material; }
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /** True when the extension is one this reader handles (case-insensitive). */
  static bool IsMeshFileName(const std::string& fileName);
  /** Checks that the file exists, is a readable regular file with a known extension. */
  static bool CheckReadable(const std::string& fileName, std::string& problem);

protected:
  vtkMeshFileReader() = default;
  ~vtkMeshFileReader() override = default;

private:
  vtkMeshFileReader(const vtkMeshFileReader&) = delete;
  void operator=(const vtkMeshFileReader&) = delete;

  bool ReadMaterialLibrary();

  std::string FileName;
  vtkSmartPointer<vtkPolyData> Output;
  FileMaterial Material;
  std::string ErrorMessage;
};

#endif
