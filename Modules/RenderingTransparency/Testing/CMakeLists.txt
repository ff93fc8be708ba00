# The exact pass against the composite computed on the CPU, for 2 to 16 layers drawn in any
# order; its limits (storage, layers per pixel) reported, never silent.
shadekit_add_gtest(ShadeKitTransparencyTests
  SOURCES TestSortedTranslucentPass.cxx TestTransparencyPredictor.cxx
  LIBRARIES ShadeKit::RenderingTransparency ShadeKit::RenderingShading ShadeKit::RenderingEGL VTK::RenderingOpenGL2
    VTK::FiltersSources VTK::RenderingCore
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
