// Must not compile: opening tablets knows nothing of trace formats.
#include "inkshape/host/recordings/recording.h"
