// Must not compile: recordings do not know the serial link.
#include "inkshape/host/serial/serial_port.h"
