// Must compile: the control case (the daemon sees the pen path and the protocol).
#include "inkshape/host/pen/pen_gestures.h"
#include "inkshape/protocol/protocol.h"
