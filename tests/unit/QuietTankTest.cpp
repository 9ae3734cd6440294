// The pieces that make a tank at rest an exact discrete equilibrium
// (validation/schemes, "quiet" combination): the pressure equation for
// p_rgh = p - rho g . x (pressureLaplacian p_rgh), Neumann walls
// (wallPressure neumann) with the fluid's pressure extrapolated to the wall
// particles, the gradient `consistent`, the hydrostatic surface value that
// counts only wet walls as water, and the Neumann walls' guard against
// penetration. Each is checked on a scene whose answer is known.
#include "mps/Parameters.hpp"
#include "mps/neighbours/NeighbourList.hpp"
#include "mps/operators/Kernel.hpp"
#include "mps/operators/NumberDensity.hpp"
#include "mps/pressure/PressurePoisson.hpp"
#include "mps/scene/Lattice.hpp"
#include "mps/schemes/Schemes.hpp"
#include "mps/schemes/freeSurface/FreeSurfaceCriteria.hpp"
#include "mps/schemes/gradient/ConsistentGradient.hpp"
#include "mps/schemes/laplacian/StandardLaplacian.hpp"
#include "mps/schemes/surfacePressure/SurfacePressureConditions.hpp"
#include "mps/schemes/wallPressure/WallPressureConditions.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <random>

namespace {

constexpr double l0 = 0.01, rho = 1000.0, g = 9.81;
constexpr double width = 0.12, depth = 0.1, height = 0.16;

// A tank of water at rest on the lattice, the fluid optionally jittered by up
// to +/- epsilon l0, with its neighbour list, number density and surface.
struct Tank {
    mps::Parameters parameters;
    mps::Kernel pnd = mps::Kernel::forSquareLattice(l0, 2.1);
    mps::Kernel lap = mps::Kernel::forSquareLattice(l0, 4.0);
    mps::Particles particles;
    mps::NeighbourList neighbours;
    std::vector<char> surface;
    std::vector<double> surfaceValue;

    explicit Tank(double epsilon) {
        parameters.spacing = l0;
        particles = mps::rectangularTank(l0, width, height, {mps::Vector(0.0, 0.0), mps::Vector(width, depth)});
        std::mt19937 generator(11);
        std::uniform_real_distribution<double> jitter(-epsilon * l0, epsilon * l0);
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (mps::isFluid(particles.kind[i]) && particles.position[i][1] < depth - l0)
                particles.position[i] += mps::Vector(jitter(generator), jitter(generator));
        neighbours.build(particles.position, lap.radius);
        mps::numberDensity(particles.position, neighbours, pnd.radius, particles.numberDensity);
        mps::NumberDensitySurface(pnd.n0, 0.97).detect(state(), surface);
        // The surface particles' exact hydrostatic value, so the test isolates the equation
        surfaceValue.assign(particles.size(), 0.0);
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (surface[i]) surfaceValue[i] = exact(particles.position[i]);
    }
    mps::StepState state() const { return {particles, neighbours, 1e-3, rho, mps::Vector(0.0, -g)}; }
    static double exact(const mps::Vector& x) { return rho * g * (depth - x[1]); }

    // Solve with no source (a tank at rest) and return the largest |p - exact|
    // over the fluid particles, in Pa
    double solveAtRest(const mps::PressureConditions& conditions) {
        const std::vector<double> source(particles.size(), 0.0);
        mps::PressureSolverSettings settings;
        settings.tolerance = 1e-12;
        const auto report = mps::PressurePoisson(settings).solve(particles, neighbours, mps::StandardLaplacian(lap),
                                                                 source, surface, surfaceValue, conditions);
        EXPECT_TRUE(report.converged);
        double worst = 0.0;
        for (std::size_t i = 0; i < particles.size(); ++i)
            if (mps::isFluid(particles.kind[i]))
                worst = std::max(worst, std::abs(particles.pressure[i] - exact(particles.position[i])));
        return worst;
    }
};

mps::PressureConditions conditions(bool neumann, bool gravityPotential) {
    return {rho, mps::Vector(0.0, -g), nullptr, neumann, gravityPotential};
}

} // namespace

// With the Laplacian of p_rgh and Neumann walls the hydrostatic pressure is
// the exact solution on any arrangement: to the solver's tolerance (measured:
// below 1e-8 Pa) with 20 % jitter. The Laplacian of p is not exact where the
// neighbourhood is not symmetric (measured: ~30 Pa at 20 % jitter, ~10 Pa
// with solved walls on the lattice, at the walls and the surface), so the
// test tells the two apart.
TEST(QuietTank, HydrostaticPressureIsExactForPrghWithNeumannWalls) {
    for (double epsilon : {0.0, 0.2}) {
        Tank tank(epsilon);
        EXPECT_LT(tank.solveAtRest(conditions(true, true)), 1e-6) << "jitter " << epsilon;
    }
    Tank jittered(0.2);
    EXPECT_GT(jittered.solveAtRest(conditions(true, false)), 1.0) << "the Laplacian of p, jittered";
    Tank lattice(0.0);
    EXPECT_GT(lattice.solveAtRest(conditions(false, false)), 1.0) << "solved walls, the Laplacian of p";
}

// The Neumann walls' extrapolation gives the wall particles the hydrostatic
// pressure at their own centres (below the water, and continued linearly,
// negative, above it), and a dry wall particle 0
TEST(QuietTank, NeumannWallParticlesTakeTheFluidsPressureContinuedToThem) {
    Tank tank(0.0);
    tank.solveAtRest(conditions(true, true));
    const mps::NeumannWallPressure walls(tank.pnd.radius, l0);
    walls.assign(tank.state(), tank.particles.pressure);
    int wet = 0;
    for (std::size_t i = 0; i < tank.particles.size(); ++i) {
        if (tank.particles.kind[i] != mps::ParticleKind::wall) continue;
        const mps::Vector& x = tank.particles.position[i];
        bool nearFluid = false;
        for (std::size_t k = tank.neighbours.begin(i); k < tank.neighbours.end(i); ++k)
            nearFluid = nearFluid || (mps::isFluid(tank.particles.kind[tank.neighbours[k]]) &&
                                      (tank.particles.position[tank.neighbours[k]] - x).norm() < tank.pnd.radius);
        if (!nearFluid) {
            EXPECT_EQ(tank.particles.pressure[i], 0.0) << "dry wall particle at " << x.transpose();
            continue;
        }
        ++wet;
        EXPECT_NEAR(tank.particles.pressure[i], Tank::exact(x), 1e-6) << "wall particle at " << x.transpose();
    }
    EXPECT_GE(wet, 30); // measured: 36 wet wall particles (floor and both sides)
}

// The gradient `consistent` is exact for linear fields on a jittered
// arrangement, next to walls too, so the tank's hydrostatic field balances
// gravity at every fluid particle that has neighbours on both sides
TEST(QuietTank, ConsistentGradientBalancesGravityInAJitteredTank) {
    Tank tank(0.15);
    tank.solveAtRest(conditions(true, true));
    mps::NeumannWallPressure(tank.pnd.radius, l0).assign(tank.state(), tank.particles.pressure);
    std::vector<mps::Vector> gradient;
    mps::ConsistentGradient(tank.pnd).compute(tank.state(), gradient);
    for (std::size_t i = 0; i < tank.particles.size(); ++i) {
        if (!mps::isFluid(tank.particles.kind[i]) || tank.surface[i]) continue;
        EXPECT_NEAR((gradient[i] - mps::Vector(0.0, -rho * g)).norm(), 0.0, 1e-6 * rho * g)
            << "fluid particle at " << tank.particles.position[i].transpose();
    }
}

// `consistentRgh` is `consistent` wherever the pressure less its
// hydrostatic part, p_rgh, varies by less than 5 rho g l0 over a
// neighbourhood: in the jittered tank at rest the two gradients agree to
// roundoff; a bump of 4 rho g l0 on one particle still leaves them equal,
// one of 10 rho g l0 makes the bumped particle's neighbourhood repel it
// (its gradient changes, by (10 - 5) rho g l0 times the kernel's one-sided
// sum, which the jitter makes nonzero)
TEST(QuietTank, DynamicRepulsionActsOnlyBeyondItsThreshold) {
    Tank tank(0.15);
    tank.solveAtRest(conditions(true, true));
    mps::NeumannWallPressure(tank.pnd.radius, l0).assign(tank.state(), tank.particles.pressure);
    const auto both = [&](std::vector<mps::Vector>& plain, std::vector<mps::Vector>& rgh) {
        mps::ConsistentGradient(tank.pnd).compute(tank.state(), plain);
        mps::ConsistentGradient(tank.pnd, true, l0).compute(tank.state(), rgh);
    };
    std::vector<mps::Vector> plain, rgh;
    both(plain, rgh);
    for (std::size_t i = 0; i < tank.particles.size(); ++i)
        if (mps::isFluid(tank.particles.kind[i]))
            EXPECT_NEAR((rgh[i] - plain[i]).norm(), 0.0, 1e-9 * rho * g) << "at rest, particle " << i;

    // A fluid particle in the middle of the tank, away from walls and surface
    std::size_t middle = 0;
    double best = 1e9;
    for (std::size_t i = 0; i < tank.particles.size(); ++i) {
        if (!mps::isFluid(tank.particles.kind[i])) continue;
        const double d = (tank.particles.position[i] - mps::Vector(0.5 * width, 0.5 * depth)).norm();
        if (d < best) best = d, middle = i;
    }
    const double head = rho * g * l0;
    const double rest = tank.particles.pressure[middle];
    tank.particles.pressure[middle] = rest + 4.0 * head;
    both(plain, rgh);
    EXPECT_NEAR((rgh[middle] - plain[middle]).norm(), 0.0, 1e-9 * rho * g) << "a bump below the threshold";
    tank.particles.pressure[middle] = rest + 10.0 * head;
    both(plain, rgh);
    EXPECT_GT((rgh[middle] - plain[middle]).norm(), 1e-3 * rho * g) << "a bump beyond the threshold repels";
}

// The hydrostatic surface value counts wet wall particles (pressure > 0) as
// water and dry ones as air: the surface particle in the corner beside a wall
// that rises above the water gets the full rho g l0/2 (its normal points
// straight up), within 0.2 % (measured 0.1 %; counting the dry wall too, as
// the number density does, tilts the normal by 16 degrees and gives 3.9 %
// less), and a dry wall particle itself gets nothing
TEST(QuietTank, TheSurfaceBesideAWallIsFaceUpAndDryWallsGetNothing) {
    Tank tank(0.0);
    tank.solveAtRest(conditions(true, true));
    mps::NeumannWallPressure(tank.pnd.radius, l0).assign(tank.state(), tank.particles.pressure);
    for (std::size_t i = 0; i < tank.particles.size(); ++i)
        if (tank.particles.kind[i] == mps::ParticleKind::wall)
            tank.particles.pressure[i] = std::max(0.0, tank.particles.pressure[i]);
    std::vector<double> value;
    mps::HydrostaticSurfacePressure(mps::Vector(0.0, -g), l0, tank.pnd.radius).compute(tank.state(), tank.surface, value);
    const double half = rho * g * 0.5 * l0;
    for (std::size_t i = 0; i < tank.particles.size(); ++i) {
        const mps::Vector& x = tank.particles.position[i];
        if (mps::isFluid(tank.particles.kind[i]) && tank.surface[i] && x[1] > depth - l0)
            EXPECT_NEAR(value[i], half, 2e-3 * half) << "surface particle at " << x.transpose();
        if (!mps::isFluid(tank.particles.kind[i])) EXPECT_EQ(value[i], 0.0) << "wall or dummy at " << x.transpose();
    }
}

// The guard of Neumann walls: a fluid particle closer than 0.8 l0 to a wall
// particle and approaching it loses the approach (and only that), one moving
// away or along the wall, or further off, keeps its velocity
TEST(QuietTank, NeumannWallsStopAnApproachInsideTheContactDistance) {
    const mps::NeumannWallPressure walls(2.1 * l0, l0);
    auto guarded = [&](double distance, const mps::Vector& velocity) {
        mps::Particles p;
        p.add(mps::Vector(0.0, 0.0), mps::ParticleKind::wall);
        p.add(mps::Vector(0.0, distance), mps::ParticleKind::fluid);
        p.velocity[1] = velocity;
        mps::NeighbourList neighbours;
        neighbours.build(p.position, 2.1 * l0);
        walls.guard(p, neighbours, 1e-3);
        return p.velocity[1];
    };
    EXPECT_NEAR((guarded(0.7 * l0, mps::Vector(0.3, -2.0)) - mps::Vector(0.3, 0.0)).norm(), 0.0, 1e-12);
    EXPECT_EQ(guarded(0.7 * l0, mps::Vector(0.3, 2.0)), mps::Vector(0.3, 2.0));
    EXPECT_EQ(guarded(0.9 * l0, mps::Vector(0.3, -2.0)), mps::Vector(0.3, -2.0));
}
