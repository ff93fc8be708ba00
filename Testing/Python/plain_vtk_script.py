# An ordinary VTK script for Debian's python3-vtk9: nothing in it knows ShadeKit. Prints the
# window and mapper classes it got when a sphere shows.
import vtk

sphere = vtk.vtkSphereSource()
mapper = vtk.vtkPolyDataMapper()
mapper.SetInputConnection(sphere.GetOutputPort())
actor = vtk.vtkActor()
actor.SetMapper(mapper)
actor.GetProperty().SetInterpolationToGouraud()
renderer = vtk.vtkRenderer()
renderer.AddActor(actor)
window = vtk.vtkRenderWindow()
window.SetSize(64, 64)
window.AddRenderer(renderer)
window.Render()
pixels = vtk.vtkUnsignedCharArray()
window.GetPixelData(32, 32, 32, 32, 1, pixels)
shown = pixels.GetNumberOfTuples() > 0 and pixels.GetValue(0) > 0
print(window.GetClassName(), "rendered" if shown else "showed nothing", "(mapper " + mapper.GetClassName() + ")")
