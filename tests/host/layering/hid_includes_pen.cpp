// Must not compile: the HID report language knows no pen path.
#include "inkshape/host/pen/normalizer.h"
