# The shadows against exact ones: the umbra of a sphere for each light kind and window shape, on
# opaque and translucent receivers; the penumbra of a disc light; the map sizes refused.
shadekit_add_gtest(ShadeKitShadowTests
  SOURCES TestShadowMapPass.cxx
  LIBRARIES ShadeKit::RenderingShadows ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    ShadeKit::Phantom VTK::FiltersSources VTK::RenderingCore
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
