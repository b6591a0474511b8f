// Must not compile: multi-view curves (seed ch. 5) and contour surfaces (ch. 3) are separate
// systems (docs/architecture.md, "Core").
#include "inkshape/core/contour/contour_surface.h"
