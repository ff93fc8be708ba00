#include "vtkShadeKitShadowingPass.h"

// (Abstract: the interface between the mapper and shadow passes.)
