/**
 * @class vtkShadeKitSceneRenderer
 * @brief Renders a vtkShadeKitScene offscreen and hands back the pixels as float RGBA.
 *
 * This is the one rendering path of `shadekit render`, the image tests and the benchmarks: the
 * window comes from vtkRenderWindow::New(), so the object factory picks it (the headless EGL
 * window when there is no display), multisampling is what the scene says (0 by default), and the
 * image is read back as linear float RGBA, bottom row first, as VTK stores it.
 *
 * Without multisampling the scene is drawn into a 32-bit float colour target (vtkFramebufferPass)
 * and read from there, so values above 1, NaN and Inf reach the image as the shaders wrote them;
 * the window's own 8-bit buffer gets the same frame, clamped. With multisampling (which that
 * pass does not do) the image is the window's resolved 8-bit buffer. IsFloatImage() says which.
 *
 * Render() refuses an image with a NaN or an infinite sample: finite scene numbers can still
 * overflow a float in the lighting arithmetic (a colour of 1e38 times another), and such an image
 * is an error, not a result. The message names the object that produced them, found by rendering
 * each object alone.
 */
#ifndef vtkShadeKitSceneRenderer_h
#define vtkShadeKitSceneRenderer_h

#include "ShadeKitSceneModule.h" // for the export macro
#include "vtkObject.h"
#include "vtkSmartPointer.h" // for members

#include "vtkShadeKitSceneDescription.h" // for the renderer's choice
#include <atomic>
#include <string>

class vtkFramebufferPass;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderer;
class vtkShadeKitRayTracedView;
class vtkShadeKitScene;
class vtkShadeKitShadowMapPass;
class vtkShadeKitSortedTranslucentPass;

class SHADEKITSCENE_EXPORT vtkShadeKitSceneRenderer : public vtkObject
{
public:
  static vtkShadeKitSceneRenderer* New();
  vtkTypeMacro(vtkShadeKitSceneRenderer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** Image size in pixels; 0 (the default) takes the scene's image.width and image.height. */
  void SetSize(int width, int height);

  /**
   * Build the scene into a fresh renderer and window and render one frame. Returns false with
   * GetErrorMessage() set when a mesh is unreadable, no OpenGL context could be made, the driver
   * cannot make an image of this size, or the image has NaN or infinite samples.
   */
  bool Render(vtkShadeKitScene* scene);

  /** Render the already built scene again (for timing); returns false if Render() never worked. */
  bool RenderAgain();

  /** The last frame as float RGBA (4 components, bottom row first). Null before Render(). */
  vtkImageData* GetImage();
  vtkRenderWindow* GetRenderWindow();
  vtkRenderer* GetRenderer();
  const std::string& GetErrorMessage() const { return this->ErrorMessage; }
  /** True when the last image came from the float target (no multisampling). */
  bool IsFloatImage() const { return this->FloatTarget != nullptr; }

  /**
   * Where the scene's "renderer" is "raytrace" or "pathtrace", Render() traces the populated
   * renderer on the CPU (vtkShadeKitRayTracedView) instead: no OpenGL context, no window
   * (GetRenderWindow() is null). With progress on, a line on standard error shows how far it is.
   */
  void SetProgress(bool on) { this->Progress = on; }
  /** A traced render stops, leaving no image, when `flag` becomes true (a signal handler's). */
  void SetAbortFlag(const std::atomic<bool>* flag) { this->AbortFlag = flag; }
  /** The CPU renderers sample every pixel at its centre only (the automatic choice's pilots). */
  void SetPixelCentres(bool on) { this->PixelCentres = on; }
  /** The tracer of the last traced Render() (its statistics, its warnings); null after a raster one. */
  vtkShadeKitRayTracedView* GetTracer();

  /**
   * For "renderer": "auto", what the last Render() measured on its pilot images and chose: the
   * raster and Whitted images' estimated RMSE in the final image against the converged path
   * tracer (-1 where that renderer could not draw it: their bias at pixel centres, plus their
   * aliasing scaled to the final size), the jittered pilot reference's own noise, and the samples
   * per pixel the path tracer needs to fit the budget. Choice is "" after a Render() that chose
   * nothing.
   */
  struct RendererChoice
  {
    std::string Choice;
    double RasterError = -1.0, RayTraceError = -1.0, ReferenceNoise = 0.0;
    int PathSamples = 0;
  };
  const RendererChoice& GetRendererChoice() const { return this->Chosen; }
  /** The automatic choice alone, without the final render: the pilots only. */
  bool ChooseRendererFor(vtkShadeKitScene* scene);

  /** What the last radiosity Render() solved: "N elements, M shots, unshot share U" ("" otherwise). */
  const std::string& GetRadiositySummary() const { return this->RadiositySummary; }

  /** The transparency method the last Render() used ("exact", ..., the automatic choice's
   * result for "auto"), and for "auto" the layers it estimated (else -1). */
  const std::string& GetTransparencyChoice() const { return this->TransparencyChoice; }
  int GetTransparencyLayers() const { return this->TransparencyLayers; }

protected:
  vtkShadeKitSceneRenderer();
  ~vtkShadeKitSceneRenderer() override;

private:
  vtkShadeKitSceneRenderer(const vtkShadeKitSceneRenderer&) = delete;
  void operator=(const vtkShadeKitSceneRenderer&) = delete;

  bool ReadBack();
  bool Trace(vtkShadeKitScene* scene, vtkRenderer* renderer); // the CPU renderers' Render()
  // "radiosity": the renderer's surfaces solved and put back as one actor of radiance colours.
  bool SolveRadiosity(vtkShadeKitScene* scene, vtkRenderer* renderer);
  // "auto": the renderer (and samples) that fit the budget, measured on pilot images.
  bool ChooseRenderer(const vtkShadeKitSceneDescription& scene, vtkShadeKitSceneDescription& chosen);
  static long long CountNonFinite(vtkImageData* image);
  bool CheckFinite(vtkShadeKitScene* scene);
  bool CheckVolumes(vtkShadeKitScene* scene); // a volume its mapper could not draw is an error

  int Size[2] = { 0, 0 };
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkImageData> Image;
  vtkSmartPointer<vtkFramebufferPass> FloatTarget;
  vtkSmartPointer<vtkShadeKitSortedTranslucentPass> Sorted; // the exact transparency method's pass
  vtkSmartPointer<vtkShadeKitShadowMapPass> Shadows;        // where a light casts shadows
  vtkSmartPointer<vtkShadeKitRayTracedView> Tracer;
  RendererChoice Chosen;
  std::string RadiositySummary;
  bool Progress = false;
  bool PixelCentres = false;
  const std::atomic<bool>* AbortFlag = nullptr;
  std::string TransparencyChoice;
  int TransparencyLayers = -1;
  std::string SceneFile; // for messages
  std::string ErrorMessage;
};

#endif
