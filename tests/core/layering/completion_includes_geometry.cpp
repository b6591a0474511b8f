// Must compile: the control case, an include the dependency rule allows.
#include "inkshape/core/geometry/plane.h"
#include "inkshape/core/sketch/sketch.h"
