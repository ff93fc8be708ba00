#include "vtkShadeKitPolygonBuilder.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"

#include <algorithm>
#include <cstdlib>
#include <new>
#include <tuple>

//------------------------------------------------------------------------------
vtkShadeKitPolygonBuilder::vtkShadeKitPolygonBuilder(std::uint64_t maximumPoints)
  : Narrow(maximumPoints < (std::uint64_t(1) << 31))
{
}

//------------------------------------------------------------------------------
vtkShadeKitPolygonBuilder::~vtkShadeKitPolygonBuilder()
{
  std::free(this->Offsets);
  std::free(this->Connectivity);
}

//------------------------------------------------------------------------------
bool vtkShadeKitPolygonBuilder::Grow(void*& buffer, size_t& capacity, size_t needed, size_t elementSize)
{
  if (needed <= capacity)
  {
    return true;
  }
  size_t wanted = capacity < 1024 ? 1024 : capacity + capacity / 2;
  wanted = wanted < needed ? needed : wanted;
  void* grown = std::realloc(buffer, wanted * elementSize);
  if (!grown)
  {
    throw std::bad_alloc();
  }
  buffer = grown;
  capacity = wanted;
  return true;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::Reserve(size_t faces, size_t corners)
{
  const size_t width = this->Narrow ? 4 : 8;
  this->Grow(this->Offsets, this->OffsetCapacity, faces + 1, width);
  this->Grow(this->Connectivity, this->ConnectivityCapacity, corners, width);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::AddCorner(vtkIdType id)
{
  if (this->Narrow && this->Corners >= 0x7fffffff)
  {
    this->Widen(); // offsets count corners: more than 2^31 needs 64 bits
  }
  const size_t width = this->Narrow ? 4 : 8;
  if (this->Corners == this->ConnectivityCapacity)
  {
    this->Grow(this->Connectivity, this->ConnectivityCapacity, this->Corners + 1, width);
  }
  if (this->Narrow)
  {
    static_cast<vtkTypeInt32*>(this->Connectivity)[this->Corners++] = static_cast<vtkTypeInt32>(id);
  }
  else
  {
    static_cast<vtkTypeInt64*>(this->Connectivity)[this->Corners++] = static_cast<vtkTypeInt64>(id);
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::Widen()
{
  for (auto [buffer, capacity, count] :
       { std::make_tuple(&this->Offsets, &this->OffsetCapacity, this->Faces + 1),
         std::make_tuple(&this->Connectivity, &this->ConnectivityCapacity, this->Corners) })
  {
    auto* wide = static_cast<vtkTypeInt64*>(std::malloc(std::max<size_t>(*capacity, 1) * 8));
    if (!wide)
    {
      throw std::bad_alloc();
    }
    const auto* narrow = static_cast<const vtkTypeInt32*>(*buffer);
    for (size_t i = 0; i < count && i < *capacity; ++i)
    {
      wide[i] = narrow[i];
    }
    std::free(*buffer);
    *buffer = wide;
  }
  this->Narrow = false;
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::EndFace()
{
  const size_t width = this->Narrow ? 4 : 8;
  // Offsets[0] is 0; Offsets[f + 1] ends face f.
  this->Grow(this->Offsets, this->OffsetCapacity, this->Faces + 2, width);
  if (this->Narrow)
  {
    auto* offsets = static_cast<vtkTypeInt32*>(this->Offsets);
    offsets[0] = 0;
    offsets[++this->Faces] = static_cast<vtkTypeInt32>(this->Corners);
  }
  else
  {
    auto* offsets = static_cast<vtkTypeInt64*>(this->Offsets);
    offsets[0] = 0;
    offsets[++this->Faces] = static_cast<vtkTypeInt64>(this->Corners);
  }
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::DropOpenFace()
{
  if (this->Faces == 0)
  {
    this->Corners = 0;
    return;
  }
  this->Corners = this->Narrow ? static_cast<size_t>(static_cast<vtkTypeInt32*>(this->Offsets)[this->Faces])
                               : static_cast<size_t>(static_cast<vtkTypeInt64*>(this->Offsets)[this->Faces]);
}

//------------------------------------------------------------------------------
void vtkShadeKitPolygonBuilder::Add(const vtkIdType* ids, size_t count)
{
  for (size_t i = 0; i < count; ++i)
  {
    this->AddCorner(ids[i]);
  }
  this->EndFace();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkCellArray> vtkShadeKitPolygonBuilder::Finish()
{
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const size_t width = this->Narrow ? 4 : 8;
  this->Grow(this->Offsets, this->OffsetCapacity, this->Faces + 1, width);
  this->Grow(this->Connectivity, this->ConnectivityCapacity, 1, width);
  // Give back what growth over-allocated (shrinking realloc() does not copy).
  void* offsets = std::realloc(this->Offsets, (this->Faces + 1) * width);
  void* connectivity = std::realloc(this->Connectivity, (this->Corners > 0 ? this->Corners : 1) * width);
  offsets = offsets ? offsets : this->Offsets;
  connectivity = connectivity ? connectivity : this->Connectivity;
  this->Offsets = this->Connectivity = nullptr;
  this->OffsetCapacity = this->ConnectivityCapacity = 0;
  const auto faceCount = static_cast<vtkIdType>(this->Faces);
  const auto cornerCount = static_cast<vtkIdType>(this->Corners);
  this->Faces = this->Corners = 0;
  if (width == 4)
  {
    static_cast<vtkTypeInt32*>(offsets)[0] = 0;
    vtkNew<vtkTypeInt32Array> o, c;
    o->SetArray(static_cast<vtkTypeInt32*>(offsets), faceCount + 1, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    c->SetArray(static_cast<vtkTypeInt32*>(connectivity), cornerCount, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    cells->SetData(o, c);
  }
  else
  {
    static_cast<vtkTypeInt64*>(offsets)[0] = 0;
    vtkNew<vtkTypeInt64Array> o, c;
    o->SetArray(static_cast<vtkTypeInt64*>(offsets), faceCount + 1, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    c->SetArray(static_cast<vtkTypeInt64*>(connectivity), cornerCount, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
    cells->SetData(o, c);
  }
  return cells;
}
