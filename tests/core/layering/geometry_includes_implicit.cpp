// Must not compile: geometry sits below the implicit surfaces.
#include "inkshape/core/implicit/variational_implicit.h"
