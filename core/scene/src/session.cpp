#include "inkshape/core/scene/session.h"

#include <chrono>
#include <type_traits>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

std::string operation_name(const Operation& op) {
  return std::visit([](const auto& o) { return std::string(std::decay_t<decltype(o)>::name); }, op);
}

Session::Session(SessionOptions options) : options_(std::move(options)) {
  state_.view.canvas = options_.canvas;
  // Blob meshes are sized in pixels of this canvas (BlobMeshOptions::pixel).
  if (options_.canvas.width > 0) options_.blobs.mesh.pixel = kCanvasWorldWidth / options_.canvas.width;
}

OperationResult Session::run(const Operation& operation, SessionState& s) const {
  OperationResult r;
  r.operation = operation_name(operation);
  const BlobModelling blobs{options_.blobs, options_.hierarchy, &silhouettes_};
  const ContourModelling contour{options_.canvas, options_.contour};
  std::visit(
      [&](const auto& o) {
        using T = std::decay_t<decltype(o)>;
        if constexpr (std::is_same_v<T, op::Undo> || std::is_same_v<T, op::Redo>) {
          // Handled by apply: they move between states instead of making one.
        } else if constexpr (requires { apply_operation(o, s, r); }) {
          apply_operation(o, s, r);
        } else if constexpr (requires { apply_operation(o, s, contour, r); }) {
          apply_operation(o, s, contour, r);
        } else {
          apply_operation(o, s, blobs, r);
        }
      },
      operation);
  return r;
}

OperationResult Session::apply(const Operation& operation) {
  const auto start = std::chrono::steady_clock::now();
  OperationResult r;
  if (std::holds_alternative<op::Undo>(operation)) {
    if (undo_.empty()) throw InvalidOperation("nothing to undo");
    redo_.push_back(std::move(state_));
    state_ = std::move(undo_.back());
    undo_.pop_back();
    r.operation = "undo";
  } else if (std::holds_alternative<op::Redo>(operation)) {
    if (redo_.empty()) throw InvalidOperation("nothing to redo");
    undo_.push_back(std::move(state_));
    state_ = std::move(redo_.back());
    redo_.pop_back();
    r.operation = "redo";
  } else {
    // Work on a copy (cheap: the parts' shapes are shared): a throw leaves the session as it was.
    SessionState next = state_;
    r = run(operation, next);
    undo_.push_back(std::move(state_));
    if (undo_.size() > options_.max_undo) undo_.erase(undo_.begin());
    redo_.clear();
    state_ = std::move(next);
  }
  log_.push_back(operation);
  r.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace inkshape::core
