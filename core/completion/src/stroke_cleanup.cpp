#include "inkshape/core/completion/stroke_cleanup.h"

#include <algorithm>
#include <cmath>

#include "inkshape/core/sketch/errors.h"

namespace inkshape::core {

namespace {

std::string stroke_names(const std::vector<int>& sources) {
  std::string s = sources.size() == 1 ? "stroke " : "strokes ";
  for (std::size_t i = 0; i < sources.size(); ++i) s += (i ? "+" : "") + std::to_string(sources[i]);
  return s;
}

/// The input strokes as cleanup strokes: checked, consecutive repeats dropped, loops as given
/// marked closed. Throws InvalidInput (see clean_contour_strokes).
std::vector<CleanStroke> read_strokes(const Sketch& sketch, const StrokeCleanupOptions& o) {
  std::vector<CleanStroke> out;
  double total = 0;
  for (std::size_t s = 0; s < sketch.strokes.size(); ++s) {
    CleanStroke c;
    c.sources = {static_cast<int>(s)};
    const auto& points = sketch.strokes[s].points;
    for (std::size_t k = 0; k < points.size(); ++k) {
      const StrokePoint& p = points[k];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.pressure) || !std::isfinite(p.t))
        throw InvalidInput("strokes[" + std::to_string(s) + "]: point " + std::to_string(k) + " is not a finite number");
      if (!c.points.empty() && position(p) == position(c.points.back())) continue;
      c.points.push_back(p);
    }
    if (c.points.size() < 2) throw InvalidInput("strokes[" + std::to_string(s) + "]: fewer than 2 distinct points");
    total += stroke_length(c);
    if (c.points.size() > 3 && (position(c.points.front()) - position(c.points.back())).norm() <= o.closed_px) {
      c.points.pop_back();
      c.closed = true;
    }
    out.push_back(std::move(c));
  }
  if (total > o.max_length_px)
    throw InvalidInput("the drawing's strokes are " + std::to_string(std::lround(total)) + " px long; at most " +
                       std::to_string(std::lround(o.max_length_px)) + " px can be completed");
  return out;
}

/// A snap the user can see: an end moved by a pixel or more (an exact drawing's tee lands a fraction
/// of a pixel off its contour).
bool visible(const TeeSnap& s) { return s.trimmed_px >= 1 || s.extended_px >= 1; }

bool involves(const std::vector<int>& sources, int stroke) {
  return stroke < 0 || std::find(sources.begin(), sources.end(), stroke) != sources.end();
}

}  // namespace

bool StrokeCleanup::changed() const { return !joins.empty() || std::any_of(snaps.begin(), snaps.end(), visible); }

std::string describe(const StrokeCleanup& c, int stroke) {
  std::string s;
  auto add = [&](const std::string& part) { s += (s.empty() ? "" : "; ") + part; };
  for (const StrokeJoin& j : c.joins)
    if (involves(j.from, stroke) || involves(j.to, stroke))
      add(j.closed ? "closed " + stroke_names(j.from) : stroke_names(j.to) + " continues " + stroke_names(j.from));
  const auto n = std::count_if(c.snaps.begin(), c.snaps.end(),
                               [&](const TeeSnap& t) { return visible(t) && involves(t.stroke, stroke); });
  if (n > 0) add(std::to_string(n) + (n == 1 ? " end" : " ends") + " snapped onto the contour met");
  return s;
}

// docs/contour_labels.md §3.
StrokeCleanup clean_contour_strokes(const Sketch& sketch, const StrokeCleanupOptions& o) {
  std::vector<CleanStroke> strokes = read_strokes(sketch, o);
  StrokeCleanup out;
  out.sketch = sketch;
  if (o.enabled) {
    for (CleanStroke& c : strokes) c.points = smooth_stroke(c.points, c.closed, o.smoothing);
    out.joins = join_strokes(strokes, o.joins);
    for (CleanStroke& c : strokes) c.points = resample_evenly(c.points, c.closed, o.smoothing.spacing_px);
    out.snaps = snap_tee_ends(strokes, o.snapping);
  }
  out.sketch.strokes.clear();
  for (const CleanStroke& c : strokes) {
    Stroke st;
    st.points = c.points;
    if (c.closed) st.points.push_back(c.points.front());
    for (int s : c.sources) {
      st.has_pressure = st.has_pressure || sketch.strokes[static_cast<std::size_t>(s)].has_pressure;
      st.has_time = st.has_time || sketch.strokes[static_cast<std::size_t>(s)].has_time;
    }
    out.sketch.strokes.push_back(std::move(st));
    out.sources.push_back(c.sources);
  }
  return out;
}

}  // namespace inkshape::core
