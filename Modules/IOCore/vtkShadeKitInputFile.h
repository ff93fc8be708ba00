/**
 * @class vtkShadeKitInputFile
 * @brief Reads a file that must be a regular file, within a size limit, in one piece.
 *
 * Every file ShadeKit reads (scenes, meshes, material libraries, buffers, images) comes through
 * here, so that a FIFO, a device (/dev/zero), a directory or a file larger than its kind allows
 * is refused with one clear message instead of hanging, filling memory or being misread. The file
 * is opened without blocking (a FIFO with no writer would otherwise block the open itself), then
 * judged by fstat() on the open descriptor, so that what is checked is what is read.
 */
#ifndef vtkShadeKitInputFile_h
#define vtkShadeKitInputFile_h

#include "ShadeKitIOCoreModule.h" // for the export macro

#include <cstddef> // for size_t
#include <cstdint> // for uint64_t
#include <string>  // for names and contents

class SHADEKITIOCORE_EXPORT vtkShadeKitInputFile
{
public:
  /** Size limits by kind of file (bytes). A scene is text a person writes; meshes can be large. */
  static constexpr std::uint64_t SceneLimit = 16ull << 20;    // 16 MiB
  static constexpr std::uint64_t MaterialLimit = 16ull << 20; // an OBJ's .mtl
  static constexpr std::uint64_t MeshLimit = 8ull << 30;      // 8 GiB
  static constexpr std::uint64_t ImageLimit = 4ull << 30;     // an image to compare

  /**
   * Reads all of `path` into `contents`. `what` names the kind of file in messages ("scene
   * file", "mesh file"). False, with `problem` naming the file and what is wrong, when it cannot
   * be opened, is not a regular file, is larger than `limit`, or a read fails.
   */
  static bool Read(const std::string& path, const char* what, std::uint64_t limit, std::string& contents,
                   std::string& problem);

  /**
   * The same checks without reading: the file can be opened, is regular and within `limit`.
   * For readers that must open the file themselves (OpenImageIO).
   */
  static bool Check(const std::string& path, const char* what, std::uint64_t limit, std::string& problem);

  /** "1.5 GiB", "12 KiB", "300 bytes": sizes in messages. */
  static std::string DescribeSize(std::uint64_t bytes);
};

#endif
