/**
 * @class vtkShadeKitMeshFileReader
 * @brief ShadeKit's one entry point for mesh files: any format, chosen by extension, validated.
 *
 * Every format is read by ShadeKit's own reader, which checks every count, index and number as it
 * goes: .stl (vtkShadeKitSTLReader), .ply (vtkShadeKitPLYReader), .obj with the material its
 * .mtl gives, Ka Kd Ks Ke Ns d (vtkShadeKitOBJReader), .off (vtkShadeKitOFFReader), .gltf and
 * .glb (vtkShadeKitGLTFReader), legacy .vtk (vtkShadeKitLegacyVTKReader) and .vtp
 * (vtkShadeKitVTPReader): VTK's own readers crash, leak or trust sizes on hostile files. Whatever
 * the format, the result is then validated as a whole before
 * anything downstream sees it (Validate()): every cell's ids within the points, finite
 * coordinates within a float's range, attribute arrays as long as what they describe, finite
 * normals, faces with at least three corners. Normals in the file are kept.
 *
 * The file must be a regular file within vtkShadeKitInputFile::MeshLimit. Errors name the file,
 * and where the reader can, the line, element and value. Nothing is returned on error.
 */
#ifndef vtkShadeKitMeshFileReader_h
#define vtkShadeKitMeshFileReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkShadeKitFileMaterial.h" // for the material
#include "vtkShadeKitPathPolicy.h"   // for the policy
#include "vtkSmartPointer.h"         // for the output

#include <string> // for names

class vtkPolyData;

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitMeshFileReader : public vtkObject
{
public:
  static vtkShadeKitMeshFileReader* New();
  vtkTypeMacro(vtkShadeKitMeshFileReader, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using FileMaterial = vtkShadeKitFileMaterial;

  void SetFileName(const std::string& fileName) { this->FileName = fileName; }
  const std::string& GetFileName() const { return this->FileName; }

  /** Where files the mesh names (an OBJ's .mtl, glTF buffers) may be read from. */
  void SetPathPolicy(const vtkShadeKitPathPolicy& policy);

  /** Read the file. False on any error (see GetErrorMessage()). */
  bool Read();

  /**
   * Parse `data` as the format FileName's extension names, without touching the file itself
   * (FileName names it in messages; files it refers to are still read). For tests and fuzzing.
   */
  bool ReadBuffer(const char* data, size_t size);

  vtkPolyData* GetOutput();
  const FileMaterial& GetMaterial() const { return this->Material; }
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /** True when the extension is one this reader handles (case-insensitive). */
  static bool IsMeshFileName(const std::string& fileName);
  /** Checks that the file exists, is a readable regular file with a known extension. */
  static bool CheckReadable(const std::string& fileName, std::string& problem);

  /**
   * The checks every mesh passes before ShadeKit uses it. False with `problem` (without the
   * file name) naming the first cell, point or array that is wrong.
   */
  static bool Validate(vtkPolyData* mesh, std::string& problem);

protected:
  vtkShadeKitMeshFileReader() = default;
  ~vtkShadeKitMeshFileReader() override = default;

private:
  vtkShadeKitMeshFileReader(const vtkShadeKitMeshFileReader&) = delete;
  void operator=(const vtkShadeKitMeshFileReader&) = delete;

  bool Parse(const char* data, size_t size);

  std::string FileName;
  bool HasPolicy = false;
  vtkShadeKitPathPolicy Policy;
  vtkSmartPointer<vtkPolyData> Output;
  FileMaterial Material;
  std::string ErrorMessage;
};

#endif
