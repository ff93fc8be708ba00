#include "vtkShadeKitWeightedTranslucentPass.h"

#include "vtkObjectFactory.h"
#include "vtkShaderProgram.h"

vtkStandardNewMacro(vtkShadeKitWeightedTranslucentPass);

//------------------------------------------------------------------------------
bool vtkShadeKitWeightedTranslucentPass::PostReplaceShaderValues(std::string&, std::string&,
                                                                 std::string& fragmentShader, vtkAbstractMapper*,
                                                                 vtkProp*)
{
  // VTK's targets accumulate (c a w, prod(1 - a)) and sum(a w); its final pass divides.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::Impl",
                               "  float skNear = 1.0 - gl_FragCoord.z;\n"
                               "  float skWeight = clamp(1000.0 * skNear * skNear * skNear, 1.0, 1000.0);\n"
                               "  gl_FragData[0] = vec4(gl_FragData[0].rgb * gl_FragData[0].a * skWeight, "
                               "gl_FragData[0].a);\n"
                               "  gl_FragData[1].r = gl_FragData[0].a * skWeight;\n");
  return true;
}
