/**
 * @class vtkShadeKitVolumeHeader
 * @brief What a volume file says about itself before any voxel is read: its format, by content,
 * and for NIfTI-1, MetaImage and INR the sizes its header declares. VTK-free.
 *
 * vtkShadeKitVolumeFileReader judges a file by this first: a header that declares more voxels
 * than may be allocated is refused before a reader allocates them, and a file shorter than its
 * header's sizes (a truncated one) before a reader reads past its end. The parsers take the
 * header's bytes (already decompressed for .gz) and never trust a count: every product is
 * checked for overflow.
 */
#ifndef vtkShadeKitVolumeHeader_h
#define vtkShadeKitVolumeHeader_h

#include "ShadeKitIOVolumeModule.h" // for the export macro

#include <cstddef> // for size_t
#include <cstdint> // for uint64_t
#include <string>  // for names and problems

class SHADEKITIOVOLUME_EXPORT vtkShadeKitVolumeHeader
{
public:
  enum Format
  {
    Unknown,
    NIfTI,     // .nii, .nii.gz (NIfTI-1, one file)
    MetaImage, // .mha, .mhd
    INR,       // .inr, .inr.gz
    VTI,       // .vti (VTK XML image data)
    DICOM      // a folder holding a series, or one (multi-frame) file
  };
  static const char* FormatName(Format format);

  /** The format the file's first bytes show (decompressed when `gzip`); Unknown if none. */
  static Format Detect(const unsigned char* head, size_t size);
  /** The format the file name's extension names (.nii.gz, .inr.gz, .mha, .dcm, ...). */
  static Format FromExtension(const std::string& fileName);

  /**
   * Reads up to `limit` bytes of `path` into `head`, decompressed when the file is gzip
   * (`gzip` says whether it was). False, with `problem`, when it cannot be read.
   */
  static bool ReadHead(const std::string& path, size_t limit, std::string& head, bool& gzip, std::string& problem);

  /**
   * The decompressed length of a gzip file, counted up to `atMost` bytes (more is not read).
   * False, with `problem`, when the stream is corrupt or ends early (a truncated download).
   */
  static bool GzipLength(const std::string& path, std::uint64_t atMost, std::uint64_t& length, std::string& problem);

  /**
   * The same for a zlib stream that starts `offset` bytes into `path` (MetaImage's
   * CompressedData): counted up to `atMost` decompressed bytes.
   */
  static bool ZlibLength(const std::string& path, std::uint64_t offset, std::uint64_t atMost, std::uint64_t& length,
                         std::string& problem);

  /** The sizes a header declares. */
  struct Sizes
  {
    std::uint64_t Dimensions[3] = { 1, 1, 1 };
    std::uint64_t Components = 1;     // per voxel
    std::uint64_t ComponentBytes = 1; // per component
    std::uint64_t DataOffset = 0;     // where the voxels start (in the decompressed stream)
    double Spacing[3] = { 1, 1, 1 };
    bool Compressed = false;                             // the voxels are a zlib stream (MetaImage CompressedData)
    std::string DataFile;                                // MetaImage: the separate data file (.mhd), empty when LOCAL
    double Direction[9] = { 1, 0, 0, 0, 1, 0, 0, 0, 1 }; // MetaImage: TransformMatrix, row-major
    bool HasDirection = false;

    /** Components x bytes x voxels; false when that overflows 64 bits. */
    bool DataBytes(std::uint64_t& bytes) const;
  };

  /** NIfTI-1 (348-byte header, either byte order). False with `problem` on a bad header. */
  static bool ParseNIfTI(const unsigned char* head, size_t size, Sizes& sizes, std::string& problem);
  /** INR ("#INRIMAGE-4#{" text, a multiple of 256 bytes). */
  static bool ParseINR(const char* head, size_t size, Sizes& sizes, std::string& problem);
  /** MetaImage ("Key = Value" lines up to ElementDataFile). */
  static bool ParseMetaImage(const char* head, size_t size, Sizes& sizes, std::string& problem);

  /**
   * Walks a DICOM file's elements (the meta group, then the data set in the transfer syntax the
   * meta group names, into sequences and items) and checks each declared length against the
   * bytes that remain. vtk-dicom allocates a value's declared length before it reads the value,
   * so a 300-byte file declaring a 4 GB value would otherwise be allocated. A file without the
   * "DICM" preamble is walked from its first byte, its syntax guessed per element as vtk-dicom
   * does; a deflated data set is not walked. False, with `problem` naming the element and its
   * byte offset, on a length past the end or sequences nested more than 32 deep.
   */
  static bool CheckDICOMLengths(const std::string& path, std::string& problem, std::string* transferSyntax = nullptr);

  /**
   * Whether a transfer syntax UID names compressed pixel data (JPEG, JPEG-LS, JPEG 2000, RLE,
   * ...), which vtk-dicom hands to GDCM to decode; false for the native syntaxes and for none.
   */
  static bool IsCompressedSyntax(const std::string& transferSyntax);

  /** Checks the spacing: each one positive and finite. False with `problem` naming the axis. */
  static bool CheckSpacing(const double spacing[3], std::string& problem);
};

#endif
