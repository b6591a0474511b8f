#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace inkshape::core {

/// The core's exceptions: every `throw` in core/ is one of these, and every function that throws
/// names which in its `///` line (docs/architecture.md, "Errors").
/// InvalidInput: a document or stroke that cannot be used (malformed JSON, too few points, ...).
class InvalidInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// InvalidOperation: an operation that the scene cannot carry out as asked (a part that does not
/// exist, a merge of a part with itself, an over-sketch far from every silhouette, nothing to undo).
/// The scene is left exactly as it was.
class InvalidOperation : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// NumericalFailure: a fit or solve that is singular or ill-conditioned for the data given (all
/// constraints in one plane, coincident points). The scene is left exactly as it was.
class NumericalFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// UncompletableDrawing: a contour drawing that no good surface can produce (seed §3.4.6,
/// Figure 3.2), or one for which figural completion finds no consistent configuration; `reason()`
/// says which, the message says where.
class UncompletableDrawing : public InvalidInput {
 public:
  enum class Reason {
    open_segment,
    cusp_in_outer_region,
    tee_in_outer_region,
    clockwise_outline,
    tee_from_surface_side,
    no_valid_pairing
  };
  UncompletableDrawing(Reason reason, const std::string& message) : InvalidInput(message), reason_(reason) {}
  Reason reason() const { return reason_; }

 private:
  Reason reason_;
};

/// The reason as reports and `--json` output spell it ("open_segment", "clockwise_outline", ...).
std::string_view reason_name(UncompletableDrawing::Reason reason);

/// ExportFailure: a mesh writer (OpenMesh, tinygltf) could not serialize the scene. The scene is
/// unchanged; nothing was written.
class ExportFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace inkshape::core
