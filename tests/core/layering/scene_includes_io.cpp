// Must not compile: the scene does not know its file formats.
#include "inkshape/core/io/scene_export.h"
