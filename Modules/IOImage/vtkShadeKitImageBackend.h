/**
 * @class vtkShadeKitImageBackend
 * @brief What ShadeKit asks of OpenImageIO, behind an interface whose implementation lives in a
 * library of its own (libShadeKitOpenImageIO.so), loaded the first time an image is read or
 * written.
 *
 * Why: OpenImageIO brings some 260 shared libraries (OpenCV, GDAL, FFmpeg, libheif, ...), which
 * cost every process that links it 0.4 s to load, 0.7 s under AddressSanitizer, before main().
 * Most runs of shadekit and most tests never touch an image file (a scene refused, a mesh read,
 * an image rendered and compared in memory), and they no longer pay it.
 *
 * The interface is plain C++ (no OpenImageIO type crosses it); the backend is found beside the
 * library holding this class (the build tree's lib/ or the install's), then in ../lib from it.
 * An absent or broken backend is an error naming the library, from the call that needed it.
 */
#ifndef vtkShadeKitImageBackend_h
#define vtkShadeKitImageBackend_h

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>

class vtkShadeKitImageBackend
{
public:
  /** A sample type: what is stored in a file, or what is handed over in memory. */
  enum class Sample
  {
    UInt8,
    UInt16,
    Float, // any other type a file stores (half, double, other integers), read as float
  };

  /** One subimage's (MIP level's) header. */
  struct Header
  {
    int Width = 0, Height = 0, Depth = 1, Channels = 0;
    Sample Stored = Sample::UInt8;
    std::string StoredName; // "uint8", "half", ...
    std::string ColorSpace; // the file's declaration (oiio:ColorSpace), empty if none
  };

  /** An open file. */
  class Input
  {
  public:
    virtual ~Input() = default;
    virtual const std::string& FormatName() const = 0;
    /** The number of MIP levels (1 for a plain image), at most `most`. */
    virtual int CountLevels(int most) = 0;
    virtual bool ReadHeader(int level, Header& header, std::string& problem) = 0;
    /** The whole level at once, in `as`, from `first` with the given strides (bytes; a negative
     * row stride writes bottom-up). False with OpenImageIO's reason if the pixels are corrupt. */
    virtual bool ReadPixels(int level, int channels, Sample as, void* first, std::ptrdiff_t pixelStride,
                            std::ptrdiff_t rowStride, std::string& problem) = 0;
  };

  /** What Write() stores. */
  struct Output
  {
    std::string FileName;      // names the format (its extension)
    std::string Extension;     // lower case, without the dot
    std::FILE* Stream;         // written through, where the format allows it
    std::string TemporaryPath; // the path opened where it does not
    int Width, Height, Channels;
    Sample Stored, Given;
    const void* First;
    std::ptrdiff_t PixelStride, RowStride;
  };

  virtual ~vtkShadeKitImageBackend() = default;

  /** Opens a file with unassociated alpha (the stored colours, never multiplied by alpha). */
  virtual std::unique_ptr<Input> Open(const std::string& path, std::string& problem) = 0;
  /** Writes an image (marked as from ShadeKit, alpha unassociated); false with the reason
   * (without the file's name). */
  virtual bool Write(const Output& output, std::string& problem) = 0;

  /** The loaded backend, or null with `problem` saying which library could not be loaded. */
  static vtkShadeKitImageBackend* Get(std::string& problem);

  /** The library's file name, and the function it exports, returning its backend. */
  static constexpr const char* LibraryName = "libShadeKitOpenImageIO.so";
  static constexpr const char* EntryPoint = "shadekit_image_backend";
};

#endif
