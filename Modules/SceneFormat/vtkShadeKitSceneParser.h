/**
 * @class vtkShadeKitSceneParser
 * @brief Reads a scene file (JSON) into a validated vtkShadeKitSceneDescription.
 *
 * Every error names the file and where in it: a syntax error gives line and column, an unknown
 * key or a wrong type gives the key path (`objects[1].material.shininess`), a mesh that cannot be
 * read gives the mesh file. Nothing is half-parsed: on error the description is left untouched.
 *
 * The file must be a regular file of at most vtkShadeKitInputFile::SceneLimit bytes. Every number
 * must be finite and within a float's range (it reaches the GPU as one). A mesh path must lead,
 * once links are resolved, into the scene's folder or a data root it names ("@cgal/..."), unless
 * `allowAnyPath` lifts the confinement.
 * The format is documented in Data/Scenes/README.md and Data/Scenes/scene.schema.json.
 */
#ifndef vtkShadeKitSceneParser_h
#define vtkShadeKitSceneParser_h

#include "ShadeKitSceneFormatModule.h" // for the export macro
#include "vtkShadeKitSceneDescription.h"

#include <string>

class SHADEKITSCENEFORMAT_EXPORT vtkShadeKitSceneParser
{
public:
  /** Parse a scene file. Mesh paths are resolved against the file's folder. */
  static bool ParseFile(const std::string& fileName, vtkShadeKitSceneDescription& scene, std::string& error,
                        bool allowAnyPath = false);

  /** Parse scene text; `fileName` is used for messages, `baseDirectory` to resolve mesh paths. */
  static bool ParseText(const std::string& text, const std::string& fileName, const std::string& baseDirectory,
                        vtkShadeKitSceneDescription& scene, std::string& error, bool allowAnyPath = false);

  /**
   * Where a mesh path "@root/file" points: $SHADEKIT_EXTERNAL_DATA if set, else the build tree's
   * ExternalData folder, into which CMake extracts the real meshes and images that Debian's
   * packages ship (libcgal-demo: @cgal/fandisk.off, @cgal/elephant.off, ...) and links
   * ShadeKit's own small meshes (@meshes/icosphere.obj, ...). Each "@root" a scene names is a
   * folder it may read from.
   */
  static std::string ExternalDataDirectory();

  /** The largest image: a side (the GL limit) and a pixel count (what one read-back can hold). */
  static constexpr int MaximumImageSide = 16384;
  static constexpr long long MaximumImagePixels = 8192ll * 8192ll;
  /** "" when width x height can be rendered, else why not. */
  static std::string CheckImageSize(long long width, long long height);

  /** A scene made of one mesh file, with the default camera (framing it) and a headlight. */
  static bool DescribeMesh(const std::string& meshFile, vtkShadeKitSceneDescription& scene, std::string& error,
                           bool allowAnyPath = false);
};

#endif
