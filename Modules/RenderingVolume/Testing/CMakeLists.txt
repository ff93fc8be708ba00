# The VTK-free ray caster against analytic volumes: a ball's projections and line integrals, a
# slab's opacity correction, spacing and orientation, a sphere's isosurface, the exact
# accelerations, thread and jitter determinism, shading against the lighting core, shadows and
# the phase function, pre-integration, and bad input.
shadekit_add_gtest(ShadeKitVolumeRayCasterTests
  SOURCES TestVolumeRayCaster.cxx
  LIBRARIES ShadeKit::RenderingVolume ShadeKit::Lighting VTK::CommonCore)

# The mapper in a VTK pipeline (headless EGL): its pixels are the ray caster's image over the
# window, rays end at opaque meshes, the isosurface writes its depth, bad input is an error.
shadekit_add_gtest(ShadeKitVolumeMapperTests
  SOURCES TestVolumeRayCastMapper.cxx
  LIBRARIES ShadeKit::RenderingVolume ShadeKit::RenderingEGL VTK::RenderingOpenGL2 VTK::RenderingVolume
    VTK::FiltersSources VTK::RenderingCore VTK::CommonDataModel
  AUTOINIT ShadeKit::RenderingEGL VTK::RenderingOpenGL2)
