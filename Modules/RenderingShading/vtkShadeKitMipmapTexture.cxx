#include "vtkShadeKitMipmapTexture.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>

vtkStandardNewMacro(vtkShadeKitMipmapTexture);

vtkShadeKitMipmapTexture::vtkShadeKitMipmapTexture() = default;
vtkShadeKitMipmapTexture::~vtkShadeKitMipmapTexture() = default;

bool vtkShadeKitMipmapTexture::SetLevels(const std::vector<vtkSmartPointer<vtkImageData>>& levels, std::string& problem)
{
  this->Levels.clear();
  this->Modified();
  auto* base = vtkImageData::SafeDownCast(this->GetInput());
  vtkDataArray* baseScalars = base ? base->GetPointData()->GetScalars() : nullptr;
  if (!baseScalars)
  {
    problem = "the texture has no input image to add levels to";
    return levels.empty();
  }
  int width = base->GetDimensions()[0], height = base->GetDimensions()[1];
  for (size_t i = 0; i < levels.size(); ++i)
  {
    width = std::max(1, width / 2);
    height = std::max(1, height / 2);
    vtkDataArray* scalars = levels[i] ? levels[i]->GetPointData()->GetScalars() : nullptr;
    const int* dims = levels[i] ? levels[i]->GetDimensions() : nullptr;
    if (!scalars || dims[0] != width || dims[1] != height || dims[2] != 1)
    {
      problem = "MIP level " + std::to_string(i + 1) + " is " +
        (dims ? std::to_string(dims[0]) + "x" + std::to_string(dims[1]) : "empty") + ", not " + std::to_string(width) +
        "x" + std::to_string(height) + " (half the level above)";
      return false;
    }
    if (scalars->GetDataType() != baseScalars->GetDataType() ||
        scalars->GetNumberOfComponents() != baseScalars->GetNumberOfComponents())
    {
      problem = "MIP level " + std::to_string(i + 1) + " has another sample type or channel count than level 0";
      return false;
    }
  }
  this->Levels = levels;
  return true;
}

void vtkShadeKitMipmapTexture::Load(vtkRenderer* renderer)
{
  this->Superclass::Load(renderer);
  vtkTextureObject* texture = this->GetTextureObject();
  this->LevelsLoaded = false;
  if (this->Levels.empty() || !this->GetMipmap() || !texture || texture->GetHandle() == 0)
  {
    return;
  }
  if (texture->GetHandle() == this->LoadedHandle && this->LevelsTime > this->LoadTime &&
      this->LevelsTime > this->GetMTime())
  {
    this->LevelsLoaded = true;
    return; // in place since the last upload
  }
  // (VTK's Load leaves the texture bound on its unit.) Level 0's internal format for every level,
  // so that the chain is complete.
  texture->Bind();
  GLint internal = 0;
  glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (size_t i = 0; i < this->Levels.size(); ++i)
  {
    vtkImageData* image = this->Levels[i];
    vtkDataArray* scalars = image->GetPointData()->GetScalars();
    const int components = scalars->GetNumberOfComponents();
    const GLenum format = components == 1 ? GL_RED : components == 2 ? GL_RG : components == 3 ? GL_RGB : GL_RGBA;
    const GLenum type = scalars->GetDataType() == VTK_UNSIGNED_CHAR ? GL_UNSIGNED_BYTE
      : scalars->GetDataType() == VTK_UNSIGNED_SHORT                ? GL_UNSIGNED_SHORT
                                                                    : GL_FLOAT;
    glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(i + 1), internal, image->GetDimensions()[0],
                 image->GetDimensions()[1], 0, format, type, scalars->GetVoidPointer(0));
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, static_cast<GLint>(this->Levels.size()));
  this->LoadedHandle = texture->GetHandle();
  this->LevelsTime.Modified();
  this->LevelsLoaded = true;
}

void vtkShadeKitMipmapTexture::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Levels: " << this->GetNumberOfLevels() << "\n";
}
