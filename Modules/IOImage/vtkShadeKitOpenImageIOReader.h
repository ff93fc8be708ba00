/**
 * @class vtkShadeKitOpenImageIOReader
 * @brief Reads any image OpenImageIO reads (PNG, JPEG, TIFF, OpenEXR, HDR, TGA, PPM, ...) into a
 * 2-D vtkImageData: what VTK's own readers cannot (EXR, HDR), with its colour space.
 *
 * Samples keep their precision: 8-bit files give unsigned char scalars, 16-bit files unsigned
 * short, every other type (half, float, double, other integers) float, integers other than 8 and
 * 16 bits normalised to [0, 1] as OpenImageIO converts them. 1 to 4 channels (grey, grey and
 * alpha, RGB, RGBA), as stored: alpha is not multiplied in. Rows are VTK's, bottom-up: point
 * (0, 0) is the image's lower-left pixel.
 *
 * Colour space. GetColorSpace() is "sRGB" or "linear": the file's own declaration (OpenImageIO's
 * oiio:ColorSpace, e.g. from a PNG's sRGB or gAMA chunk, EXR's linear floats), else sRGB for
 * integer samples and linear for floating-point ones, the conventions of those formats; the raw
 * declaration is GetFileColorSpace(). The output's field data holds it as "ShadeKitColorSpace",
 * so that a texture made from the image knows whether to linearise it.
 *
 * Resolutions. A multi-resolution file (a tiled TIFF or EXR with MIP levels) reports
 * GetNumberOfMipLevels(); SetMipLevel(n) reads level n (0 the full image): a texture's mipmaps
 * come from the file as stored.
 *
 * Checks, each an error naming the file (GetErrorMessage(), empty output, no partial image;
 * vtkShadeKitWholeImageReader): a
 * regular file within vtkShadeKitInputFile::ImageLimit; a header read before any pixel, refused
 * when it declares more than MaximumSamples samples, no channel, more than 4 channels or a 3-D
 * image; the whole image read at once, so that a truncated or corrupt file fails here (libpng's
 * and others' own messages are kept out of the terminal and into the error); a MIP level the
 * file does not have.
 */
#ifndef vtkShadeKitOpenImageIOReader_h
#define vtkShadeKitOpenImageIOReader_h

#include "ShadeKitIOImageModule.h" // for the export macro
#include "vtkShadeKitWholeImageReader.h"
#include "vtkSmartPointer.h" // for the image read

#include <string>

class vtkImageData;

class SHADEKITIOIMAGE_EXPORT vtkShadeKitOpenImageIOReader : public vtkShadeKitWholeImageReader
{
public:
  static vtkShadeKitOpenImageIOReader* New();
  vtkTypeMacro(vtkShadeKitOpenImageIOReader, vtkShadeKitWholeImageReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The resolution read from a multi-resolution file: 0 (the default) is the full image. */
  void SetMipLevel(int level);
  int GetMipLevel() const { return this->MipLevel; }

  /** What the last read found: OpenImageIO's format name ("png", "openexr", ...), the number of
   * MIP levels (1 for a plain image), the colour space ("sRGB" or "linear") and the file's own
   * declaration of it (empty if none), and the stored sample type ("uint8", "half", ...). */
  const std::string& GetFormatName() const { return this->FormatName; }
  int GetNumberOfMipLevels() const { return this->MipLevels; }
  const std::string& GetColorSpace() const { return this->ColorSpace; }
  const std::string& GetFileColorSpace() const { return this->FileColorSpace; }
  const std::string& GetFileSampleType() const { return this->FileSampleType; }

  /** The largest image read: 16384 x 16384 RGBA. */
  static constexpr double MaximumSamples = 16384.0 * 16384.0 * 4.0;

protected:
  vtkShadeKitOpenImageIOReader();
  ~vtkShadeKitOpenImageIOReader() override;

  bool ReadWhole(vtkSmartPointer<vtkImageData>& image, std::string& problem) override;
  void Forget() override;

private:
  vtkShadeKitOpenImageIOReader(const vtkShadeKitOpenImageIOReader&) = delete;
  void operator=(const vtkShadeKitOpenImageIOReader&) = delete;

  int MipLevel = 0;
  std::string FormatName, ColorSpace, FileColorSpace, FileSampleType;
  int MipLevels = 0;
};

#endif
