#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "inkshape/core/hidden_cusp_table.h"

namespace inkshape::cusp_table {

/// The (x, y, theta) box a walk field covers, in walk steps; cells are one step wide.
struct WalkFieldGrid {
  int x_min = -160, x_max = 320, y_max = 240;  // y runs from -y_max to y_max
  int theta_bins = 64;
  friend bool operator==(const WalkFieldGrid&, const WalkFieldGrid&) = default;
};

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
class WalkField {
 public:
  WalkField(core::RandomWalkModel model, WalkFieldGrid grid);

  /// Simulates `walks` more walks from the random stream `seed` (a batch; batches with different
  /// seeds are independent), on `threads` threads.
  void simulate(std::uint64_t walks, std::uint64_t seed, int threads = 1);

  /// Smooths the histogram (a Gaussian of one cell, periodic in theta) for lookups; call after the
  /// last simulate() and before log_density().
  void prepare();
  /// log of the smoothed density at (x, y) steps with heading theta (trilinear); -inf outside the grid.
  double log_density(double x, double y, double theta) const;

  std::uint64_t walks() const { return walks_; }
  const core::RandomWalkModel& model() const { return model_; }
  const WalkFieldGrid& grid() const { return grid_; }

  /// The raw counts and walk total, for checkpoints.
  std::string serialize() const;
  /// Restores what serialize() wrote; false (and unchanged) when it does not fit this model and grid.
  bool restore(const std::string& bytes);

 private:
  std::size_t index(int ix, int iy, int it) const;

  core::RandomWalkModel model_;
  WalkFieldGrid grid_;
  int nx_, ny_;
  std::vector<std::uint32_t> counts_;
  std::vector<float> smooth_;
  std::uint64_t walks_ = 0;
};

}  // namespace inkshape::cusp_table
