#pragma once
// "consistent": the corrected gradient of the pressure's own differences,
// with the kernel of the number density's gradient,
//   C_i = [ sum_j g(r_ij) r_ij r_ij^T / r_ij^2 ]^-1,
//   <grad p>_i = C_i sum_j (p_j - p_i) / r_ij^2 r_ij g(r_ij),   g(r) = re / r = -r w'(r),
// over fluid and wall neighbours within re (the number-density radius).
//
// Exact for linear fields on any arrangement (like "corrected", Randles &
// Libersky 1996, Khayyer & Gotoh 2011), but with the reference p_i, not the
// neighbourhood's minimum: the minimum adds (p_i - p^_i) C_i sum r w / r^2,
// a pair repulsion that is zero only where the neighbourhood is symmetric.
// At a free surface or a wall it is not, and the repulsion pushes the
// surface layer about whatever the pressure; on a square lattice any pair
// repulsion is unstable to shear (a repulsive crystal prefers hexagonal
// packing), so a tank at rest never settles (validation/schemes: standard
// and corrected particles drift 13-15 l0 in 10 s).
//
// Why g = re/r rather than the MPS weight w = re/r - 1: the pressure
// equation's source is the number density's deviation, whose response to a
// displacement xi is dn_i = sum_j w'(r_ij) e_ij . (xi_j - xi_i). A
// correction -dt^2/rho <grad p> then changes n by a factor kappa(k) per
// Fourier mode k (gamma/n0 (N . G)/L in the linearised step); where kappa < 0
// the step amplifies the mode (|mu| ~ 1 + sqrt|kappa|). With the MPS weight
// kappa dips to -0.0014 near the lattice's zone boundary (re 2.1 l0, the
// Laplacian's re 4 l0, gamma 0.2): a growth of about 17 /s at dt = 2 ms,
// which the finite-difference Jacobian of mpsFoam's step confirms (17.5 /s
// in the hydrostatic tank at rest). With g = -r w' the gradient is the
// transpose of the number-density response (N . G = |N|^2 c >= 0), kappa >= 0
// for every k, and the measured growth drops to 2.9 /s; what remains lives at
// the free surface and the walls (pressureLaplacian p_rgh and wallPressure
// neumann take it out there).
//
// This combination (own reference, the number-density kernel) is this
// project's choice, made by the stability analysis above; it is not a
// published scheme. It has no repulsion at all, so it needs a stabilisation
// against pairing in violent flow (see the README's scheme table).
//
// "consistentRgh" adds back the repulsion that the minimum reference of
// "corrected" gives (Khayyer & Gotoh 2011's p^_i), but measured on the
// pressure less its hydrostatic part, q = p - rho g.x (p_rgh), and only
// beyond a threshold:
//   <grad p>_i = C_i [ sum_j (p_j - p_i) g r_ij / r_ij^2
//                    + max(0, q_i - q^_i - q_t) sum_j g r_ij / r_ij^2 ],
//   q^_i = min(q_i, min_j q_j) over the pressure neighbours within re,
//   q_t = repulsionThreshold rho |g| l0.
// In water at rest q is uniform (within 0.013 rho g l0 over 20 s in the
// hydrostatic tank), so the term vanishes and the scheme is "consistent";
// where the flow moves the water about, q varies by many rho g l0 and the
// pairs repel as with the minimum reference. Any repulsion at all stirs
// still water (a repulsive square lattice is unstable to shear: the
// tutorial's corrected set drifts 18 l0 in 20 s); so does one acting above
// 1 or 2 rho g l0 (the tank at rest moved at 0.2 m/s by t = 3 s), none
// above 3 or 5 (10 and 20 were not run at rest). The threshold, 5 heads of
// one spacing, is the one of 3, 5, 10, 20 whose
// Zhou record at 20 mm was the closest (RMS error 0.414, 0.350, 0.462,
// 0.453 rho g H; measured 2026-12-21 on the tutorials hydrostaticTank and
// damBreakZhou -coarse with p_rgh, Neumann walls and relaxation 0.05: the
// README's scheme section). This project's variant (not
// published), tried for issue 14: a repulsion that stabilises violent flow
// without stirring still water.
#include "mps/schemes/Schemes.hpp"

namespace mps {

class ConsistentGradient : public GradientScheme {
public:
    static constexpr double repulsionThreshold = 5.0; // q_t in rho |g| l0
    explicit ConsistentGradient(const Kernel& kernel, bool dynamicRepulsion = false, double spacing = 0.0)
        : kernel_(kernel), dynamicRepulsion_(dynamicRepulsion), spacing_(spacing) {}
    void compute(const StepState& state, std::vector<Vector>& result) const override;

private:
    Kernel kernel_;
    bool dynamicRepulsion_;
    double spacing_; // l0 [m]: the repulsion's threshold is rho |g| l0
    mutable std::vector<double> dynamic_, minimum_; // q and q^ per particle, reused every step
};

} // namespace mps
