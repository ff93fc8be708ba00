/**
 * @class vtkShadeKitPolyDataMapper
 * @brief A vtkOpenGLPolyDataMapper whose lighting is ShadeKit's: true per-vertex Gouraud,
 * per-fragment Phong, flat and constant shading, with Phong, Blinn-Phong, Lambert or
 * Cook-Torrance reflection, OpenGL's light model, and shaders generated for what the scene uses.
 *
 * VTK builds everything but the lighting (positions, normals, clipping, picking, coincident
 * offsets, depth peeling, shadow maps); this mapper replaces VTK's `//VTK::Light` code by one
 * call of vtkShadeKitShaderBuilder's lighting code for the draw's feature key
 * (`sk_vertex_colours`, `sk_face_colours` or `sk_fragment_colour`, each evaluating `sk_shade()`),
 * where the shading model says:
 * - constant: no lighting and no normals; the colour is ambient plus diffuse (VTK's colour with
 *   lighting off), scalars replacing both as in VTK;
 * - flat: once per triangle, in a geometry shader, at the centroid with the geometric normal
 *   (or GL_FLAT's rule: the last vertex, with its own normal), whatever the property's
 *   interpolation; the colour is passed flat to every fragment;
 * - Gouraud: per vertex, in the vertex shader, front and back colours clamped to [0, 1] as
 *   OpenGL does, interpolated perspective-correctly (or in screen space, as an option);
 * - Phong: per fragment, with the interpolated normal re-normalised.
 * Materials come from the actor's vtkProperty (colour times coefficient for ambient, diffuse
 * and specular, SpecularPower, Opacity) and point scalars (each vertex's ambient and diffuse
 * colour, as GL_COLOR_MATERIAL); lights from the renderer's switched-on vtkLights (a ConeAngle
 * below 180 is a spot, with OpenGL's meaning up to 90), in eye coordinates. What vtkProperty has
 * no field for is set on this mapper (SetShininess has no upper limit: vtkProperty clamps
 * SpecularPower to 128).
 *
 * Colours that exist only per fragment (cell scalars, colour textures, texture maps, a backface
 * property) and vtkShadowMapPass's shadow factors make flat and Gouraud light per fragment,
 * with the face's normal or the interpolated one (the key then says `per-fragment`); so does a
 * Gouraud mesh without vertex normals.
 *
 * Without two-sided lighting (vtkShadeKitLightingModel::TwoSided, or the renderer's
 * TwoSidedLighting when no model is set) a back face is lit with its own, averted normal.
 *
 * What is not a shading model is VTK's: vtkLightingMapPass's normal and luminance images are
 * drawn by vtkOpenGLPolyDataMapper's code, unchanged.
 */
#ifndef vtkShadeKitPolyDataMapper_h
#define vtkShadeKitPolyDataMapper_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkShadeKitClosedSurface.h"  // for FacingOf
#include "vtkShadeKitShaderFeatures.h" // for the feature key
#include "vtkSmartPointer.h"           // for the provoking-vertex copy

#include <array>
#include <map>
#include <string>
#include <vector>

class SHADEKITRENDERINGSHADING_EXPORT vtkShadeKitPolyDataMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkShadeKitPolyDataMapper* New();
  vtkTypeMacro(vtkShadeKitPolyDataMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  using Shading = vtkShadeKitShaderFeatures::Shading;
  using Reflection = vtkShadeKitMaterial::Reflection;

  ///@{
  /**
   * The shading model. Until one is set it follows the actor's vtkProperty, so that existing
   * pipelines mean what they say: SetInterpolationToFlat/Gouraud/Phong give flat, per-vertex and
   * per-fragment lighting, LightingOff gives VTK's unlit colour (ambient + diffuse).
   */
  void SetShadingModel(Shading model);
  Shading GetShadingModelFor(vtkActor* actor) const;
  void SetShadingModelToConstant() { this->SetShadingModel(Shading::Constant); }
  void SetShadingModelToFlat() { this->SetShadingModel(Shading::Flat); }
  void SetShadingModelToGouraud() { this->SetShadingModel(Shading::Gouraud); }
  void SetShadingModelToPhong() { this->SetShadingModel(Shading::Phong); }
  ///@}

  ///@{
  /**
   * Automatic shading: at each draw, the cheapest model whose error predicted by
   * vtkShadeKitShadingPredictor (from the mesh's normal deviation, the material and the lights)
   * stays within the budget, an RMSE over the object's pixels with colours in [0, 1]
   * (default 0.01). GetAutoChoice() and GetPredictedErrors() tell what was chosen and why.
   */
  void SetShadingModelToAuto();
  bool GetShadingModelIsAuto() const { return this->AutoShading; }
  void SetErrorBudget(double rmse);
  double GetErrorBudget() const { return this->ErrorBudget; }
  Shading GetAutoChoice() const { return this->AutoChoice; }
  const std::array<double, 4>& GetPredictedErrors() const { return this->PredictedErrors; }
  ///@}

  /** How flat shading picks a face's one colour. */
  enum class FlatShadingRule
  {
    FaceCentroid,   // lit once at the triangle's centroid with its geometric normal (default)
    ProvokingVertex // OpenGL's GL_FLAT: lit at the last vertex, with its normal if it has one
  };
  void SetFlatShadingRule(FlatShadingRule rule);
  FlatShadingRule GetFlatShadingRule() const { return this->FlatRule; }

  /**
   * Where flat shading evaluates a face's colour. "The normal alone" below: the colour depends on
   * the face's normal only (directional lights, an infinite viewer, the centroid rule, no vertex
   * colours, textures, thin shells or edges).
   * - PerFace: once per triangle, in a geometry shader; any light and rule.
   * - PerVertex: in the vertex shader, at each triangle's provoking vertex, the colour a flat
   *   varying, no geometry shader. Under the centroid rule the mapper draws a copy of the mesh
   *   in which every triangle has a provoking vertex of its own carrying the face's normal, and
   *   under point or spot lights or a local viewer the offset to the face's centroid, where it
   *   is lit (vtkShadeKitProvokingMesh: about one more vertex per vertex, the same triangles in
   *   the same order), where the face has one colour (no vertex colours, textures, thin shells
   *   or edges) and the mesh is triangles only; under the ProvokingVertex rule the mesh itself,
   *   where its normals are uploaded. Else per face.
   * - PerFragment: at each fragment, with the face's normal from the screen derivatives of its
   *   position, where the normal alone counts; else per face.
   * - Auto (the default): where the normal alone counts, per vertex up to 4 triangles for each
   *   pixel the mesh covers (a copy once made is kept up to 8), per fragment above; for a mesh
   *   the copy cannot be made of, per fragment from a triangle for every 2 pixels; where the
   *   colour depends on where the face is lit, per vertex at any density; under the
   *   ProvokingVertex rule per vertex, where the normals are uploaded; else per face.
   * On llvmpipe, at 5 pixels a triangle, per vertex is 0.68 of stock VTK's frame, per face 0.80
   * and per fragment 0.96; at 32 triangles a pixel 1.13, 1.87 and 0.91.
   */
  enum class FlatLighting
  {
    Auto,
    PerFace,
    PerFragment,
    PerVertex
  };
  void SetFlatLighting(FlatLighting where);
  FlatLighting GetFlatLighting() const { return this->FlatWhere; }

  /**
   * Perspective-correct interpolation of colours and normals (the default). Off, they are
   * interpolated linearly in screen space (GLSL noperspective), the lecture's anomaly.
   */
  void SetPerspectiveCorrectInterpolation(bool on);
  bool GetPerspectiveCorrectInterpolation() const { return this->PerspectiveCorrect; }

  /**
   * Shaders specialised to what the scene uses (the default). Off, every draw gets the
   * all-features variant (vtkShadeKitShaderFeatures::AllFeaturesOf): the same image, for measuring
   * what specialisation saves.
   */
  void SetShaderSpecialization(bool on);
  bool GetShaderSpecialization() const { return this->Specialize; }

  /** The parts of the material and light model vtkProperty and vtkRenderer have no field for. */
  void SetReflection(Reflection model);
  void SetEmission(double r, double g, double b);
  /** Shininess with no upper limit (vtkProperty clamps SpecularPower to 128); < 0: the property's. */
  void SetShininess(double n);
  /**
   * Thin-shell transparency (Kay and Greenberg): the opacity at grazing angles, the property's
   * opacity where the surface faces the viewer, between them as 1 - (1 - |N.V|)^exponent;
   * edgeOpacity < 0 switches it off (the default).
   */
  void SetThinShell(double edgeOpacity, double exponent = 2.0);
  void SetLightingModel(const vtkShadeKitLightingModel& model);
  /** Cook-Torrance's physical parameters (the rest of the material comes from vtkProperty). */
  void SetPhysicalMaterial(vtkShadeKitMaterial::Fresnel fresnel, double indexOfRefraction, double roughness,
                           double metallic);

  ///@{
  /**
   * How the actor's texture (vtkActor::SetTexture) combines with the lit colour: OpenGL's
   * GL_MODULATE (the default), GL_REPLACE or GL_DECAL, with the specular sum added after it
   * (GL_SEPARATE_SPECULAR_COLOR), so that a textured Gouraud surface is still OpenGL's
   * fixed-function one. ShadeKit applies the texture when it is the draw's only one and the mesh
   * has its coordinates; otherwise VTK modulates the lit colour, specular included.
   */
  using TextureMode = vtkShadeKitTextureEnvironment::Mode;
  void SetTextureMode(TextureMode mode);
  TextureMode GetTextureMode() const { return this->EnvironmentMode; }
  ///@}

  ///@{
  /**
   * Closed-surface culling (on by default): an opaque mesh of polygons alone that closes up
   * into surfaces all facing one way (vtkShadeKitClosedSurface, judged once per input and
   * change), seen from outside with nothing cutting into it, is drawn without the faces turned
   * away from the viewer, which lie behind the others: the same image for less work (on
   * llvmpipe about half the frame where the triangles are small). Taken where the draw is
   * opaque (not forced), a surface (no wireframe, points, edges or vertices drawn over it),
   * depth-tested, without clipping planes, outside a hardware selection, with the property's
   * own culling off, and where the mesh's bounding box lies wholly beyond the near clipping
   * plane (so the viewer is outside every volume and the plane cuts none); the face culled
   * follows the mesh's facing and the handedness of the actor's and camera's transforms.
   */
  void SetClosedSurfaceCulling(bool on);
  bool GetClosedSurfaceCulling() const { return this->CullClosed; }
  enum class Culling
  {
    None,
    BackFaces, // GL_BACK
    FrontFaces // GL_FRONT
  };
  /** What the last draw culled. */
  Culling GetLastCulling() const { return this->LastCulling; }
  ///@}

  /** The features of the last shader built. */
  const vtkShadeKitShaderFeatures& GetLastFeatures() const { return this->LastFeatures; }
  /** The complete vertex and fragment shaders last built for triangles (for --dump-shaders). */
  const std::string& GetLastVertexShader() const { return this->LastVertexShader; }
  const std::string& GetLastFragmentShader() const { return this->LastFragmentShader; }
  /** Empty unless the draw had one (flat shading lights each face in a geometry shader). */
  const std::string& GetLastGeometryShader() const { return this->LastGeometryShader; }

  /** The material and lights, in eye coordinates, this mapper would draw `actor` with. */
  vtkShadeKitMaterial MaterialOf(vtkActor* actor) const;
  std::vector<vtkShadeKitLight> LightsOf(vtkRenderer* renderer) const;
  vtkShadeKitLightingModel LightingModelOf(vtkRenderer* renderer) const;

protected:
  vtkShadeKitPolyDataMapper();
  ~vtkShadeKitPolyDataMapper() override = default;

  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  // Draws the provoking-vertex copy of the input in its place where flat shading lights per
  // vertex (SetFlatLighting).
  void RenderPieceStart(vtkRenderer* ren, vtkActor* act) override;
  // Culls the hidden side of a closed surface (SetClosedSurfaceCulling) around VTK's draw.
  void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
  bool GetNeedToRebuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
  void GetShaderTemplate(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderLight(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void SetLightingShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderValues(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderEdges(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;
  void ReplaceShaderTCoord(std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* ren, vtkActor* act) override;

private:
  vtkShadeKitPolyDataMapper(const vtkShadeKitPolyDataMapper&) = delete;
  void operator=(const vtkShadeKitPolyDataMapper&) = delete;

  // What one draw of one primitive type lights with, gathered once per frame in
  // GetNeedToRebuildShaders() (VTK calls it first) and used to build the shader and set uniforms.
  struct Draw
  {
    vtkShadeKitLightingModel Model;
    std::vector<vtkShadeKitLight> Lights;
    vtkShadeKitMaterial Material;
    vtkShadeKitShaderFeatures Features;
    // False for what is not a shading model (vtkLightingMapPass's normal and luminance images):
    // the superclass draws it.
    bool Owned = true;
  };
  Draw DrawFor(vtkOpenGLHelper& cellBO, vtkRenderer* ren, vtkActor* act);

  // Where the lighting equation is evaluated: one of these replaces VTK's light code.
  static bool LitPerFace(const vtkShadeKitShaderFeatures& features);
  // Flat shading's choice (SetFlatLighting) for triangles without colours of their own.
  bool FlatPerFragment(const vtkShadeKitShaderFeatures& f, vtkRenderer* ren, vtkActor* act);
  bool FlatPerVertex(const vtkShadeKitShaderFeatures& f, bool pointColours, bool vertexNormals) const;
  // Whether a flat face has one colour, the same at each of its points (the centroid rule, no
  // texture, thin shell or edges); whether that colour depends on where the face is (point and
  // spot lights, a local viewer); and whether it depends on its normal alone.
  static bool OneColourPerFace(const vtkShadeKitShaderFeatures& f);
  static bool LitWhereTheFaceIs(const vtkShadeKitShaderFeatures& f);
  static bool NormalAlone(const vtkShadeKitShaderFeatures& f);
  // Whether this draw lights the provoking-vertex copy at the faces' centroids.
  static bool UsesFaceCentroids(const vtkShadeKitShaderFeatures& f);
  // Whether the copy needs the faces' centroids: a positional light or a local viewer.
  bool CopyNeedsCentroids(vtkRenderer* ren) const;
  // Whether the mesh has at least this many triangles for each pixel it covers.
  bool DenseOnScreen(vtkRenderer* ren, vtkActor* act, double trianglesPerPixel) const;
  // Whether this draw of the actor is one for the provoking-vertex copy (RenderPieceStart).
  bool WantsProvokingCopy(vtkRenderer* ren, vtkActor* act) const;
  // VTK's opacity test of the draw, not forced (feature `opaque` and culling, with a thin shell's).
  bool OpaqueDraw(vtkActor* act);
  // The faces this draw can leave out (SetClosedSurfaceCulling).
  Culling HiddenFaces(vtkRenderer* ren, vtkActor* act);
  // vtkShadeKitClosedSurface::Classify(input), remembered for the input and its modification time.
  vtkShadeKitClosedSurface::Facing FacingOf(vtkPolyData* input) const;
  // vtkShadeKitProvokingMesh::Accepts(input), remembered for the input and its modification time.
  bool CopyAccepts(vtkPolyData* input) const;
  void LightPerVertex(std::map<vtkShader::Type, vtkShader*> shaders, const vtkShadeKitShaderFeatures& features);
  void LightPerFace(std::map<vtkShader::Type, vtkShader*> shaders, const vtkShadeKitShaderFeatures& features);
  void LightPerFragment(std::map<vtkShader::Type, vtkShader*> shaders, const vtkShadeKitShaderFeatures& features,
                        vtkRenderer* ren, vtkActor* act);
  // The fragment shader of the per-vertex and per-face paths: their front or back colour.
  static void UseFacingColours(vtkShader* fragment, const char* qualifier, const vtkShadeKitShaderFeatures& features);
  // The end of every lit fragment: the edge colour blended over it where edges are drawn.
  static std::string EdgeBlend(const vtkShadeKitShaderFeatures& features, bool textured = false);
  // The colours the per-vertex and per-face paths pass to the fragments, without their stage's
  // suffix: front and back, and their specular sums where a texture comes between.
  static std::vector<std::string> FacingVaryings(const vtkShadeKitShaderFeatures& features);
  // The fragment's alpha: VTK's opacity, or a thin shell's (glsl/thin_shell.glsl).
  static std::string FragmentOpacity(const vtkShadeKitShaderFeatures& features);
  // The texture part of the draw's feature key: whether ShadeKit applies the actor's texture.
  void TextureFeatures(vtkActor* act, vtkShadeKitShaderFeatures& features);

  Shading ShadingModel = Shading::Gouraud;
  bool ShadingModelSet = false;
  double Shininess = -1.0;
  vtkShadeKitMaterial Extras; // reflection, emission, Fresnel parameters
  vtkShadeKitLightingModel Model;
  bool ModelGiven = false; // else global ambient from the renderer, two-sided as VTK's renderer
  FlatShadingRule FlatRule = FlatShadingRule::FaceCentroid;
  FlatLighting FlatWhere = FlatLighting::Auto;
  bool PerspectiveCorrect = true;
  TextureMode EnvironmentMode = TextureMode::Modulate;
  bool Specialize = true;
  bool AutoShading = false;
  double ErrorBudget = 0.01;
  Shading AutoChoice = Shading::Phong;
  std::array<double, 4> PredictedErrors{ { 0.0, 0.0, 0.0, 0.0 } };
  double NormalDeviation = 0.0; // of the input, at DeviationTime
  // The input as given, and its provoking-vertex copy (drawn instead, as CurrentInput) with the
  // input and modification time it was made from; the buffers' last source.
  vtkPolyData* UserInput = nullptr;
  bool CullClosed = true;
  Culling LastCulling = Culling::None;
  mutable vtkPolyData* FacingInput = nullptr;
  mutable vtkMTimeType FacingTime = 0;
  mutable vtkShadeKitClosedSurface::Facing Facing = vtkShadeKitClosedSurface::Facing::None;
  vtkSmartPointer<vtkPolyData> ProvokingCopy;
  vtkPolyData* ProvokingSource = nullptr;
  vtkMTimeType ProvokingSourceTime = 0;
  vtkPolyData* BuffersSource = nullptr;
  mutable vtkPolyData* AcceptedInput = nullptr;
  mutable vtkMTimeType AcceptedTime = 0;
  mutable bool Accepted = false;
  vtkMTimeType DeviationTime = 0;
  vtkShadeKitShaderFeatures LastFeatures;
  std::string LastVertexShader, LastGeometryShader, LastFragmentShader;
  std::map<const vtkOpenGLHelper*, Draw> Draws;
  // VTK's light complexity of each constant-shaded draw, lowered to 0 while it is drawn.
  std::map<const vtkOpenGLHelper*, int> LoweredLightComplexity;
};

#endif
