vtk_module_add_module(ShadeKit::Geometry
  CLASSES
    vtkShadeKitPolyDataNormals
  HEADERS
    vtkShadeKitNormalFormulas.h)
# CGAL is header-only here (exact predicates); GMP and MPFR come with it.
vtk_module_link(ShadeKit::Geometry PRIVATE CGAL::CGAL)
