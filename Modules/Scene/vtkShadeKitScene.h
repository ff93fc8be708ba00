/**
 * @class vtkShadeKitScene
 * @brief Builds the VTK objects a scene describes: actors with their properties, lights, camera.
 *
 * Load a file with LoadFile() (or one mesh with LoadMesh()), then Populate() a vtkRenderer:
 * each object read (ShadeKit's validating readers, confined to the scene's files) or made from
 * its source, given normals as its "normals" key says, and drawn by vtkShadeKitPolyDataMapper
 * with its shading, reflection model and material (emission, shininess without VTK's clamp,
 * Cook-Torrance's parameters) and the scene's light model; then the lights and the camera.
 * A volume object's grid (a volume file read by vtkShadeKitVolumeFileReader, or the Shepp-Logan
 * phantom) is ray cast by vtkShadeKitVolumeRayCastMapper with the same lights and reflection
 * model; an isosurface object's is extracted by vtkShadeKitImageIsosurface and drawn as a mesh.
 */
#ifndef vtkShadeKitScene_h
#define vtkShadeKitScene_h

#include "ShadeKitSceneModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkShadeKitLightingModel.h"    // for the volumes' light model
#include "vtkShadeKitSceneDescription.h" // for the description
#include "vtkSmartPointer.h"             // for the phases' meshes

#include <string>
#include <vector>

class vtkImageData;
class vtkPolyData;
class vtkRenderer;
class vtkTexture;
class vtkVolume;

class SHADEKITSCENE_EXPORT vtkShadeKitScene : public vtkObject
{
public:
  static vtkShadeKitScene* New();
  vtkTypeMacro(vtkShadeKitScene, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Read and validate a scene file. On failure GetErrorMessage() says why; nothing changes. */
  bool LoadFile(const std::string& fileName);
  /** A scene of one mesh file with a default camera and a headlight. */
  bool LoadMesh(const std::string& fileName);
  /**
   * By default a scene reads files only under its own folder and the data roots it names
   * ("@cgal/..."); true lifts that confinement for later LoadFile() and LoadMesh() calls.
   */
  void SetAllowAnyPath(bool allow) { this->AllowAnyPath = allow; }
  bool GetAllowAnyPath() const { return this->AllowAnyPath; }

  /** Use a description built in code. */
  void SetDescription(const vtkShadeKitSceneDescription& description);

  const vtkShadeKitSceneDescription& GetDescription() const { return this->Description; }
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }

  /**
   * Add the scene's actors and lights to `renderer`, set its background and camera.
   * Reads the mesh files; returns false (GetErrorMessage()) if one of them is unreadable,
   * in which case the renderer is left empty.
   */
  bool Populate(vtkRenderer* renderer);

  /**
   * What the last Populate() repaired or skipped without failing, one line each (for example
   * "scene.json: objects[0] (part): normals: 2 zero-area faces skipped"). The CLI prints them.
   */
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }

protected:
  vtkShadeKitScene() = default;
  ~vtkShadeKitScene() override = default;

private:
  vtkShadeKitScene(const vtkShadeKitScene&) = delete;
  void operator=(const vtkShadeKitScene&) = delete;

  // Populate()'s phases, for object `index` of the description; false with ErrorMessage set.
  bool ReadGeometry(size_t index, vtkSmartPointer<vtkPolyData>& geometry,
                    vtkShadeKitSceneDescription::Material& material); // the mesh and its file's material, or the source
  bool GiveNormals(size_t index, vtkSmartPointer<vtkPolyData>& geometry); // the "normals" key's, or defaults
  bool ReadGrid(size_t index, vtkSmartPointer<vtkImageData>& grid);       // a volume file, or the phantom
  // The material's texture: its image read and made a vtkTexture, the coordinates it needs given.
  bool MakeTexture(size_t index, const vtkShadeKitSceneDescription::Texture& map,
                   vtkSmartPointer<vtkPolyData>& geometry, vtkSmartPointer<vtkTexture>& texture,
                   const char* key = "texture");
  // The material's normal map, and the tangents it needs.
  bool MakeNormalMap(size_t index, const vtkShadeKitSceneDescription::Material& material,
                     vtkSmartPointer<vtkPolyData>& geometry, vtkSmartPointer<vtkTexture>& texture);
  bool ExtractIsosurface(size_t index, vtkImageData* grid, vtkSmartPointer<vtkPolyData>& geometry);
  bool MakeVolume(size_t index, vtkImageData* grid, const vtkShadeKitLightingModel& model,
                  vtkSmartPointer<vtkVolume>& volume); // ray cast by vtkShadeKitVolumeRayCastMapper
  void AddLights(vtkRenderer* renderer) const;         // the scene's, or OpenGL's default headlight
  void PlaceCamera(vtkRenderer* renderer) const;       // the scene's camera, or VTK's framing

  vtkShadeKitSceneDescription Description;
  bool AllowAnyPath = false;
  std::string ErrorMessage;
  std::vector<std::string> Warnings;
};

#endif
