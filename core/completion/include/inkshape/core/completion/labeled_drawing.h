#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "inkshape/core/completion/contour_junctions.h"
#include "inkshape/core/completion/hidden_contour.h"

namespace inkshape::core {

enum class VertexKind { tee, visible_cusp, hidden_cusp, loop };

/// A vertex of the complete drawing: a T-junction, a visible or hidden cusp, or the one point of a
/// closed contour that has none (docs/contour_labels.md §1.1).
struct DrawingVertex {
  VertexKind kind = VertexKind::loop;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
};

/// A contour piece between two vertices, oriented so the surface lies on its left (as the user
/// sees it), with its Huffman depth label (the number of surface layers in front of it).
struct DrawingEdge {
  std::vector<Eigen::Vector2d> points;
  int label = 0;
  bool hidden = false;
  int from = -1, to = -1;  // vertices
  int next = -1;           // the edge that continues the same contour at `to`
};

/// The completed, labeled drawing (seed §3.4.4): the input of the paneling construction.
struct LabeledDrawing {
  std::vector<DrawingVertex> vertices;
  std::vector<DrawingEdge> edges;
};

/// Gluing and labeling (seed §3.4.4, Figure 3.17): splits visible contours at the tees that end on
/// them, adds the hidden contours (with their hidden cusps) and links every edge to the one that
/// continues its contour. Visible edges get 0; hidden pieces keep the labels of their completion
/// (tee-tee and tee-hidden cusp 2, cusp-cusp and cusp-hidden cusp 1), which are exact because
/// Rules 4 and 5 leave no crossings but the tees. Every endpoint must be in exactly one contour;
/// throws InvalidInput otherwise.
LabeledDrawing label_drawing(const ContourJunctions& junctions, const std::vector<HiddenContour>& hidden);

}  // namespace inkshape::core
