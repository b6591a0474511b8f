#pragma once

#include <array>
#include <vector>

#include "inkshape/core/completion/completability.h"
#include "inkshape/core/completion/contour_junctions.h"
#include "inkshape/core/completion/hidden_contour.h"
#include "inkshape/core/completion/hidden_cusp_table.h"
#include "inkshape/core/completion/labeled_drawing.h"
#include "inkshape/core/completion/pairing_search.h"
#include "inkshape/core/sketch/sketch.h"

namespace inkshape::core {

struct FiguralCompletionOptions {
  JunctionOptions junctions;
  CompletabilityOptions completability;
  HiddenContourOptions hidden;  // its energy.canvas_width_px is taken from the sketch
  PairingSearchOptions search;
  int alternatives = 3;    // configurations returned: the best and up to alternatives - 1 more (seed §3.8)
  int widen_attempts = 2;  // ours: when the beam finds no valid configuration, retry with it doubled
  const HiddenCuspTable* table = nullptr;  // nullptr: the bundled table
};

/// One complete configuration: the hidden contours and the labeled drawing they make.
struct CompletionConfiguration {
  std::vector<HiddenContour> hidden;
  double energy = 0;
  LabeledDrawing drawing;
};

struct FiguralCompletion {
  ContourJunctions junctions;
  std::vector<CompletionConfiguration> configurations;  // least energy first
  std::size_t candidate_pairs = 0;                      // pairs that passed orientation and Rules 1-4
  std::array<std::size_t, 7> rejected{};                // pairs (or, for rule 5, pairs of pairs) per PairRule
  std::size_t searched = 0;                             // complete configurations the beam found
  int beam_width = 0;                                   // the beam that found them
};

/// Figural completion (seed §3.4): junctions, the completability checks, every end/start pair
/// completed and checked (Rules 1-4) with its energy, Rule 5 between candidates, beam search, then
/// gluing and labels, keeping only configurations that pass the Huffman validator. Throws
/// UncompletableDrawing (naming the reason) when the drawing cannot be completed, InvalidInput for
/// degenerate strokes.
FiguralCompletion complete_figure(const Sketch& sketch, const FiguralCompletionOptions& options = {});

}  // namespace inkshape::core
