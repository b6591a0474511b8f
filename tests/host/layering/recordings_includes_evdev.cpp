// Must compile: the control case, an include the rule allows (an evdev recording is translated by evdev).
#include "inkshape/host/evdev/evdev_reports.h"
#include "inkshape/host/pen/pen_pipeline.h"
