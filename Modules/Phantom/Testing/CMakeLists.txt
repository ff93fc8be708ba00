# The closed-form phantom against brute force (fine sampling of densities and surfaces,
# numerical integration) and closed forms (spheres, spheroids); its edge cases (tangent rays,
# zero-length and missing rays, points at centres and on axes).
shadekit_add_gtest(ShadeKitPhantomTests
  SOURCES TestSheppLoganPhantom.cxx TestShadowReference.cxx
  LIBRARIES ShadeKit::Phantom)

# The source: voxel values against the phantom at the physical points of the index-to-physical
# mapping (anisotropic spacing, a rotated direction matrix), supersampling, bad settings.
shadekit_add_gtest(ShadeKitPhantomSourceTests
  SOURCES TestSheppLoganSource.cxx
  LIBRARIES ShadeKit::Phantom VTK::CommonDataModel VTK::CommonCore)
