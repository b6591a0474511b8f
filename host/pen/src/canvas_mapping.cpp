#include "inkshape/host/pen/canvas_mapping.h"

#include <algorithm>

namespace inkshape::host {

CanvasMapping::CanvasMapping(const TabletArea& a, const core::Canvas& c) {
  const double cw = std::max(1, c.width), ch = std::max(1, c.height);
  const double aw = a.width > 0 ? a.width : cw, ah = a.height > 0 ? a.height : ch;
  scale_ = std::min(aw / cw, ah / ch);
  origin_x_ = a.x + (aw - cw * scale_) / 2;
  origin_y_ = a.y + (ah - ch * scale_) / 2;
}

void CanvasMapping::to_canvas(double tx, double ty, double& px, double& py) const {
  px = (tx - origin_x_) / scale_;
  py = (ty - origin_y_) / scale_;
}

void CanvasMapping::to_tablet(double px, double py, double& tx, double& ty) const {
  tx = origin_x_ + px * scale_;
  ty = origin_y_ + py * scale_;
}

}  // namespace inkshape::host
