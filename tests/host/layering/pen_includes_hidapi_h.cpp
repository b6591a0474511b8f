// Must not compile: only the hidapi source includes hidapi.h.
#include "hidapi.h"
