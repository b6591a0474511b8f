// Must not compile: contour surfaces (seed §3.5-3.7) build on figural completion, not on blobs
// (docs/architecture.md, "Core").
#include "inkshape/core/blobs/blob.h"
