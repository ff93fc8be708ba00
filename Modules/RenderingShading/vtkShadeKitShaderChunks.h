/**
 * @file vtkShadeKitShaderChunks.h
 * @brief The GLSL chunks of Modules/RenderingShading/glsl/, by file name without extension.
 */
#ifndef vtkShadeKitShaderChunks_h
#define vtkShadeKitShaderChunks_h

#include "ShadeKitRenderingShadingModule.h" // for the export macro

#include <string>

/** The text of chunk `name` (e.g. "blinn_specular"); throws std::out_of_range if none. */
SHADEKITRENDERINGSHADING_EXPORT const std::string& vtkShadeKitShaderChunk(const std::string& name);

#endif
