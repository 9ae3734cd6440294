#pragma once
// Dynamic stabilisation (DS) after Tsuruta, Khayyer & Gotoh, "A short note on
// dynamic stabilization of moving particle semi-implicit method", Computers &
// Fluids 82 (2013) 158-164: a repulsion between particles that come too close,
// in the form of an extra pressure gradient, so it is pair-antisymmetric and
// conserves momentum, and "dynamic": it acts only on pairs that are closer than
// d_DS and still approaching, with a strength set by how fast they approach.
//
// Implemented, for a fluid particle i and each neighbour j carrying pressure
// (fluid or wall; dummies take no part), r_ij = x_j - x_i, r = |r_ij|,
// u_ij = u_j - u_i, after the pressure correction of the step:
//   active pair:      0 < r < d_DS = alpha_DS l0   and   U_ij = -u_ij . r_ij / r > 0
//   DS pressure:      dP_ij = rho U_ij^2 / 2        (zero for inactive pairs)
//   DS gradient:      <grad P^DS>_i = d/n0 sum_j dP_ij / r^2 r_ij w(r)
//   correction:       u_i += -dt/rho <grad P^DS>_i,   x_i += dt (that change)
// with w, n0 and re of the number-density kernel (numberDensityRadius) and
// d = 2. No overshoot: a pair's push is capped at what stops its approach,
// |du_i| <= U_ij / 2 for a fluid pair (each particle takes half) and
// |du_i| <= U_ij against a wall, so DS never reverses a pair (which would
// add energy). Uncapped, a pair at r << l0 gets du/U ~ (U dt / r) w / n0 >> 1:
// in Zhou's dam break (validation/schemes, case C) that threw particles
// through the wall and made the pressure equation fail (NaN) at the impact.
// The cap is this project's safeguard, not part of the paper.
// dP_ij = dP_ji, so the pair terms of i and j are equal and opposite:
// the momentum of two fluid particles is conserved to round-off; against a
// wall (which does not move) the fluid particle alone is pushed back, as the
// pressure gradient does. A lattice at rest, separating pairs and pairs beyond
// d_DS get nothing. rho cancels: du_i = -(d dt / 2 n0) sum U_ij^2 w r_ij / r^2.
//
// Provenance. Taken from the paper (as cited by later work): the idea of a
// repulsive "DS pressure" between too-close, approaching pairs, applied as a
// pair-antisymmetric MPS pressure gradient to the velocities, with a distance
// threshold d_DS = alpha_DS l0. NOT confirmed against the paper's text (it was
// not available when this was written): the exact expression of dP_ij (here
// the dynamic pressure rho U^2 / 2 of the normal approach speed), the weight
// in the gradient (here the MPS weight and normalisation of the standard
// gradient), the default alpha_DS (here 0.9) and the point of the step where
// DS acts (here after the pressure correction, Jacobi-style from the corrected
// velocities). alpha_DS is the keyword `dynamicStabilisation { distance }`.
#include "mps/operators/Kernel.hpp"
#include "mps/stabilisation/Stabilisation.hpp"

#include <vector>

namespace mps {

struct DynamicStabilisationSettings {
    double distance = 0.9; // alpha_DS: d_DS / l0 [-]
};

class DynamicStabilisation : public Stabilisation {
public:
    DynamicStabilisation(double spacing, const Kernel& kernel, const DynamicStabilisationSettings& settings)
        : threshold_(settings.distance * spacing), kernel_(kernel) {}

    // The DS velocity change of every particle (zero for non-fluid ones) for
    // the current positions and velocities; returns the number of active pairs.
    std::size_t velocityChange(const Particles& particles, const NeighbourList& neighbours, double deltaT,
                               std::vector<Vector>& change) const;

    std::size_t afterPressureCorrection(Particles& particles, const NeighbourList& neighbours,
                                        double deltaT) override;

private:
    double threshold_; // d_DS [m]
    Kernel kernel_;
    std::vector<Vector> change_; // reused every step
};

} // namespace mps
