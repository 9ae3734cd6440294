#pragma once
// One MPS simulation: the particles, the method's parameters, and the step.
// advance() is the seed's two-stage (SMAC-like) semi-implicit scheme:
//   explicit viscosity + gravity -> provisional positions -> collisions ->
//   number density -> free surface -> pressure Poisson equation ->
//   pressure-gradient correction of velocities and positions (-> dynamic
//   stabilisation, if chosen instead of collisions).
// The source term, Laplacian, gradient, free-surface criterion and
// stabilisation are the schemes named in Parameters::schemes (schemes/ and
// stabilisation/, chosen by name).
#include "mps/Parameters.hpp"
#include "mps/core/Particles.hpp"
#include "mps/neighbours/NeighbourList.hpp"
#include "mps/operators/Kernel.hpp"
#include "mps/parallel/Distribution.hpp"
#include "mps/pressure/PressurePoisson.hpp"
#include "mps/schemes/Schemes.hpp"
#include "mps/stabilisation/Stabilisation.hpp"

#include <memory>
#include <string>

#include <algorithm>
#include <functional>
#include <vector>

namespace mps {

// Prescribed displacement [m] of a moving boundary from its initial position at time t [s].
using BoundaryMotion = std::function<Vector(double)>;

// Wall-clock seconds spent in each stage of one step, for the benchmark.
struct StageTimes {
    double neighbours = 0.0; // neighbour search
    double operators = 0.0;  // viscosity, stabilisation, number density, gradient, updates
    double assembly = 0.0;   // pressure equation: free surface and matrix
    double solve = 0.0;      // pressure equation: preconditioner and iterations
    double exchange = 0.0;   // parallel runs: migration and ghost refreshes
};

struct StepReport {
    double deltaT = 0.0;            // [s]
    double courant = 0.0;           // max |u| dt / l0 after the step [-]
    PressureSolverReport pressure;
    std::size_t surfaceParticles = 0;
    std::size_t stabilisedPairs = 0; // pairs the stabilisation acted on
    std::size_t shiftedParticles = 0;
    std::size_t ghosts = 0;          // parallel runs: halo copies, every process's
    StageTimes seconds;
};

class Simulation {
public:
    // `particles` are this process's (all of them in a serial run); a
    // parallel run passes its Distribution, which must outlive the Simulation.
    Simulation(Parameters parameters, Particles particles, double startTime = 0.0,
               Distribution& distribution = serialDistribution());

    // Advance by deltaT [s]; throws mps::Error (state as before the failure
    // is lost, so callers write the last good state before each step matters).
    StepReport advance(double deltaT);

    // Largest dt allowed by the time-step settings for the current velocities
    // (of every process's particles).
    double stableDeltaT() const;

    // Wall particles with boundary index b follow `motion` from their initial positions.
    void setBoundaryMotion(int boundary, BoundaryMotion motion);

    // Parallel runs: the next step starts by migrating particles to the
    // processes whose part of the domain they are in (as every step that
    // re-sorts does), so that the state after it has each particle on its
    // owner; mpsFoam asks for it before a step whose result is written.
    void migrateBeforeNextStep() { migrateNext_ = true; }

    // Take out the fluid particles with drop[i] set (a splash that left the
    // domain); the others keep their order and ids. Returns how many went.
    std::size_t removeFluidParticles(const std::vector<char>& drop);

    // This process's particles. Between steps they are the owned ones only
    // (a step appends ghosts and drops them again); in a parallel run an
    // owned particle may lie beyond its process's part of the domain until
    // the next migration (every sortInterval steps, and before a write). A step may reorder them
    // (every parameters.sortInterval steps into cell order, with all their values):
    // index i is not the same particle from one step to the next; the id is.
    const Particles& particles() const { return particles_; }
    Particles& particles() { return particles_; }
    const Distribution& distribution() const { return distribution_; }
    const Parameters& parameters() const { return parameters_; }
    const Kernel& numberDensityKernel() const { return numberDensityKernel_; }
    const Kernel& laplacianKernel() const { return laplacianKernel_; }
    const NeighbourList& neighbours() const { return neighbours_; }
    double time() const { return time_; }

private:
    // The neighbour lists serve every operator: the larger of the two radii
    double searchRadius() const { return std::max(numberDensityKernel_.radius, laplacianKernel_.radius); }
    const SchemeSettings& names() const { return parameters_.schemes; }
    // Parallel runs: migrate (if asked) and append the ghosts (start of a
    // step), and drop the ghosts (end of a step); the per-particle side
    // arrays follow
    void gatherGhosts(bool migrate);
    void dropGhosts();
    // Put the particles (and the side arrays) in the order of the neighbour
    // search's cells; ids and values follow them
    void sortByCell();
    void moveBoundaries(double time, double deltaT);
    void checkFinite(const char* stage) const;
    // Throw `failure` (an empty message where another process failed) on
    // every process if any has one
    void raiseTogether(const std::string& failure) const;
    void searchNeighbours();

    Parameters parameters_;
    Particles particles_;
    Kernel numberDensityKernel_;
    Kernel laplacianKernel_;
    std::unique_ptr<SourceTerm> sourceTerm_;
    std::unique_ptr<LaplacianScheme> laplacian_;
    std::unique_ptr<GradientScheme> gradient_;
    std::unique_ptr<FreeSurfaceScheme> freeSurface_;
    std::unique_ptr<SurfacePressure> surfacePressure_;
    std::unique_ptr<WallPressure> wallPressure_;
    std::unique_ptr<Stabilisation> stabilisation_;
    std::unique_ptr<Shifting> shifting_;
    NeighbourList neighbours_;
    PressurePoisson pressureEquation_;
    double time_;
    Distribution& distribution_;
    std::size_t owned_ = 0; // particles_ [0, owned_) are this process's, the rest ghosts
    int stepsSinceSort_ = 0;
    bool migrateNext_ = false;
    // Parallel runs: viscous_ holds the next step's viscous term of the owned
    // particles, computed at the end of the last step (see advance), while
    // the particles keep the layout it was computed in (-1: none)
    long viscousLayout_ = -1;
    long layout_ = 0;       // changes whenever the particles' order does (PressurePoisson)

    std::vector<BoundaryMotion> motions_;    // indexed by boundary
    std::vector<Vector> initialPosition_;    // reference for prescribed motion
    std::vector<Vector> acceleration_;       // of the moving walls' particles over the last step (else zero)

    // Work arrays reused every step.
    std::vector<Vector> viscous_;
    std::vector<Vector> pressureGradient_;
    std::vector<char> surface_;
    std::vector<double> surfaceValue_; // the surface particles' pressure [Pa]
    std::vector<double> source_;
};

} // namespace mps
