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

}  // namespace inkshape::core
