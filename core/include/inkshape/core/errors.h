#pragma once

#include <stdexcept>
#include <string>

namespace inkshape::core {

/// The core's exceptions. Every core function documents which of these it throws.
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

}  // namespace inkshape::core
