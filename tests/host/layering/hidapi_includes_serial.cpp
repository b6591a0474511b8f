// Must not compile: sources never see each other.
#include "inkshape/host/serial/serial_pen_source.h"
