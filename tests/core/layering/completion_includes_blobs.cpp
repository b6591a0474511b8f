// Must not compile: completion (seed §3.4) is a sibling of blobs, not above it
// (docs/architecture.md, "Core").
#include "inkshape/core/blobs/blob.h"
