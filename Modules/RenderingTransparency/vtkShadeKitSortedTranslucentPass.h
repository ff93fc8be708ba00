/**
 * @class vtkShadeKitSortedTranslucentPass
 * @brief Exact transparency: every translucent fragment of a pixel kept, sorted by depth and
 * blended back to front, the lecture's I = (1 - t) I1 + t I2 applied layer after layer.
 *
 * A translucent pass for vtkRenderStepsPass (or any pass that renders translucent geometry).
 * Its delegate (TranslucentPass, VTK's vtkTranslucentPass by default) draws the translucent
 * props once; their fragment shaders, instead of writing a colour, append the fragment (colour,
 * alpha, depth) to a per-pixel linked list on the GPU: a head index per pixel in an r32ui image,
 * the fragments in a storage buffer, an atomic counter. Depth testing against the opaque
 * geometry happens before the shader (early fragment tests), so hidden fragments are never
 * stored. A full-screen pass then reads each pixel's list, sorts it by depth and composites it
 * front to back over the opaque image: C = sum_i c_i a_i prod_{j<i} (1 - a_j). The result does
 * not depend on the order the geometry is drawn in, nor on how many layers overlap, up to
 * MaximumLayers per pixel.
 *
 * Memory: the storage buffer starts at InitialFragments (32 bytes each) and grows to what a frame
 * needs (the counter is read back after capture, and the capture redone once) up to
 * MaximumFragments. What does not fit is an error, not a silent approximation: GetLastError()
 * says what happened (too many fragments in all, or a pixel with more than MaximumLayers layers,
 * whose deepest layers are then dropped), and GetLastFragments() and GetLastOverflowPixels() how
 * many. Needs OpenGL 4.3's storage buffers and image atomics (as extensions to VTK's GLSL 1.50:
 * Mesa's llvmpipe and NVIDIA's drivers have them); without them GetLastError() says so and
 * nothing is drawn.
 */
#ifndef vtkShadeKitSortedTranslucentPass_h
#define vtkShadeKitSortedTranslucentPass_h

#include "ShadeKitRenderingTransparencyModule.h" // for the export macro
#include "vtkOpenGLRenderPass.h"
#include "vtkSmartPointer.h" // for the delegate

#include <string>

class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;

class SHADEKITRENDERINGTRANSPARENCY_EXPORT vtkShadeKitSortedTranslucentPass : public vtkOpenGLRenderPass
{
public:
  static vtkShadeKitSortedTranslucentPass* New();
  vtkTypeMacro(vtkShadeKitSortedTranslucentPass, vtkOpenGLRenderPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /** The pass that draws the translucent props (default: a vtkTranslucentPass). */
  void SetTranslucentPass(vtkRenderPass* pass);
  vtkRenderPass* GetTranslucentPass() { return this->TranslucentPass; }

  /** The layers a pixel may hold (compiled into the resolve shader, so at most 256). */
  static constexpr int MaximumLayers = 64;

  ///@{
  /** Fragments the storage starts with, and the most it may grow to (32 bytes each). */
  vtkSetClampMacro(InitialFragments, vtkIdType, 1024, VTK_ID_MAX);
  vtkGetMacro(InitialFragments, vtkIdType);
  vtkSetClampMacro(MaximumFragments, vtkIdType, 1024, VTK_ID_MAX);
  vtkGetMacro(MaximumFragments, vtkIdType);
  ///@}

  /** What the last frame stored (translucent fragments in front of the opaque geometry). */
  vtkIdType GetLastFragments() const { return this->LastFragments; }
  /** Pixels of the last frame with more than MaximumLayers layers. */
  vtkIdType GetLastOverflowPixels() const { return this->LastOverflowPixels; }
  /** Empty if the last frame was exact; else why not. */
  const std::string& GetLastError() const { return this->LastError; }

  // The fragment shader's capture code, for the props this pass draws.
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader, std::string& fragmentShader,
                               vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
                           vtkOpenGLVertexArrayObject* VAO = nullptr) override;

protected:
  vtkShadeKitSortedTranslucentPass();
  ~vtkShadeKitSortedTranslucentPass() override;

private:
  vtkShadeKitSortedTranslucentPass(const vtkShadeKitSortedTranslucentPass&) = delete;
  void operator=(const vtkShadeKitSortedTranslucentPass&) = delete;

  bool Allocate(int width, int height, vtkIdType fragments);
  void Capture(const vtkRenderState* s);
  void Resolve(vtkOpenGLRenderWindow* window);

  vtkSmartPointer<vtkRenderPass> TranslucentPass;
  vtkIdType InitialFragments = 1 << 20;
  vtkIdType MaximumFragments = 1 << 24; // 512 MiB
  vtkIdType Capacity = 0;
  int Width = 0, Height = 0;
  int Viewport[4] = { 0, 0, 0, 0 };                // the renderer's: x, y, width, height
  unsigned int Heads = 0, Nodes = 0, Counters = 0; // GL names
  vtkOpenGLQuadHelper* Composite = nullptr;
  vtkIdType LastFragments = 0, LastOverflowPixels = 0;
  std::string LastError;
};

#endif
