#pragma once
// How the wall particles (the first layer behind a wall) get their pressure.
//   "solved" (Koshizuka & Oka 1996): each wall particle is an unknown of the
//       pressure equation with a row of its own, the fluid's source term
//       evaluated at the wall particle, and the free-surface condition where
//       it is dry.
//   "neumann": the wall particles are not unknowns. The wall imposes the
//       momentum balance of the fluid beside it, grad p . n = rho (g - a_w) . n,
//       a_w the wall's acceleration (Neumann condition). In the pressure
//       equation every fluid-wall pair takes the wall particle's pressure as
//       the fluid particle's own continued along that condition,
//           p_j = p_i + rho (g - a_j) . r_ij,
//       so the pair's term a_ij (p_i - p_j) = -a_ij rho (g - a_j) . r_ij is
//       known and moves to the right-hand side: the matrix stays symmetric,
//       with fluid rows only (the mirror-particle idea in its pairwise form).
//       After the solve each wall particle takes the fluid's pressure
//       extrapolated to it (Adami, Hu & Adams 2012, J. Comput. Phys. 231,
//       eq. 27, with the MPS weight w of the number-density radius):
//           p_w = sum_f w_wf (p_f + rho (g - a_w) . (x_w - x_f)) / sum_f w_wf,
//       zero where no fluid is near (a dry wall): the gradient, the probes
//       and the output read this value. It is not clamped at zero as the
//       fluid's is: a wall particle just above the water takes the surface
//       particles' pressure continued upward, below zero, which is what
//       keeps p_rgh level across the wall there. Clamped, the corner
//       particles beside the wall are pushed off it, and hydrostaticTank
//       with the still set (gradient consistentRgh, p_rgh, neumann,
//       relaxation 0.05) goes from 0.06 % noise and 0.20 l0 of drift over
//       20 s to 48.9 % and 24 l0 (measured 2026-12-21).
//       A hydrostatic column is an exact discrete solution next to a wall,
//       which "solved" is not (its wall rows hold the fluid's source, the
//       truncated wall stencil and p = 0 wherever a dry wall particle reads
//       as free surface).
#include "mps/schemes/Schemes.hpp"

namespace mps {

class SolvedWallPressure : public WallPressure {
public:
    bool solved() const override { return true; }
};

class NeumannWallPressure : public WallPressure {
public:
    NeumannWallPressure(double radius, double spacing) : radius_(radius), contact_(0.8 * spacing) {}
    bool solved() const override { return false; }
    void assign(const StepState& state, std::vector<double>& pressure) const override;
    std::size_t guard(Particles& particles, const NeighbourList& neighbours, double deltaT) const override;

private:
    double radius_;  // of the extrapolation's weight, the number-density re [m]
    double contact_; // fluid-wall particle distance below which an approach is stopped [m]
};

} // namespace mps
