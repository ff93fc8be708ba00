// vtkShadeKitShadingPredictor: the error model behind SetShadingModelToAuto().
#include "vtkShadeKitShadingPredictor.h"

#include <gtest/gtest.h>

using vtkShadeKitGLSL::vec3;
using Shading = vtkShadeKitShadingPredictor::Shading;

namespace
{
vtkShadeKitMaterial Shiny(double shininess)
{
  vtkShadeKitMaterial m;
  m.Diffuse = vec3(0.7, 0.4, 0.2);
  m.Specular = vec3(0.5);
  m.Shininess = shininess;
  m.Model = vtkShadeKitMaterial::Reflection::Phong;
  return m;
}

std::vector<vtkShadeKitLight> OneLight()
{
  vtkShadeKitLight l;
  l.Diffuse = vec3(0.9);
  l.Specular = vec3(1.0);
  return { l };
}
} // namespace

TEST(ShadingPredictor, ErrorsFallWithTheTessellationAndRiseWithTheShininess)
{
  for (double delta : { 0.4, 0.2, 0.1, 0.05 })
  {
    const auto e = vtkShadeKitShadingPredictor::PredictErrors(Shiny(30), OneLight(), delta);
    EXPECT_GT(e[0], e[1]) << "constant is worse than flat";
    EXPECT_GT(e[1], e[2]) << "flat is worse than Gouraud";
    EXPECT_GT(e[2], e[3]) << "Gouraud is worse than Phong";
    EXPECT_EQ(e[3], 0.0) << "no silhouette term without a screen size";
    const auto finer = vtkShadeKitShadingPredictor::PredictErrors(Shiny(30), OneLight(), delta / 2);
    EXPECT_LT(finer[2], e[2]) << "a finer mesh, a smaller Gouraud error";
  }
  EXPECT_GT(vtkShadeKitShadingPredictor::PredictErrors(Shiny(300), OneLight(), 0.1)[2],
            vtkShadeKitShadingPredictor::PredictErrors(Shiny(3), OneLight(), 0.1)[2])
    << "a sharper highlight, more for Gouraud to miss";
  // Unlit, every model draws the same: no error to predict. No specular (Lambert): Gouraud's
  // error is the diffuse interpolation's alone, second order in the normal deviation.
  EXPECT_EQ(vtkShadeKitShadingPredictor::PredictErrors(Shiny(30), {}, 0.3)[0], 0.0);
  auto matte = Shiny(30);
  matte.Model = vtkShadeKitMaterial::Reflection::Lambert;
  const double coarse = vtkShadeKitShadingPredictor::PredictErrors(matte, OneLight(), 0.2)[2];
  const double fine = vtkShadeKitShadingPredictor::PredictErrors(matte, OneLight(), 0.1)[2];
  EXPECT_NEAR(coarse / fine, 4.0, 1e-9);
}

TEST(ShadingPredictor, TheSilhouetteIsAFloorForEveryModel)
{
  // 100 pixels across, faces 0.2 radians apart: the polygon outline is off by r (1 - cos 0.1).
  const auto e = vtkShadeKitShadingPredictor::PredictErrors(Shiny(30), OneLight(), 0.2, 50, 0.04);
  const double silhouette = vtkShadeKitShadingPredictor::SilhouetteError(0.2, 50, 0.04 + 0.3 * 0.63);
  EXPECT_GT(silhouette, 0.0);
  EXPECT_DOUBLE_EQ(e[3], silhouette);
  for (int k = 0; k < 3; ++k)
  {
    EXPECT_GE(e[k], silhouette);
  }
  EXPECT_LT(vtkShadeKitShadingPredictor::SilhouetteError(0.05, 50, 0.2), silhouette) << "finer, smaller";
}

TEST(ShadingPredictor, ChoosesTheCheapestWithinTheBudget)
{
  const std::array<double, 4> e{ { 0.3, 0.05, 0.008, 0.002 } };
  EXPECT_EQ(vtkShadeKitShadingPredictor::Choose(e, 0.5), Shading::Constant);
  EXPECT_EQ(vtkShadeKitShadingPredictor::Choose(e, 0.01), Shading::Gouraud);
  EXPECT_EQ(vtkShadeKitShadingPredictor::Choose(e, 0.005), Shading::Phong);
  EXPECT_EQ(vtkShadeKitShadingPredictor::Choose(e, 0.001), Shading::Phong) << "nothing within: the most exact";
}
