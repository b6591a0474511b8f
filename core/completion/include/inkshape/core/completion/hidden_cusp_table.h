#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace inkshape::core {

/// The random-walk model a hidden-cusp table was computed with (seed §3.4.3): C¹ walks of unit
/// steps whose heading changes by a Gaussian of deviation `sigma` per step, stopped after an
/// exponentially distributed number of steps of mean `mean_steps`; one step is `step_px` canvas
/// pixels, which is what makes tables at several scales mean something (§3.4.5, Figure 3.19).
struct RandomWalkModel {
  double step_px = 3.0;
  double sigma = 0.15;
  double mean_steps = 60.0;
  friend bool operator==(const RandomWalkModel&, const RandomWalkModel&) = default;
};

/// One cell of the table, in the normalized frame of a tee/cusp pair: tee at the origin heading +x,
/// cusp on the unit circle, the frame turned like the canvas (+y is the user's right of +x, the
/// canvas's y pointing down). (x, y) is the hidden cusp, theta the heading both walks arrive with,
/// log_p the log of the (unnormalized) meeting density there. Entries are for a hidden branch that
/// leaves the visible cusp toward +y of the cusp's heading; the other side is the mirror image.
struct HiddenCuspEntry {
  float x = 0, y = 0, theta = 0, log_p = 0;
};

/// A hidden cusp in canvas pixels: where it lies and the heading the hidden contour from the visible
/// cusp (and the walk from the tee) arrives with.
struct HiddenCusp {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

/// The side of the visible cusp's completion direction (as the user sees the canvas) the hidden
/// branch lies on; Rule 2 of seed §3.4.3 fixes it from the drawing's orientation.
enum class BranchSide { left, right };

/// Precomputed hidden-cusp locations for tee/cusp pairs (seed §3.4.3, Figure 3.14 right): for a
/// cusp at angle alpha on the unit circle heading phi, the point where the random walks from the
/// tee and from the cusp most likely meet with the same heading. One table per scale (the pair's
/// distance in walk steps), the remedy of §6.2.1 for the seed's scale-invariance assumption.
class HiddenCuspTable {
 public:
  HiddenCuspTable() = default;
  /// entries[(scale * alpha_bins + a) * phi_bins + p]; alpha = 2 pi a / alpha_bins, same for phi;
  /// scales_steps ascending. Throws InvalidInput when the sizes do not agree.
  HiddenCuspTable(RandomWalkModel model, int alpha_bins, int phi_bins, std::vector<double> scales_steps,
                  std::vector<HiddenCuspEntry> entries, unsigned long long walks);

  /// The table that ships with inkshape (core/completion/data/hidden_cusp_table.inc, made by inkshape-cusp-table).
  static HiddenCuspTable bundled();
  /// Reads the text format written by to_text(). Throws InvalidInput naming what is wrong.
  static HiddenCuspTable parse(std::string_view text);
  /// The table as text: comma-separated numbers with // comments, so the same file is data for
  /// parse() and an initializer the build compiles into the library.
  std::string to_text() const;

  /// Bilinear (periodic) interpolation in (alpha, phi) and linear in log(scale) between the two
  /// nearest scales, clamped at the ends; in the normalized frame. Throws InvalidOperation for an
  /// empty table.
  HiddenCuspEntry normalized(double alpha, double phi, double scale_steps) const;

  /// The hidden cusp of a tee at `tee` whose completion leaves along `tee_direction` and a visible
  /// cusp at `cusp` whose completion leaves along `cusp_direction` (Figure 3.11) with its hidden
  /// branch on `side` of it, in canvas pixels: the pair is rotated, translated and scaled into the
  /// table's frame (mirrored for a left branch) and the result mapped back. Throws InvalidInput
  /// when the tee and the cusp coincide, InvalidOperation for an empty table.
  HiddenCusp locate(const Eigen::Vector2d& tee, const Eigen::Vector2d& tee_direction, const Eigen::Vector2d& cusp,
                    const Eigen::Vector2d& cusp_direction, BranchSide side) const;

  const RandomWalkModel& model() const { return model_; }
  int alpha_bins() const { return alpha_bins_; }
  int phi_bins() const { return phi_bins_; }
  const std::vector<double>& scales_steps() const { return scales_; }
  const std::vector<HiddenCuspEntry>& entries() const { return entries_; }
  unsigned long long walks() const { return walks_; }
  bool empty() const { return entries_.empty(); }

 private:
  const HiddenCuspEntry& at(std::size_t scale, int a, int p) const;
  HiddenCuspEntry bilinear(std::size_t scale, double alpha, double phi) const;

  RandomWalkModel model_;
  int alpha_bins_ = 0, phi_bins_ = 0;
  std::vector<double> scales_;
  std::vector<HiddenCuspEntry> entries_;
  unsigned long long walks_ = 0;
};

}  // namespace inkshape::core
