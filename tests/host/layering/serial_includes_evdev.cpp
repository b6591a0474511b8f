// Must not compile: sources never see each other.
#include "inkshape/host/evdev/evdev_device.h"
