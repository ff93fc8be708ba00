# Normals against analytic ones (sphere, torus, ellipsoid) at several tessellations, the
# three-vertex formula against Newell's, feature-angle splitting, orientation, degenerate meshes.
shadekit_add_gtest(ShadeKitGeometryTests
  SOURCES TestPolyDataNormals.cxx
  LIBRARIES ShadeKit::Geometry VTK::FiltersSources VTK::FiltersCore VTK::CommonComputationalGeometry)

# CGAL: the real OFF meshes (the data extracted from libcgal-demo), Loop
# subdivision and isotropic remeshing, and their fallbacks when CGAL rejects a mesh.
shadekit_add_gtest(ShadeKitGeometryCGALTests
  SOURCES TestCGALGeometry.cxx
  LIBRARIES ShadeKit::Geometry ShadeKit::IOGeometry VTK::FiltersSources VTK::FiltersCore VTK::CommonDataModel)
target_compile_definitions(ShadeKitGeometryCGALTests PRIVATE
  SHADEKIT_EXTERNAL_DATA_DIR="${SHADEKIT_EXTERNAL_DATA_DIR}")

# The VTK-free normals core on plain arrays: counts, flips, splits and the exact collinearity
# test, without a vtkPolyData.
shadekit_add_gtest(ShadeKitNormalsCoreTests
  SOURCES TestNormalsCore.cxx
  LIBRARIES ShadeKit::Geometry)

# Isosurfaces of sampled spheres, spheroids and labelled balls against the analytic surfaces
# (volume, area, distance, normals, convergence as the voxels halve) for flying edges, marching
# cubes and CGAL's mesher; the direction matrix, smoothing, gradient normals and bad input.
shadekit_add_gtest(ShadeKitImageIsosurfaceTests
  SOURCES TestImageIsosurface.cxx
  LIBRARIES ShadeKit::Geometry VTK::CommonDataModel VTK::CommonCore)

# Projected texture coordinates (planar, cylindrical, spherical) against the analytic angles,
# the seam and the poles, beside VTK's own sphere mapping.
shadekit_add_gtest(ShadeKitTextureCoordinatesTests
  SOURCES TestTextureCoordinates.cxx
  LIBRARIES ShadeKit::Geometry VTK::FiltersSources VTK::FiltersCore VTK::FiltersTexture)
