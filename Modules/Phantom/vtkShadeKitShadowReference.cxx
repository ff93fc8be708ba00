#include "vtkShadeKitShadowReference.h"

#include <algorithm>
#include <cmath>

bool vtkShadeKitShadowReference::InSphereUmbra(const double p[3], const double light[3], bool directional,
                                               const double centre[3], double radius)
{
  double d[3];
  double reach = HUGE_VAL;
  for (int k = 0; k < 3; ++k)
  {
    d[k] = directional ? light[k] : light[k] - p[k];
  }
  const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(length > 0))
  {
    return false;
  }
  if (!directional)
  {
    reach = length;
  }
  double m[3];
  for (int k = 0; k < 3; ++k)
  {
    d[k] /= length;
    m[k] = p[k] - centre[k];
  }
  const double b = m[0] * d[0] + m[1] * d[1] + m[2] * d[2];
  const double c = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] - radius * radius;
  const double disc = b * b - c;
  if (disc < 0)
  {
    return false;
  }
  const double t = -b - std::sqrt(disc); // the nearer crossing
  return t > 0 && t < reach;
}

double vtkShadeKitShadowReference::DiscPastEdge(double x, double lightX, double radius, double lightHeight,
                                                double edgeHeight, double edgeX)
{
  // The line from the receiver point through the edge meets the light's plane at xL: the light
  // beyond it (q > xL) is seen.
  const double xL = x + (edgeX - x) * lightHeight / edgeHeight;
  const double u = std::clamp((xL - lightX) / radius, -1.0, 1.0);
  return (std::acos(u) - u * std::sqrt(1.0 - u * u)) / M_PI;
}

double vtkShadeKitShadowReference::PenumbraWidth(double radius, double lightHeight, double edgeHeight)
{
  return 2.0 * radius * edgeHeight / (lightHeight - edgeHeight);
}
