// Must not compile: the pen path does not know the daemon.
#include "inkshape/host/daemon/daemon.h"
