// Must not compile: opening tablets knows nothing of the daemon.
#include "inkshape/host/daemon/daemon.h"
