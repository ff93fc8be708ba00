# Normals against analytic ones (sphere, torus, ellipsoid) at several tessellations, the
# three-vertex formula against Newell's, feature-angle splitting, orientation, degenerate meshes.
shadekit_add_gtest(ShadeKitGeometryTests
  SOURCES TestPolyDataNormals.cxx
  LIBRARIES ShadeKit::Geometry ShadeKit::Lighting VTK::FiltersSources VTK::FiltersCore VTK::CommonComputationalGeometry)
