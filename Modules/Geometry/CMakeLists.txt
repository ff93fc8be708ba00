vtk_module_add_module(ShadeKit::Geometry
  CLASSES
    vtkShadeKitPolyDataNormals
    vtkShadeKitNormalsCore
    vtkShadeKitINRReader
    vtkShadeKitLoopSubdivision
    vtkShadeKitIsotropicRemeshing
    vtkShadeKitParametricSurface
    vtkShadeKitImplicitNormals
    vtkShadeKitTriangleRasterizer
    vtkShadeKitImageIsosurface
  HEADERS
    vtkShadeKitNormalFormulas.h
    vtkShadeKitVector3.h
  PRIVATE_HEADERS
    vtkShadeKitCGALMesh.h
    vtkShadeKitCGALIsosurface.h
  SOURCES
    vtkShadeKitCGALIsosurface.cxx
    vtkShadeKitCGALMesh.cxx)
# CGAL is header-only here (exact predicates, Surface_mesh, subdivision, remeshing, ImageIO with
# zlib for .inr.gz); GMP and MPFR come with it.
vtk_module_link(ShadeKit::Geometry PRIVATE CGAL::CGAL CGAL::CGAL_ImageIO)
# vtkShadeKitCGALIsosurface.cxx holds all of Mesh_3 (image domains, refinement): about a minute
# and 3 GB to compile, once; nothing else includes it.
# Mesh_3's image domains read CGAL::Image_3 (CGAL_ImageIO), whatever else in the module uses it.
vtk_module_link(ShadeKit::Geometry PRIVATE CGAL::CGAL_ImageIO)
