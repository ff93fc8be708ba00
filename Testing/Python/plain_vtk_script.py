# An ordinary VTK script for Debian's python3-vtk9: nothing in it knows ShadeKit. Prints the
# window and mapper classes it got when a sphere shows; writes the image to argv[1] if given.
# plain_vtk_script.json is the same scene as a ShadeKit scene file.
import sys

import vtk

sphere = vtk.vtkSphereSource()
mapper = vtk.vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtk.vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetInterpolationToGouraud()
renderer = vtk.vtkRenderer()
renderer.AddActor(actor)
camera = renderer.GetActiveCamera()
camera.SetPosition(0, 0, 3)
camera.SetFocalPoint(0, 0, 0)
camera.SetViewUp(0, 1, 0)
camera.SetViewAngle(30)
window = vtk.vtkRenderWindow()
window.SetSize(160, 120)
window.SetMultiSamples(0)
window.AddRenderer(renderer)
window.Render()
pixels = vtk.vtkUnsignedCharArray()
window.GetPixelData(80, 60, 80, 60, 0, pixels, 0)
shown = pixels.GetNumberOfTuples() > 0 and pixels.GetValue(0) > 0
print(window.GetClassName(), "rendered" if shown else "showed nothing", "(mapper " + mapper.GetClassName() + ")")
if len(sys.argv) > 1:
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    writer = vtk.vtkPNGWriter()
    writer.SetInputConnection(grab.GetOutputPort())
    writer.SetFileName(sys.argv[1])
    writer.Write()
