#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace inkshape::core {

/// The pairing problem of figural completion (seed §3.4.3): endpoints to pair up, the candidate
/// pairs that passed the per-pair checks with their energies, and which candidates cannot be in one
/// configuration together (Rule 5: their hidden contours cross).
struct PairingProblem {
  std::size_t endpoints = 0;
  std::vector<std::pair<int, int>> pairs;
  std::vector<double> energies;
  std::vector<std::vector<char>> conflicts;  // conflicts[i][j] != 0: candidates i and j cross
};

struct PairingSearchOptions {
  int beam_width = 3;  // m of Figure 3.15
};

/// A complete configuration: every endpoint in exactly one pair (indices into PairingProblem::pairs,
/// ascending), with the configuration's energy.
struct Pairing {
  std::vector<int> pairs;
  double energy = 0;
};

/// Beam search over pairings (seed §3.4.3, Figure 3.15): from each node only the m available pairs
/// of least energy are expanded, each child removing the pairs that share an endpoint with its
/// pair or cross its contour. Energies add along a path: they are minus log-likelihoods, so the
/// seed's product of likelihoods is their sum (its "product of energies" would make every
/// configuration with one straight, zero-energy completion cost nothing). Ours: a child after which
/// some endpoint has no partner left is not expanded (it cannot complete). Returns every distinct
/// complete configuration found, least energy first; none when the beam finds none. Throws
/// InvalidInput for a malformed problem (sizes that differ, a pair naming a bad endpoint) or a
/// beam narrower than 1.
std::vector<Pairing> search_pairings(const PairingProblem& problem, const PairingSearchOptions& options = {});

}  // namespace inkshape::core
