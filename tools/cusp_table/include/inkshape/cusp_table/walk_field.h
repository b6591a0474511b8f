#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkshape/core/completion/hidden_cusp_table.h"

namespace inkshape::cusp_table {

/// The (x, y, theta) box a walk field covers, in walk steps; cells are one step wide.
struct WalkFieldGrid {
  int x_min = -160, x_max = 320, y_max = 240;  // y runs from -y_max to y_max
  int theta_bins = 64;
  /// The side of a walk is the sign of its lateral offset this many steps out (or at its end when it
  /// is shorter): near a cusp this is the side its hidden branch lies on (Rule 2 of seed §3.4.3).
  int side_steps = 8;
  friend bool operator==(const WalkFieldGrid&, const WalkFieldGrid&) = default;
};

/// Which walks a density describes: all of them, or only those that leave toward +y (each walk
/// counted as itself or as its mirror image, whichever leaves toward +y).
enum class WalkSet { all, positive_side };

/// The distribution of where a directional random walk from the origin heading +x ends, and with
/// which heading (seed §3.4.3): a histogram over (x, y, theta) filled by simulation. The seed fills
/// one such table per endpoint; since walks are invariant under rotation and translation, the
/// table of any endpoint is this one moved rigidly, so one field serves every tee/cusp pair.
///
/// Estimator (our choice, documented): the walk length is geometric (the discrete exponential with
/// the model's mean), so the end-point density equals the hazard 1/mean times the density of all
/// visited states; every step of every walk is counted, not only the last, which gives about
/// mean_steps times more samples per walk for the same expectation. Each state is also counted
/// mirrored (y, theta) -> (-y, -theta), a symmetry of the model.
///
/// Ours: a second histogram holds the walks that leave toward +y. A hidden branch must leave a
/// visible cusp on the surface side (Rule 2), and walks from the cusp that leave on the other side
/// are not hidden branches of this drawing: without them the meeting point is no longer pulled onto
/// the visible branch, where the two densities are largest but the completion breaks Rule 2.
class WalkField {
 public:
  WalkField(core::RandomWalkModel model, WalkFieldGrid grid);

  /// Simulates `walks` more walks from the random stream `seed` (a batch; batches with different
  /// seeds are independent), on `threads` threads.
  void simulate(std::uint64_t walks, std::uint64_t seed, int threads = 1);

  /// Smooths the histogram (a Gaussian of one cell, periodic in theta) for lookups; call after the
  /// last simulate() and before log_density().
  void prepare();
  /// log of the smoothed density of `set` at (x, y) steps with heading theta (trilinear); -inf
  /// outside the grid.
  double log_density(double x, double y, double theta, WalkSet set = WalkSet::all) const;

  std::uint64_t walks() const { return walks_; }
  const core::RandomWalkModel& model() const { return model_; }
  const WalkFieldGrid& grid() const { return grid_; }

  /// The raw counts and walk total, for checkpoints.
  std::string serialize() const;
  /// Restores what serialize() wrote; false (and unchanged) when it does not fit this model and grid.
  bool restore(const std::string& bytes);

 private:
  std::size_t index(int ix, int iy, int it) const;
  std::vector<float> smoothed_log(const std::vector<std::uint32_t>& counts) const;

  core::RandomWalkModel model_;
  WalkFieldGrid grid_;
  int nx_, ny_;
  std::vector<std::uint32_t> counts_, sided_counts_;
  std::vector<float> smooth_, sided_smooth_;
  std::uint64_t walks_ = 0;
};

}  // namespace inkshape::cusp_table
