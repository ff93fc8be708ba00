shadekit_add_gtest(ShadeKitLightingTests
  SOURCES TestLightingFormulas.cxx TestLightingEquation.cxx
  LIBRARIES ShadeKit::Lighting)

# The same formulas compiled as GLSL and evaluated on the GPU (through the headless EGL window),
# against the C++ reference: the two cannot drift apart.
shadekit_add_gtest(ShadeKitLightingGPUTests
  SOURCES TestLightingFormulasOnGPU.cxx
  LIBRARIES ShadeKit::Lighting ShadeKit::RenderingEGL VTK::RenderingOpenGL2 OpenGL::OpenGL GLEW::GLEW
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
