// Must not compile: the pen path is the same for every source and knows none of them.
#include "inkshape/host/evdev/evdev_pen_source.h"
