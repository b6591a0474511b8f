// Must not compile: the pen path does not know the trace formats.
#include "inkshape/host/recordings/recording.h"
