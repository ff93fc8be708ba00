// vtkShadeKitShadowReference: the exact shadows' limits, by similar triangles and by symmetry.
#include "vtkShadeKitShadowReference.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(ShadowReference, TheUmbraOfASphereUnderASunIsItsProjection)
{
  const double centre[3] = { 0, 0, 2 };
  const double down[3] = { 0, 0, 1 }; // towards the light: straight up
  const double inside[3] = { 0.49, 0, 0 }, outside[3] = { 0.51, 0, 0 };
  EXPECT_TRUE(vtkShadeKitShadowReference::InSphereUmbra(inside, down, true, centre, 0.5));
  EXPECT_FALSE(vtkShadeKitShadowReference::InSphereUmbra(outside, down, true, centre, 0.5));
  // A point light between the sphere and the plane casts no shadow on it.
  const double low[3] = { 0, 0, 1 };
  EXPECT_FALSE(vtkShadeKitShadowReference::InSphereUmbra(inside, low, false, centre, 0.5));
  // A point light above it: the umbra grows, radius H tan(asin(r / (H - c))) on the plane.
  const double high[3] = { 0, 0, 4 };
  const double r = 4.0 * std::tan(std::asin(0.5 / 2.0));
  const double justIn[3] = { r - 1e-6, 0, 0 }, justOut[3] = { r + 1e-6, 0, 0 };
  EXPECT_TRUE(vtkShadeKitShadowReference::InSphereUmbra(justIn, high, false, centre, 0.5));
  EXPECT_FALSE(vtkShadeKitShadowReference::InSphereUmbra(justOut, high, false, centre, 0.5));
}

TEST(ShadowReference, ADiscLightPastAnEdgeGoesFromNoneToAllOverThePenumbra)
{
  // Light of radius 0.2 at x = -2, height 4; edge at x = 0, height 2: the hard shadow's edge at
  // x = 2, the penumbra 0.4 wide around it.
  const double a = 0.2, H = 4, h = 2;
  const double width = vtkShadeKitShadowReference::PenumbraWidth(a, H, h);
  EXPECT_DOUBLE_EQ(width, 0.4);
  EXPECT_DOUBLE_EQ(vtkShadeKitShadowReference::DiscPastEdge(2.0 - 0.5 * width - 1e-9, -2, a, H, h), 0.0);
  EXPECT_DOUBLE_EQ(vtkShadeKitShadowReference::DiscPastEdge(2.0 + 0.5 * width + 1e-9, -2, a, H, h), 1.0);
  EXPECT_NEAR(vtkShadeKitShadowReference::DiscPastEdge(2.0, -2, a, H, h), 0.5, 1e-12);
  // Symmetric about the middle, increasing through it.
  const double q = vtkShadeKitShadowReference::DiscPastEdge(2.05, -2, a, H, h);
  EXPECT_NEAR(q + vtkShadeKitShadowReference::DiscPastEdge(1.95, -2, a, H, h), 1.0, 1e-12);
  EXPECT_GT(q, 0.5);
}
