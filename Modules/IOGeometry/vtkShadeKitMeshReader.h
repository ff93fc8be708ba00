/**
 * @class vtkShadeKitMeshReader
 * @brief Base of ShadeKit's own mesh readers: bytes in, a checked vtkPolyData out, or a message.
 *
 * Each format reader (STL, PLY, OBJ, OFF, glTF) implements Parse() over the file's bytes, which
 * this class reads through vtkShadeKitInputFile (a regular file within the mesh size limit) or
 * takes from memory (SetInputBuffer(), for tests and fuzzing). A reader validates as it goes:
 * declared counts against the bytes that follow, every index against the point count, every
 * coordinate finite and within a float's range; it allocates only what the file can fill. On
 * failure the output is empty and GetErrorMessage() says "file:line: what is wrong".
 *
 * Files the mesh itself names (an OBJ's material library, glTF buffers) are resolved against the
 * mesh's folder and read only where the path policy allows.
 */
#ifndef vtkShadeKitMeshReader_h
#define vtkShadeKitMeshReader_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"
#include "vtkShadeKitFileMaterial.h" // for the material
#include "vtkShadeKitPathPolicy.h"   // for the policy

#include <cstdint> // for uint64_t
#include <string>  // for names

class vtkDataArray;
class vtkShadeKitPolygonBuilder;

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitMeshReader : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkShadeKitMeshReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The file to read (and, with an input buffer, the name its messages use). */
  void SetFileName(const std::string& fileName);
  const std::string& GetFileName() const { return this->FileName; }

  /**
   * Parse these bytes instead of reading the file. They are not copied: they must stay alive
   * until Update() returns. (nullptr: read FileName.)
   */
  void SetInputBuffer(const char* data, size_t size);

  /**
   * Where files the mesh names may be read from. Without a policy, only from the mesh's own
   * folder.
   */
  void SetPathPolicy(const vtkShadeKitPathPolicy& policy);

  /** Empty after a successful read; else "file[:line]: problem". */
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * The material the file carries, of the last read (Present is false when it has none): an
   * OBJ's .mtl, a glTF's base colour texture.
   */
  const vtkShadeKitFileMaterial& GetMaterial() const { return this->Material; }

protected:
  vtkShadeKitMeshReader();
  ~vtkShadeKitMeshReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Reads the format from `data` into `output`; false after Fail() or FailAt(). */
  virtual bool Parse(const char* data, size_t size, vtkPolyData* output) = 0;

  /** Records "file: problem" (or "file:line: problem") and returns false. */
  bool Fail(const std::string& problem);
  bool FailAt(size_t line, const std::string& problem);

  /**
   * Reads a file the mesh names (`reference` as written in it), resolved against the mesh's
   * folder and allowed by the policy. False after Fail() with the reason.
   */
  bool ReadNamedFile(const std::string& reference, const char* what, std::uint64_t limit, std::string& path,
                     std::string& contents);
  bool ResolveNamedFile(const std::string& reference, std::string& path, std::string& problem) const;

  /**
   * What every reader ends with: `output` gets the points, the faces (and strips, when given
   * and not empty), and the normals and texture coordinates given (nullptr: none).
   */
  static void Assemble(vtkPolyData* output, vtkDataArray* coordinates, vtkShadeKitPolygonBuilder& faces,
                       vtkShadeKitPolygonBuilder* strips, vtkDataArray* normals, vtkDataArray* textures);

  /** True when |value| fits a float: coordinates end up as floats on the GPU. */
  static bool FitsFloat(double value);

  std::string FileName;
  std::string ErrorMessage;
  vtkShadeKitFileMaterial Material;

private:
  vtkShadeKitMeshReader(const vtkShadeKitMeshReader&) = delete;
  void operator=(const vtkShadeKitMeshReader&) = delete;

  const char* Buffer = nullptr;
  size_t BufferSize = 0;
  bool HasPolicy = false;
  vtkShadeKitPathPolicy Policy;
};

#endif
