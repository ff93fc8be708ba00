/**
 * @class vtkShadeKitMipmapTexture
 * @brief A texture whose mipmaps are given, as a multi-resolution file stores them, rather than
 * averaged by the driver.
 *
 * The input is level 0; SetLevels() gives the levels below it, each half the one above (rounded
 * down, at least 1 texel) and of the input's scalar type and components (each prepared as the
 * input is: an image's colour conversions apply to every level). With Mipmap on, Load() lets
 * VTK upload level 0 (and generate the chain), then replaces levels 1 to n with the given ones
 * and limits the chain to them (GL_TEXTURE_MAX_LEVEL). Without levels, or with Mipmap off, it is
 * VTK's texture. Levels of the wrong size or type are refused by SetLevels (false, and none kept).
 */
#ifndef vtkShadeKitMipmapTexture_h
#define vtkShadeKitMipmapTexture_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkOpenGLTexture.h"
#include "vtkSmartPointer.h" // for the levels

#include <string>
#include <vector>

class vtkImageData;

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitMipmapTexture : public vtkOpenGLTexture
{
public:
  static vtkShadeKitMipmapTexture* New();
  vtkTypeMacro(vtkShadeKitMipmapTexture, vtkOpenGLTexture);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Levels 1 to n, checked against the input (set the input first); false with `problem`. */
  bool SetLevels(const std::vector<vtkSmartPointer<vtkImageData>>& levels, std::string& problem);
  int GetNumberOfLevels() const { return 1 + static_cast<int>(this->Levels.size()); }
  /** Whether the last Load() put the given levels in place. */
  bool GetLevelsLoaded() const { return this->LevelsLoaded; }

  void Load(vtkRenderer* renderer) override;

protected:
  vtkShadeKitMipmapTexture();
  ~vtkShadeKitMipmapTexture() override;

private:
  vtkShadeKitMipmapTexture(const vtkShadeKitMipmapTexture&) = delete;
  void operator=(const vtkShadeKitMipmapTexture&) = delete;

  std::vector<vtkSmartPointer<vtkImageData>> Levels;
  unsigned int LoadedHandle = 0;
  vtkTimeStamp LevelsTime;
  bool LevelsLoaded = false;
};

#endif
