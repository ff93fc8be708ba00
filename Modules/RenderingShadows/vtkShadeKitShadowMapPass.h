/**
 * @class vtkShadeKitShadowMapPass
 * @brief Shadows for ShadeKit's mapper: a depth map per light, looked up per fragment with
 * percentage-closer filtering, and percentage-closer soft shadows for lights with a size.
 *
 * Use: the delegate is what is drawn with shadows, typically a vtkRenderStepsPass, so that
 * opaque and translucent surfaces both receive them; CastShadows() names the lights that cast
 * them, each with its settings. Every frame the pass first renders the opaque geometry of every
 * visible prop (culled by the camera or not: what is off screen can still cast a shadow into
 * view) from each such light into its map, depth only, then renders the delegate with the maps
 * bound. The maps are kept while nothing they show changes (the visible props' geometry,
 * transforms and visibility, the lights, the settings; the camera for a camera light): a frame
 * that only moves the camera draws the scene once.
 *
 * The lights' views, by type (a light keeps its own type: switched-off lights cast nothing):
 * - directional: an orthographic box fitted to the visible props' bounds;
 * - spot, with a cone under 80 degrees: a perspective view of the cone;
 * - point (a positional light with a wider cone): six 90-degree faces, the faces of a cube map,
 *   in one map of 3x2 tiles.
 * Each view's projection is explicit and square, never the renderer's aspect: the maps are
 * right in any window shape (VTK's own shadow pass takes the window's aspect for its lights).
 *
 * The lookup (glsl/shadow_map.glsl): each tap compares the map's depth with the receiver's
 * depth at that tap from the receiver's plane (its screen derivatives), so a sloped surface
 * does not shadow itself at any filter width ("acne"). What is left is rounding: a bias of half
 * a texel's width in the world, plus 1e-5 of the distance. A shadow so starts at most half a
 * texel from where it should ("peter-panning" is bounded by the map's resolution). The slope is
 * held to 8 (depth per texel's width) where a surface is nearly edge-on to the light.
 *
 * Filtering: Filter is the radius in texels of the percentage-closer filter (0 hard, one
 * nearest-texel comparison; r: (2r+1)^2 taps, at most 11x11, spread out beyond that). A
 * LightSize above 0 adds percentage-closer soft shadows: the blockers' mean depth over the
 * region that can hide part of the light gives the penumbra's width by similar triangles,
 * `size x (receiver - blocker) / blocker` (a spot or point light, size its disc's diameter) or
 * `2 (receiver - blocker) tan(size / 2)` (a directional light, size its angular diameter in
 * radians), which is the filter's width. Exact for a planar blocker parallel to a planar receiver.
 *
 * MapSize 0 chooses the size: the smallest power of two whose texel, at the visible props'
 * centre, is no wider than a pixel of the image there, from 64 to 8192 texels and within the
 * driver's limit. The boundary's error, about half a texel, then stays under a pixel.
 *
 * Only surfaces cast shadows (volumes and translucent surfaces do not); constant shading has no
 * lighting and so no shadow. Errors (a map size of 0, or above the driver's texture size, or
 * an incomplete framebuffer) are kept in GetLastError(); those lights then cast no shadow.
 */
#ifndef vtkShadeKitShadowMapPass_h
#define vtkShadeKitShadowMapPass_h

#include "ShadeKitRenderingShadowsModule.h" // for the export macro
#include "vtkShadeKitShadowingPass.h"
#include "vtkSmartPointer.h" // for the delegate

#include <memory> // for the state
#include <string>

class vtkLight;

class SHADEKITRENDERINGSHADOWS_EXPORT vtkShadeKitShadowMapPass : public vtkShadeKitShadowingPass
{
public:
  static vtkShadeKitShadowMapPass* New();
  vtkTypeMacro(vtkShadeKitShadowMapPass, vtkShadeKitShadowingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** A light's shadow. */
  struct Settings
  {
    int MapSize = 2048;     // texels on a side (of each face, for a point light)
    double Filter = 1.0;    // the percentage-closer filter's radius in texels
    double LightSize = 0.0; // world units for a disc (spot, point), radians for a directional light
  };

  /** A spot light's cone up to this half-angle (degrees) is one perspective map; a wider one
   * is mapped as a point light's six faces. */
  static constexpr double WidestSpot = 80.0;

  /** What is drawn with the shadows. */
  void SetDelegatePass(vtkRenderPass* pass);
  vtkRenderPass* GetDelegatePass() const { return this->Delegate; }

  /** The light casts shadows with these settings (again: new settings). */
  void CastShadows(vtkLight* light, const Settings& settings);
  /** No light casts shadows any more. */
  void ClearShadows();

  /** The map size the last frame used for the renderer's `lightIndex`-th light (0 if none). */
  int GetLastMapSize(int lightIndex) const;

  /** The last frame's problem ("" if none). */
  const std::string& GetLastError() const { return this->LastError; }

  /** Checks a map size against the current context's limit (the render window's context must be
   * current); false with the reason. */
  static bool CheckMapSize(int size, bool pointLight, std::string& problem);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader,
                              vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
                           vtkOpenGLVertexArrayObject* vao = nullptr) override;
  vtkMTimeType GetShaderStageMTime() override;
  std::string GetShadowFactor(int lightIndex) const override;

protected:
  vtkShadeKitShadowMapPass();
  ~vtkShadeKitShadowMapPass() override;

private:
  vtkShadeKitShadowMapPass(const vtkShadeKitShadowMapPass&) = delete;
  void operator=(const vtkShadeKitShadowMapPass&) = delete;

  // Renders the delegate with the maps bound.
  void Receive(const vtkRenderState* s);

  struct Internals;
  std::unique_ptr<Internals> State;
  vtkSmartPointer<vtkRenderPass> Delegate;
  std::string LastError;
};

#endif
