#pragma once
// Particle number density <n>_i = sum_{j != i} w(r_ij), every kind of neighbour
// counted, and its first moment sum_j r_ij w(r_ij), which points into the
// neighbours' side: away from a free surface.
#include "mps/core/Particles.hpp"
#include "mps/neighbours/NeighbourList.hpp"

#include <vector>

namespace mps {

void numberDensity(const std::vector<Vector>& positions, const NeighbourList& neighbours,
                   double radius, std::vector<double>& result);

// sum_{j != i} r_ij w(r_ij) over every neighbour of particle i within radius [m]
Vector neighbourMoment(const std::vector<Vector>& positions, const NeighbourList& neighbours,
                       std::size_t i, double radius);

} // namespace mps
