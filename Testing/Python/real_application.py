# An ordinary python3-vtk9 application that knows nothing of ShadeKit, doing in one process what
# real applications do with their windows: two renderers side by side, translucent and textured
# actors with depth peeling, VTK's GPU volume ray caster, FXAA, text and a scalar bar, a resize
# after the first render, an interactor whose event loop ends on a timer, a screenshot at 3x
# (tiled), multisampling, a large window, and several windows created and destroyed. Prints
# "<window class> rendered" when every check holds, writes the screenshot to argv[1] if given,
# and exits 1 naming the check that failed.
import sys

import vtk

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def pixel(window, x, y):
    rgb = vtk.vtkUnsignedCharArray()
    window.GetPixelData(x, y, x, y, 0, rgb, 0)
    return rgb.GetTuple3(0)


def unlit_quad(x0, x1, y0, y1, z, colour, opacity):
    plane = vtk.vtkPlaneSource()
    plane.SetOrigin(x0, y0, z)
    plane.SetPoint1(x1, y0, z)
    plane.SetPoint2(x0, y1, z)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(plane.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetColor(colour)
    actor.GetProperty().SetAmbient(1.0)
    actor.GetProperty().SetDiffuse(0.0)
    actor.GetProperty().SetOpacity(opacity)
    return actor


def checker(even, odd):
    image = vtk.vtkImageData()
    image.SetDimensions(2, 2, 1)
    image.AllocateScalars(vtk.VTK_UNSIGNED_CHAR, 3)
    scalars = image.GetPointData().GetScalars()
    for i, colour in enumerate((even, odd, odd, even)):
        scalars.SetTuple3(i, *colour)
    texture = vtk.vtkTexture()
    texture.SetInputData(image)
    texture.InterpolateOff()
    return texture


# Left: translucent quads, one of them textured, depth peeled, and an opaque textured one; FXAA.
surfaces = vtk.vtkRenderer()
surfaces.SetViewport(0.0, 0.0, 0.5, 1.0)
surfaces.SetUseDepthPeeling(1)
surfaces.SetMaximumNumberOfPeels(8)
surfaces.SetOcclusionRatio(0.0)
surfaces.UseFXAAOn()
floor = unlit_quad(-1, 1, 0.1, 1, -0.5, (1, 1, 1), 1.0)
floor.SetTexture(checker((0, 200, 0), (200, 200, 200)))
surfaces.AddActor(floor)
surfaces.AddActor(unlit_quad(-0.8, 0.2, -0.9, -0.1, 0.1, (1, 0, 0), 0.5))
textured = unlit_quad(-0.2, 0.8, -0.9, -0.1, 0.0, (1, 1, 1), 0.5)
textured.SetTexture(checker((0, 0, 200), (200, 200, 200)))
surfaces.AddActor(textured)
camera = surfaces.GetActiveCamera()
camera.SetPosition(0, 0, 5)
camera.SetFocalPoint(0, 0, 0)
camera.ParallelProjectionOn()
camera.SetParallelScale(1.0)

# Right: a ball in a 32^3 grid of squared distances, ray cast on the GPU; text and a scalar bar.
volumes = vtk.vtkRenderer()
volumes.SetViewport(0.5, 0.0, 1.0, 1.0)
volumes.SetBackground(0.1, 0.1, 0.3)
field = vtk.vtkSampleFunction()
squared_distance = vtk.vtkSphere()
squared_distance.SetRadius(0.0)
field.SetImplicitFunction(squared_distance)
field.SetSampleDimensions(32, 32, 32)
field.SetModelBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0.5)
field.SetOutputScalarTypeToFloat()
volume_mapper = vtk.vtkGPUVolumeRayCastMapper()
volume_mapper.SetInputConnection(field.GetOutputPort())
colours = vtk.vtkColorTransferFunction()
colours.AddRGBPoint(0.0, 1.0, 0.5, 0.0)
colours.AddRGBPoint(0.75, 1.0, 0.0, 0.5)
opacity = vtk.vtkPiecewiseFunction()
opacity.AddPoint(0.0, 1.0)
opacity.AddPoint(0.09, 1.0)
opacity.AddPoint(0.1, 0.0)
opacity.AddPoint(0.75, 0.0)
volume_property = vtk.vtkVolumeProperty()
volume_property.SetColor(colours)
volume_property.SetScalarOpacity(opacity)
volume = vtk.vtkVolume()
volume.SetMapper(volume_mapper)
volume.SetProperty(volume_property)
volumes.AddVolume(volume)
volumes.ResetCamera()
text = vtk.vtkTextActor()
text.SetInput("volume")
text.GetTextProperty().SetFontSize(18)
text.GetPositionCoordinate().SetCoordinateSystemToNormalizedViewport()
text.SetPosition(0.05, 0.05)
volumes.AddActor2D(text)
bar = vtk.vtkScalarBarActor()
bar.SetLookupTable(colours)
bar.SetPosition(0.8, 0.1)
bar.SetWidth(0.15)
bar.SetHeight(0.8)
volumes.AddActor2D(bar)

# (No multisampling in this window: VTK 9.1's depth peeling draws nothing with it on this Mesa, in
# VTK's own X window too. The interactor comes before the first frame: VTK 9.1's X interactor
# crashes in Start() when it is initialised on a window that has already rendered.)
window = vtk.vtkRenderWindow()
window.SetMultiSamples(0)
window.SetAlphaBitPlanes(1)
window.SetSize(200, 100)
window.AddRenderer(surfaces)
window.AddRenderer(volumes)
interactor = vtk.vtkRenderWindowInteractor()
interactor.SetRenderWindow(window)
interactor.Initialize()
window.Render()

# The application's window grows after its first frame; then the event loop runs until a timer.
window.SetSize(400, 200)
interactor.AddObserver("TimerEvent", lambda caller, event: caller.TerminateApp())
interactor.CreateOneShotTimer(10)
window.Render()
interactor.Start()
window.Render()  # (what the back buffer holds after the event loop's swaps is undefined)

check(window.GetSize()[0] == 400 and window.GetSize()[1] == 200, "the window is 400 x 200")
check(surfaces.GetLastRenderingUsedDepthPeeling() == 1, "depth peeling was used")
# Left half: x = 100 * (X + 1), y = 100 * (Y + 1). Red in front of the blue texel: 0.5 red +
# 0.25 texel; the red quad alone; the opaque floor's texel.
for (x, y), want, what in (((90, 30), (127.5, 0, 50), "overlap of the translucent quads"),
                           ((50, 50), (127.5, 0, 0), "the red translucent quad"),
                           ((150, 70), (0, 0, 100), "the textured translucent quad"),
                           ((50, 130), (0, 200, 0), "the textured floor")):
    got = pixel(window, x, y)
    check(all(abs(g - w) <= 3 for g, w in zip(got, want)), f"{what}: {got} instead of {want}")
centre = pixel(window, 300, 100)
check(centre[0] > 200 and centre[2] < 100, f"the volume's ball shows: {centre}")

grab = vtk.vtkWindowToImageFilter()
grab.SetInput(window)
grab.SetScale(3)
grab.ReadFrontBufferOff()
grab.Update()
check(grab.GetOutput().GetDimensions()[:2] == (1200, 600), "the 3x screenshot is 1200 x 600")
if len(sys.argv) > 1:
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(sys.argv[1])
    writer.Write()

# A sphere's silhouette in a window of 4 samples a pixel is smoothed; without, it is not.
def edge_pixels(samples):
    smooth = vtk.vtkRenderWindow()
    smooth.SetMultiSamples(samples)
    smooth.SetSize(64, 64)
    renderer = vtk.vtkRenderer()
    sphere = vtk.vtkSphereSource()
    sphere.SetThetaResolution(32)
    sphere.SetPhiResolution(32)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputConnection(sphere.GetOutputPort())
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().LightingOff()
    renderer.AddActor(actor)
    smooth.AddRenderer(renderer)
    smooth.Render()
    rgb = vtk.vtkUnsignedCharArray()
    smooth.GetPixelData(0, 0, 63, 63, 0, rgb, 0)
    return sum(1 for i in range(rgb.GetNumberOfTuples()) if 8 < rgb.GetValue(3 * i) < 247)


aliased, smoothed = edge_pixels(0), edge_pixels(4)
check(aliased == 0 and smoothed > 20, f"multisampling smooths edges: {aliased} and {smoothed} pixels")

# A large window, bigger than the usual screen.
large = vtk.vtkRenderWindow()
large.SetMultiSamples(0)
large.SetSize(3000, 2000)
large_renderer = vtk.vtkRenderer()
large_renderer.SetBackground(0, 0.5, 0)
large.AddRenderer(large_renderer)
large.Render()
check(pixel(large, 2999, 1999) == (0, 128, 0), "the large window's far corner")
del large, large_renderer

# Windows created and destroyed, three at a time, several times over.
for round in range(5):
    others = []
    for i in range(3):
        other = vtk.vtkRenderWindow()
        other.SetMultiSamples(0)
        other.SetSize(40 + 10 * i, 30)
        renderer = vtk.vtkRenderer()
        renderer.SetBackground(i == 0, i == 1, i == 2)
        other.AddRenderer(renderer)
        other.Render()
        others.append(other)
    for i, other in enumerate(others):
        other.Render()
        check(pixel(other, 5, 5) == (255 * (i == 0), 255 * (i == 1), 255 * (i == 2)),
              f"window {i} of round {round} shows its own background")
    del others

if failures:
    print(window.GetClassName(), "failed:", "; ".join(failures))
    sys.exit(1)
print(window.GetClassName(), "rendered (mapper " + vtk.vtkPolyDataMapper().GetClassName() + ")")
