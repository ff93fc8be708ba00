vtk_module_add_module(ShadeKit::Geometry
  CLASSES
    vtkShadeKitPolyDataNormals
    vtkShadeKitNormalsCore
    vtkShadeKitLoopSubdivision
    vtkShadeKitIsotropicRemeshing
    vtkShadeKitParametricSurface
    vtkShadeKitImplicitNormals
    vtkShadeKitTriangleRasterizer
    vtkShadeKitImageIsosurface
    vtkShadeKitTextureCoordinates
  HEADERS
    vtkShadeKitNormalFormulas.h
    vtkShadeKitVector3.h
  PRIVATE_HEADERS
    vtkShadeKitCGALMesh.h
    vtkShadeKitCGALIsosurface.h
  SOURCES
    vtkShadeKitCGALIsosurface.cxx
    vtkShadeKitCGALMesh.cxx)
# CGAL is header-only here (exact predicates, Surface_mesh, subdivision, remeshing); GMP and MPFR
# come with it. (INR images are read by ShadeKit::IOVolume.)
# vtkShadeKitCGALIsosurface.cxx holds all of Mesh_3 (image domains, refinement): about a minute
# and 3 GB to compile, once; nothing else includes it. Its image domains read CGAL::Image_3
# (CGAL_ImageIO).
vtk_module_link(ShadeKit::Geometry PRIVATE CGAL::CGAL CGAL::CGAL_ImageIO)
# GCC's -Wmaybe-uninitialized misfires inside Mesh_3's boost::optional once it is inlined at -O1
# with the sanitizers (the sanitizer build): a false positive in CGAL's headers, not our code.
set_source_files_properties(vtkShadeKitCGALIsosurface.cxx PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
