/**
 * @class vtkShadeKitVolumeFileReader
 * @brief ShadeKit's one entry point for medical volumes: any format, chosen by content, checked.
 *
 * Reads NIfTI-1 (.nii, .nii.gz; VTK's vtkNIFTIImageReader), MetaImage (.mha, .mhd;
 * vtkMetaImageReader), INR (.inr, .inr.gz; vtkShadeKitINRReader, CGAL's ImageIO), VTK XML image
 * data (.vti; vtkXMLImageDataReader) and DICOM (a folder holding one series, or one file, possibly
 * multi-frame; vtk-dicom's vtkDICOMReader, rescale slope and intercept applied, so CT comes out in
 * Hounsfield units). The format is recognised by the file's first bytes (gzip is looked into),
 * and by its extension when they say nothing.
 *
 * Orientation. The output vtkImageData maps voxel (i,j,k) to the physical point
 * origin + direction * (i sx, j sy, k sz), in LPS patient coordinates (+x toward the patient's
 * left, +y posterior, +z superior: DICOM's, ITK's and MetaImage's convention). NIfTI's RAS
 * coordinates are turned into LPS (x and y negated); its sform is used when its code is above 0,
 * else its qform, else no orientation (identity, as NIfTI's "method 1"). VTK's NIfTI reader may
 * store the slices in reverse order (its QFac is -1): its matrices account for that and the
 * result is composed with them, so each voxel lands where the file's own matrix puts it. A
 * MetaImage's TransformMatrix (ignored by VTK 9.1's reader) is read here from the header; INR
 * has no orientation (identity); .vti keeps what VTK 9.1 reads of it. A scale in a NIfTI sform
 * is moved into the spacing, so the direction's columns have unit length.
 *
 * Values. DICOM's rescale slope and intercept (vtk-dicom's AutoRescale: floats where they are
 * not integers) and NIfTI's scl_slope and scl_inter (here: floats, doubles for 32-bit and wider
 * integers) are applied: the voxels hold the values they stand for (HU for CT).
 *
 * DICOM. A folder must hold one series; a file in it that looks like DICOM (its "DICM" preamble
 * or a .dcm name) but that vtk-dicom leaves out of the series (corrupt, cut short) is an error,
 * not a gap in the volume. Frames vtk-dicom cannot place as slices (an RT dose grid's
 * GridFrameOffsetVector, which vtk-dicom 0.8 does not read) are refused, not returned as
 * components.
 *
 * Checks, each an error naming the file (GetErrorMessage(), empty output): the file must be a
 * regular file within vtkShadeKitInputFile::MeshLimit (or a folder, for DICOM); a header whose
 * sizes exceed MaximumDimension a side or MemoryLimit bytes is refused before anything is
 * allocated, as is a file shorter than its header's sizes (truncated; .gz streams are checked
 * too); spacing must be positive and finite; the voxels must be finite (the message counts those
 * that are not). A constant volume, or one voxel thick, is read.
 *
 * GetFormat() and GetFileScalarType() say what the file held (DICOM's stored integers before
 * rescaling); the same travels with the output as field data ("ShadeKitVolumeFormat",
 * "ShadeKitFileScalarType", string arrays), for `shadekit info`.
 */
#ifndef vtkShadeKitVolumeFileReader_h
#define vtkShadeKitVolumeFileReader_h

#include "ShadeKitIOVolumeModule.h" // for the export macro
#include "vtkShadeKitWholeImageReader.h"
#include "vtkSmartPointer.h" // for the image read

#include <cstdint> // for the limits
#include <string>  // for names

class vtkImageData;

class SHADEKITIOVOLUME_EXPORT vtkShadeKitVolumeFileReader : public vtkShadeKitWholeImageReader
{
public:
  static vtkShadeKitVolumeFileReader* New();
  vtkTypeMacro(vtkShadeKitVolumeFileReader, vtkShadeKitWholeImageReader);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** At most this many bytes of voxels (default 4 GiB); larger headers are refused unread. */
  vtkSetMacro(MemoryLimit, std::uint64_t);
  vtkGetMacro(MemoryLimit, std::uint64_t);
  /** At most this many voxels along each axis (default 16384). */
  static constexpr std::uint64_t MaximumDimension = 16384;

  /** "NIfTI-1", "MetaImage", "INR", "VTK XML image", "DICOM"; empty before a successful read. */
  const std::string& GetFormat() const { return this->Format; }
  /** The scalar type the file stores (VTK_SHORT for CT before rescaling); VTK_VOID before a read. */
  int GetFileScalarType() const { return this->FileScalarType; }

  /** True when the name's extension is one this reader handles (case-insensitive). */
  static bool IsVolumeFileName(const std::string& fileName);
  /**
   * Checks that `fileName` is a folder (a DICOM series) or a readable regular file within the
   * size limit whose content or extension is a known volume format. False with `problem`.
   */
  static bool CheckReadable(const std::string& fileName, std::string& problem);

  /**
   * The checks every volume passes: dimensions at least 1, spacing positive and finite, a
   * direction matrix that is finite and invertible, scalars present and finite. False with
   * `problem` (without the file name).
   */
  static bool Validate(vtkImageData* image, std::string& problem);

protected:
  vtkShadeKitVolumeFileReader();
  ~vtkShadeKitVolumeFileReader() override;
  bool ReadWhole(vtkSmartPointer<vtkImageData>& image, std::string& problem) override;
  void Forget() override;

private:
  vtkShadeKitVolumeFileReader(const vtkShadeKitVolumeFileReader&) = delete;
  void operator=(const vtkShadeKitVolumeFileReader&) = delete;

  std::uint64_t MemoryLimit = 4ull << 30;
  std::string Format;
  int FileScalarType = 0;
};

#endif
