#pragma once

#include <string>
#include <vector>

#include "inkshape/core/contour/contour_surface.h"
#include "inkshape/core/scene/scene.h"
#include "inkshape/core/sketch/stroke.h"

namespace inkshape::core {

/// Adds a contour surface (world coordinates, build_contour_surface) as a root part whose frame sits
/// at its centre of mass, carrying the strokes and the alternative it was built from.
PartId add_contour_surface(Scene& scene, const ContourSurface& surface, std::vector<Stroke> strokes, std::string name);

}  // namespace inkshape::core
