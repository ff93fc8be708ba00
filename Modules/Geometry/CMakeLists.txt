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
# The sanitizer build compiles the three files that are CGAL's templates (Mesh_3, subdivision,
# remeshing) without instrumentation: instrumented, they took 290 of its 1130 compiler-seconds
# (CGALIsosurface alone 150 s, the end of the build on 2 cores), and what runs in them is CGAL's
# code. ASan still checks everything ShadeKit does with what they return; it reports no false
# errors across the boundary, it only cannot see inside them.
if (SHADEKIT_SANITIZE)
  set_property(SOURCE vtkShadeKitCGALIsosurface.cxx vtkShadeKitCGALMesh.cxx vtkShadeKitIsotropicRemeshing.cxx
    APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=address,undefined)
endif ()
