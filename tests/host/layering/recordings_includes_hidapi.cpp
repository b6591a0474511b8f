// Must not compile: a recording is played without the device library.
#include "inkshape/host/hidapi/hid_pen_source.h"
