# The VTK-free ray caster against analytic volumes: a ball's projections and line integrals, a
# slab's opacity correction, spacing and orientation, a sphere's isosurface, the exact
# accelerations, thread and jitter determinism, shading against the lighting core, shadows and
# the phase function, pre-integration, and bad input.
shadekit_add_gtest(ShadeKitVolumeRayCasterTests
  SOURCES TestVolumeRayCaster.cxx
  LIBRARIES ShadeKit::RenderingVolume ShadeKit::Lighting VTK::CommonCore)
