#pragma once
// The implicit stage of the MPS step: the pressure Poisson equation
//   -<lap p>_i = b_i
// over fluid and wall particles, with p = 0 on free-surface particles; the
// Laplacian's pair coefficients and the source b come from the selected
// schemes (schemes/). The matrix -lap is symmetric positive definite, so it is
// solved by preconditioned conjugate gradients.
#include "mps/core/Particles.hpp"
#include "mps/pressure/BoomerAmg.hpp"
#include "mps/neighbours/NeighbourList.hpp"
#include "mps/schemes/Schemes.hpp"

#include <Eigen/Sparse>
#include <memory>
#include <string>
#include <vector>

namespace mps {

enum class Preconditioner {
    diagonal,           // Jacobi: cheapest per iteration
    incompleteCholesky, // IC(0) with fill-reducing ordering, refactored every step
    boomerAMG,          // hypre's algebraic multigrid, rebuilt every step (BoomerAmg.hpp)
};

// The mpsProperties names, and the lookup that fails listing them.
std::vector<std::string> preconditionerNames();
Preconditioner preconditionerNamed(const std::string& name);

struct PressureSolverSettings {
    double tolerance = 1e-8;    // relative residual |b - A p| / |b|
    Preconditioner preconditioner = Preconditioner::boomerAMG; // fastest at 20k particles and up (validation/benchmark)
    int maxIterations = 2000;
    double relaxation = 0.2;    // gamma of the number-density source [-]
};

struct PressureSolverReport {
    int unknowns = 0;
    int iterations = 0;
    double residual = 0.0;      // relative, as reached
    bool converged = false;
    double assemblySeconds = 0.0;
    double solveSeconds = 0.0;  // preconditioner set-up and iterations
    double setupSeconds = 0.0;  // of which the preconditioner's set-up
};

class PressurePoisson {
public:
    explicit PressurePoisson(PressureSolverSettings settings = {}) : settings_(settings) {}

    // Solve for particles.pressure (warm-started from it) given the source
    // b per particle; surface particles get surfacePressure (per particle;
    // empty: p = 0), which enters their neighbours' rows as a known value.
    PressureSolverReport solve(Particles& particles, const NeighbourList& neighbours,
                               const LaplacianScheme& laplacian, const std::vector<double>& source,
                               const std::vector<char>& surface,
                               const std::vector<double>& surfacePressure = {});

    const PressureSolverSettings& settings() const { return settings_; }

private:
    // Assemble -lap over the unknown rows straight into CSR from the sorted
    // neighbour list, and the surface neighbours' known part of each row
    // (sum_j a_ij p_j) into known_; returns the number of unknowns
    int assemble(const Particles& particles, const NeighbourList& neighbours,
                 const LaplacianScheme& laplacian, const std::vector<char>& surface,
                 const std::vector<double>& surfacePressure);

    template <class Preconditioner>
    Eigen::VectorXd solveWith(const Eigen::VectorXd& rhs, const Eigen::VectorXd& guess,
                              PressureSolverReport& report) const;

    PressureSolverSettings settings_;
    using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

    std::vector<int> row_;          // particle -> equation row, or -1
    Matrix matrix_;                 // -lap, assembled row by row in CSR
    std::vector<double> known_;     // per row: sum over surface neighbours of a_ij p_j
    std::unique_ptr<BoomerAmg> multigrid_; // made on first use of boomerAMG
};

} // namespace mps
