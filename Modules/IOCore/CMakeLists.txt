vtk_module_add_module(ShadeKit::IOCore
  CLASSES
    vtkShadeKitInputFile
    vtkShadeKitPathPolicy
    vtkShadeKitOutputFile
    vtkShadeKitOutputWindow
    vtkShadeKitStderrCapture
    vtkShadeKitAlgorithmErrors)
