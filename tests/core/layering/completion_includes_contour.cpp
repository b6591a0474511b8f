// Must not compile: figural completion (seed §3.4) is below the contour surface that uses it
// (docs/architecture.md, "Core").
#include "inkshape/core/contour/contour_surface.h"
