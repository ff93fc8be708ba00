vtk_module_add_module(ShadeKit::Geometry
  CLASSES
    vtkShadeKitPolyDataNormals
    vtkShadeKitNormalsCore
    vtkShadeKitLoopSubdivision
    vtkShadeKitIsotropicRemeshing
    vtkShadeKitParametricSurface
    vtkShadeKitImplicitNormals
    vtkShadeKitTriangleRasterizer
  HEADERS
    vtkShadeKitNormalFormulas.h
    vtkShadeKitVector3.h
  PRIVATE_HEADERS
    vtkShadeKitCGALMesh.h
  SOURCES
    vtkShadeKitCGALMesh.cxx)
# CGAL is header-only here (exact predicates, Surface_mesh, subdivision, remeshing); GMP and MPFR
# come with it. (INR images are read by ShadeKit::IOVolume.)
vtk_module_link(ShadeKit::Geometry PRIVATE CGAL::CGAL)
