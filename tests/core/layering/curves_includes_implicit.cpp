// Must not compile: multi-view curves (seed ch. 5) build their cylinder's mesh from geometry alone;
// it becomes an implicit surface in scene/, which sees both (docs/architecture.md, "Core").
#include "inkshape/core/implicit/variational_implicit.h"
