#pragma once

#include <array>
#include <vector>

#include "inkshape/core/completion/completability.h"
#include "inkshape/core/completion/contour_junctions.h"
#include "inkshape/core/completion/hidden_contour.h"
#include "inkshape/core/completion/hidden_cusp_table.h"
#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/completion/pairing_search.h"
#include "inkshape/core/completion/stroke_cleanup.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

struct FiguralCompletionOptions {
  StrokeCleanupOptions cleanup;  // hand-drawn strokes made what the seed's snapping implies (§3.4.2)
  JunctionOptions junctions;
  CompletabilityOptions completability;
  HiddenContourOptions hidden;  // its energy.canvas_width_px is taken from the sketch
  PairingSearchOptions search;
  int alternatives = 3;    // configurations returned: the best and up to alternatives - 1 more (seed §3.8)
  int widen_attempts = 2;  // ours: when the beam finds no valid configuration, retry with it doubled
  /// Ours: when no configuration is valid, the pairs are completed again with each end's direction
  /// turned by up to this (radians), the uncertainty of a hand-drawn end (docs/contour_labels.md §3.4).
  double direction_tolerance = 0.14;
  const HiddenCuspTable* table = nullptr;  // nullptr: the bundled table
};

/// One complete configuration: the hidden contours and the labeled drawing they make.
struct CompletionConfiguration {
  std::vector<HiddenContour> hidden;
  double energy = 0;
  LabeledDrawing drawing;
};

struct FiguralCompletion {
  StrokeCleanup cleanup;       // the strokes completion read, and what the cleanup changed
  ContourJunctions junctions;  // its chains name the input strokes they were made from
  std::vector<CompletionConfiguration> configurations;  // least energy first
  std::size_t candidate_pairs = 0;                      // pairs that passed orientation and Rules 1-4
  std::array<std::size_t, 7> rejected{};                // pairs (or, for rule 5, pairs of pairs) per PairRule
  std::size_t searched = 0;                             // complete configurations the beam found
  int beam_width = 0;                                   // the beam that found them
};

/// Figural completion (seed §3.4): the strokes cleaned up (docs/contour_labels.md §3), junctions,
/// the completability checks, every end/start pair completed and checked (Rules 1-4) with its
/// energy, Rule 5 between candidates, beam search, then gluing and labels, keeping only
/// configurations that pass the Huffman validator; when none does, once more with the ends'
/// directions as uncertain as a hand's (direction_tolerance). Throws UncompletableDrawing (naming
/// the reason) when the drawing cannot be completed, InvalidInput for degenerate strokes.
FiguralCompletion complete_figure(const Sketch& sketch, const FiguralCompletionOptions& options = {});

}  // namespace inkshape::core
