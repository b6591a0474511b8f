#pragma once

#include <vector>

#include <Eigen/Core>

namespace inkshape::core {

/// The signed area of a closed polygon (positive when counter-clockwise in a
/// y-up frame).
double signed_area(const std::vector<Eigen::Vector2d>& polygon);

/// The length of an open polyline.
double polyline_length(const std::vector<Eigen::Vector2d>& polyline);

/// Igarashi's resampling (seed §4.3.1): a point closer than `spacing` to the last kept point is
/// dropped. Segments longer than twice the spacing are subdivided (sparse documents). Used for
/// blob contours (§4.3.1), contour drawings (§3.4.1) and guidance strokes (§4.3.3).
std::vector<Eigen::Vector2d> resample_polyline(const std::vector<Eigen::Vector2d>& points, double spacing);

/// The seed's width of a closed contour (§4.3.1): the axis joins the two points farthest apart;
/// the width is the distance from the axis's midpoint to the nearest crossing of the contour by
/// the perpendicular through it (for a disc: its radius). We take the mean of the nearest crossing
/// on each side, which is the seed's value for symmetric shapes and does not collapse when the
/// midpoint lies on the contour; it is at least 2 % of the axis length.
double contour_width(const std::vector<Eigen::Vector2d>& contour);

}  // namespace inkshape::core
