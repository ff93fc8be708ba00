/**
 * @class vtkShadeKitSceneParser
 * @brief Reads a scene file (JSON) into a validated vtkShadeKitSceneDescription.
 *
 * Every error names the file and where in it: a syntax error gives line and column, an unknown
 * key or a wrong type gives the key path (`objects[1].material.shininess`), a mesh that cannot be
 * read gives the mesh file. Nothing is half-parsed: on error the description is left untouched.
 * The format is documented in Data/Scenes/README.md and Data/Scenes/scene.schema.json.
 */
#ifndef vtkShadeKitSceneParser_h
#define vtkShadeKitSceneParser_h

#include "ShadeKitSceneModule.h" // for the export macro
#include "vtkShadeKitSceneDescription.h"

#include <string>

class SHADEKITSCENE_EXPORT vtkShadeKitSceneParser
{
public:
  /** Parse a scene file. Mesh paths are resolved against the file's folder. */
  static bool ParseFile(
    const std::string& fileName, vtkShadeKitSceneDescription& scene, std::string& error);

  /** Parse scene text; `fileName` is used for messages, `baseDirectory` to resolve mesh paths. */
  static bool ParseText(const std::string& text, const std::string& fileName,
    const std::string& baseDirectory, vtkShadeKitSceneDescription& scene, std::string& error);

  /**
   * Where a mesh path "@dir/file" points: $SHADEKIT_EXTERNAL_DATA if set, else the build tree's
   * ExternalData folder, into which CMake extracts the real meshes and images that Debian's
   * packages ship (libcgal-demo: @cgal/fandisk.off, @cgal/elephant.off, ...).
   */
  static std::string ExternalDataDirectory();

  /** A scene made of one mesh file, with the default camera (framing it) and a headlight. */
  static bool DescribeMesh(
    const std::string& meshFile, vtkShadeKitSceneDescription& scene, std::string& error);
};

#endif
