vtk_module_add_module(ShadeKit::IOGeometry
  CLASSES
    vtkOFFReader
    vtkMeshFileReader)
