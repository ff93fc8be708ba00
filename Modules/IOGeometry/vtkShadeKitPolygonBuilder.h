/**
 * @class vtkShadeKitPolygonBuilder
 * @brief Gathers a mesh's faces straight into the arrays vtkCellArray keeps, with no copy.
 *
 * A mesh reader adds faces one at a time; the builder stores their offsets and connectivity in
 * growing malloc() buffers (realloc() moves large blocks without copying them) and hands them to
 * VTK arrays at the end. Ids are stored in 32 bits whenever the mesh can have fewer than 2^31
 * points (and widened if its corners pass 2^31), which halves the memory of large meshes
 * against VTK's default 64-bit ids.
 */
#ifndef vtkShadeKitPolygonBuilder_h
#define vtkShadeKitPolygonBuilder_h

#include "ShadeKitIOGeometryModule.h" // for the export macro
#include "vtkSmartPointer.h"          // for the result
#include "vtkType.h"                  // for vtkIdType

#include <cstddef> // for size_t
#include <cstdint> // for int32_t

class vtkCellArray;

class SHADEKITIOGEOMETRY_EXPORT vtkShadeKitPolygonBuilder
{
public:
  /** `maximumPoints`: an upper bound on the point count (it decides the id width). */
  explicit vtkShadeKitPolygonBuilder(std::uint64_t maximumPoints);
  ~vtkShadeKitPolygonBuilder();
  vtkShadeKitPolygonBuilder(const vtkShadeKitPolygonBuilder&) = delete;
  vtkShadeKitPolygonBuilder& operator=(const vtkShadeKitPolygonBuilder&) = delete;

  /** Room for this many faces and corners (a hint; never more than the file can hold). */
  void Reserve(size_t faces, size_t corners);

  /** Adds one face; the ids must already be checked against the point count. */
  void Add(const vtkIdType* ids, size_t count);
  /** Adds one corner to the face being built; EndFace() closes it. */
  void AddCorner(vtkIdType id);
  void EndFace();
  /** Forgets the corners added since the last EndFace(). */
  void DropOpenFace();

  size_t GetNumberOfFaces() const { return this->Faces; }
  size_t GetNumberOfCorners() const { return this->Corners; }
  bool IsNarrow() const { return this->Narrow; }

  /** The faces as a vtkCellArray (the builder is empty afterwards). */
  vtkSmartPointer<vtkCellArray> Finish();

private:
  bool Grow(void*& buffer, size_t& capacity, size_t needed, size_t elementSize);
  void Widen();

  bool Narrow;
  void* Offsets = nullptr;
  void* Connectivity = nullptr;
  size_t OffsetCapacity = 0, ConnectivityCapacity = 0;
  size_t Faces = 0, Corners = 0;
};

#endif
