// Must not compile: sources never see each other.
#include "inkshape/host/hidapi/hid_pen_source.h"
