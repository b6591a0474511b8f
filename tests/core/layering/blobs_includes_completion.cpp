// Must not compile: blobs (seed chapter 4) do not see figural completion.
#include "inkshape/core/completion/figural_completion.h"
