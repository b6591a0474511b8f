// Must not compile: evdev does not know the trace formats (recordings sees evdev, not back).
#include "inkshape/host/recordings/evdev_recording.h"
