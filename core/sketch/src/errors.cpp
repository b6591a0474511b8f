#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

std::string_view reason_name(UncompletableDrawing::Reason reason) {
  using R = UncompletableDrawing::Reason;
  switch (reason) {
    case R::open_segment: return "open_segment";
    case R::cusp_in_outer_region: return "cusp_in_outer_region";
    case R::tee_in_outer_region: return "tee_in_outer_region";
    case R::clockwise_outline: return "clockwise_outline";
    case R::tee_from_surface_side: return "tee_from_surface_side";
    case R::no_valid_pairing: return "no_valid_pairing";
  }
  return "unknown";
}

}  // namespace inkshape::core
