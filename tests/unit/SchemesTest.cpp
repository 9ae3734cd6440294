// The selectable schemes (libmps/mps/schemes): the registry's error, and each
// scheme's accuracy or defining property on fields whose answer is known.
#include "mps/Parameters.hpp"
#include "mps/core/Error.hpp"
#include "mps/operators/Gradient.hpp"
#include "mps/operators/NumberDensity.hpp"
#include "mps/schemes/Schemes.hpp"
#include "mps/schemes/freeSurface/FreeSurfaceCriteria.hpp"
#include "mps/schemes/gradient/CmpsGradient.hpp"
#include "mps/schemes/gradient/ConsistentGradient.hpp"
#include "mps/schemes/gradient/CorrectedGradient.hpp"
#include "mps/schemes/gradient/StandardGradient.hpp"
#include "mps/schemes/laplacian/HigherOrderLaplacian.hpp"
#include "mps/schemes/laplacian/StandardLaplacian.hpp"
#include "mps/schemes/source/HigherOrderSource.hpp"
#include "mps/schemes/source/DivergenceDensitySource.hpp"
#include "mps/schemes/source/MixedSource.hpp"
#include "mps/schemes/surfacePressure/SurfacePressureConditions.hpp"
#include "support/LatticeFixture.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <functional>
#include <random>
#include <string>

namespace {

constexpr double l0 = 0.01;

struct Block {
    mps::Particles particles;
    mps::NeighbourList neighbours;
    std::size_t centre;
};

Block block(double spacing, int halfWidth, double epsilon, double radius) {
    Block b{mps::test::fluidBlock(spacing, halfWidth, epsilon), {}, 0};
    b.neighbours.build(b.particles.position, radius);
    b.centre = mps::test::centreIndex(b.particles);
    return b;
}

mps::Parameters parameters() {
    mps::Parameters p;
    p.spacing = l0;
    return p;
}

template <class Base> std::string unknownNameMessage() {
    const mps::Parameters p = parameters();
    const mps::SchemeContext context{p, mps::Kernel::forSquareLattice(l0, 2.1), mps::Kernel::forSquareLattice(l0, 4.0)};
    try {
        mps::Registry<Base>::instance().create("nonsense", context);
    } catch (const mps::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(SchemeRegistry, AWrongNameListsTheValidOnes) {
    const std::string source = unknownNameMessage<mps::SourceTerm>();
    EXPECT_NE(source.find("unknown sourceTerm 'nonsense'"), std::string::npos) << source;
    for (const char* name : {"numberDensity", "HS", "HS+ECS", "mixed", "DF+density"})
        EXPECT_NE(source.find(name), std::string::npos) << source;
    const std::string laplacian = unknownNameMessage<mps::LaplacianScheme>();
    EXPECT_NE(laplacian.find("valid: (HL standard)"), std::string::npos) << laplacian;
    const std::string gradient = unknownNameMessage<mps::GradientScheme>();
    EXPECT_NE(gradient.find("valid: (CMPS consistent consistentRgh corrected standard)"), std::string::npos) << gradient;
    const std::string surface = unknownNameMessage<mps::FreeSurfaceScheme>();
    EXPECT_NE(surface.find("valid: (distribution mixed neighbourCount numberDensity)"), std::string::npos)
        << surface;
    const std::string surfacePressure = unknownNameMessage<mps::SurfacePressure>();
    EXPECT_NE(surfacePressure.find("valid: (hydrostatic zero)"), std::string::npos) << surfacePressure;
    const std::string wallPressure = unknownNameMessage<mps::WallPressure>();
    EXPECT_NE(wallPressure.find("valid: (neumann solved)"), std::string::npos) << wallPressure;
}

// --- Laplacians ---------------------------------------------------------------

class LaplacianAccuracy : public ::testing::TestWithParam<double> {};

TEST_P(LaplacianAccuracy, HigherOrderIsExactForTheQuadraticOnTheLattice) {
    // The constant is settled by exactly this condition; the test checks that
    // the operator, evaluated on particles, meets it.
    const double re = GetParam() * l0;
    const Block b = block(l0, 8, 0.0, re);
    std::vector<double> square, lap;
    for (const auto& x : b.particles.position) square.push_back(x.squaredNorm());
    mps::HigherOrderLaplacian(l0, re).apply(b.particles.position, square, b.neighbours, lap);
    EXPECT_NEAR(lap[b.centre], 2.0 * mps::dimension, 1e-10);
}

TEST_P(LaplacianAccuracy, SecondOrderConvergenceOnASmoothField) {
    // phi = sin(x/L) cos(y/L): lap phi = -2 phi / L^2. On the regular lattice the
    // odd moments vanish, so both Laplacians converge as h^2 with re/h fixed.
    const double L = 0.1, ratio = GetParam();
    auto error = [&](double h, bool higherOrder) {
        const Block b = block(h, 10, 0.0, ratio * h);
        std::vector<double> phi, lap;
        const mps::Vector shift(0.013, 0.021); // avoid the field's symmetry points
        for (const auto& x : b.particles.position)
            phi.push_back(std::sin((x[0] + shift[0]) / L) * std::cos((x[1] + shift[1]) / L));
        const mps::Kernel k = mps::Kernel::forSquareLattice(h, ratio);
        if (higherOrder) mps::HigherOrderLaplacian(h, ratio * h).apply(b.particles.position, phi, b.neighbours, lap);
        else mps::StandardLaplacian(k).apply(b.particles.position, phi, b.neighbours, lap);
        const double exact = -2.0 * phi[b.centre] / (L * L);
        return std::abs(lap[b.centre] - exact) / std::abs(exact);
    };
    for (bool higherOrder : {false, true}) {
        const double coarse = error(0.01, higherOrder), fine = error(0.005, higherOrder);
        const double order = std::log2(coarse / fine);
        EXPECT_NEAR(order, 2.0, 0.2) << (higherOrder ? "HL" : "standard") << ": errors " << coarse << ", " << fine;
    }
}

INSTANTIATE_TEST_SUITE_P(Radii, LaplacianAccuracy, ::testing::Values(2.1, 3.1, 4.0));

// --- gradients ----------------------------------------------------------------

namespace {

mps::Vector gradientAtCentre(const mps::GradientScheme& scheme, Block& b, const mps::Vector& slope) {
    for (std::size_t i = 0; i < b.particles.size(); ++i)
        b.particles.pressure[i] = 1000.0 + slope.dot(b.particles.position[i]);
    std::vector<mps::Vector> grad;
    scheme.compute({b.particles, b.neighbours, 1e-3, 1000.0}, grad);
    return grad[b.centre];
}

} // namespace

TEST(GradientSchemes, CorrectedIsExactForLinearFieldsOnAPerturbedLattice) {
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const mps::Vector slope(300.0, -2000.0);
    for (double epsilon : {0.05, 0.15}) {
        Block b = block(l0, 6, epsilon, k.radius);
        const mps::Vector corrected =
            gradientAtCentre(mps::CorrectedGradient(k, mps::CorrectedGradient::Reference::own), b, slope);
        EXPECT_NEAR((corrected - slope).norm() / slope.norm(), 0.0, 1e-12) << "eps " << epsilon;
        // The uncorrected operator is not exact there: the test can tell them apart.
        std::vector<double> field(b.particles.pressure);
        std::vector<mps::Vector> plain;
        mps::gradient(b.particles.position, field, b.neighbours, k, plain);
        EXPECT_GT((plain[b.centre] - slope).norm() / slope.norm(), 1e-3) << "eps " << epsilon;
    }
}

TEST(GradientSchemes, ConsistentIsExactForLinearFieldsOnAPerturbedLattice) {
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const mps::Vector slope(300.0, -2000.0);
    for (double epsilon : {0.0, 0.05, 0.15}) {
        Block b = block(l0, 6, epsilon, k.radius);
        const mps::Vector g = gradientAtCentre(mps::ConsistentGradient(k), b, slope);
        EXPECT_NEAR((g - slope).norm() / slope.norm(), 0.0, 1e-12) << "eps " << epsilon;
    }
}

// Two particles at one position (a collision the stabilisation has not yet
// parted) have no direction: every gradient skips the pair instead of
// dividing by r = 0, so the result stays finite
TEST(GradientSchemes, ACoincidentPairGivesAFiniteGradient) {
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    Block b = block(l0, 4, 0.0, k.radius);
    b.particles.add(b.particles.position[b.centre], mps::ParticleKind::fluid);
    b.neighbours.build(b.particles.position, k.radius);
    const mps::Parameters p = parameters();
    const mps::SchemeContext context{p, k, mps::Kernel::forSquareLattice(l0, 4.0)};
    for (const auto& name : mps::Registry<mps::GradientScheme>::instance().names()) {
        std::vector<mps::Vector> grad;
        for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.pressure[i] = 1000.0 - 9810.0 * b.particles.position[i][1];
        mps::Registry<mps::GradientScheme>::instance().create(name, context)->compute({b.particles, b.neighbours, 1e-3, 1000.0}, grad);
        for (const auto& v : grad) EXPECT_TRUE(v.allFinite()) << name;
    }
}

TEST(GradientSchemes, AllAreExactForLinearFieldsOnTheLattice) {
    // On a full symmetric lattice a reference pressure only adds
    // (p_i - p_ref) sum r/r^2 w, which vanishes.
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const mps::Vector slope(300.0, -2000.0);
    Block b = block(l0, 6, 0.0, k.radius);
    EXPECT_NEAR((gradientAtCentre(mps::StandardGradient(k), b, slope) - slope).norm(), 0.0, 1e-9);
    EXPECT_NEAR((gradientAtCentre(mps::CmpsGradient(k), b, slope) - slope).norm(), 0.0, 1e-9);
    EXPECT_NEAR((gradientAtCentre(mps::CorrectedGradient(k), b, slope) - slope).norm(), 0.0, 1e-9);
}

TEST(GradientSchemes, CmpsConservesMomentumAndStandardDoesNot) {
    // Sum over all particles of the pressure force: zero for the
    // pair-antisymmetric CMPS form, for any pressures and positions.
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    Block b = block(l0, 6, 0.1, k.radius);
    std::mt19937 generator(3);
    std::uniform_real_distribution<double> pressure(0.0, 2000.0);
    for (double& p : b.particles.pressure) p = pressure(generator);
    const mps::StepState state{b.particles, b.neighbours, 1e-3, 1000.0};
    std::vector<mps::Vector> cmps, standard;
    mps::CmpsGradient(k).compute(state, cmps);
    mps::StandardGradient(k).compute(state, standard);
    mps::Vector cmpsSum = mps::Vector::Zero(), standardSum = mps::Vector::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < cmps.size(); ++i) {
        cmpsSum += cmps[i];
        standardSum += standard[i];
        scale += cmps[i].norm();
    }
    EXPECT_LT(cmpsSum.norm(), 1e-12 * scale);
    EXPECT_GT(standardSum.norm(), 1e-3 * scale);
}

// --- source terms -------------------------------------------------------------

namespace {

Block movingBlock(const std::function<mps::Vector(const mps::Vector&)>& velocity, double epsilon) {
    Block b = block(l0, 6, epsilon, 2.1 * l0);
    for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.velocity[i] = velocity(b.particles.position[i]);
    mps::numberDensity(b.particles.position, b.neighbours, 2.1 * l0, b.particles.numberDensity);
    return b;
}

double sourceAtCentre(const mps::SourceTerm& source, const Block& b) {
    std::vector<double> s;
    source.compute({b.particles, b.neighbours, 1e-3, 1000.0}, s);
    return s[b.centre];
}

} // namespace

TEST(SourceTerms, RigidMotionMakesNoSource) {
    // Translation and rotation change no distance: Dn/Dt and div u vanish.
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const Block moving = movingBlock([](const mps::Vector& x) { return mps::Vector(0.3 - 2.0 * x[1], 0.1 + 2.0 * x[0]); }, 0.1);
    EXPECT_NEAR(mps::HigherOrderSource::numberDensityRate(moving.particles, moving.neighbours, moving.centre, k.radius), 0.0, 1e-9);
    EXPECT_NEAR(mps::MixedSource::divergence(moving.particles, moving.neighbours, moving.centre, k), 0.0, 1e-12);
}

TEST(SourceTerms, CompressionGivesPositiveSourceAndTheDivergenceIsExact) {
    // u = -a x: div u = -2a exactly for the MPS divergence on the lattice.
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const double a = 0.5;
    const Block b = movingBlock([a](const mps::Vector& x) { return mps::Vector(-a * x); }, 0.0);
    EXPECT_NEAR(mps::MixedSource::divergence(b.particles, b.neighbours, b.centre, k), -2.0 * a, 1e-12);
    EXPECT_GT(sourceAtCentre(mps::HigherOrderSource(k, false), b), 0.0);
    EXPECT_GT(sourceAtCentre(mps::MixedSource(k, 0.01), b), 0.0);
    // At n = n0 (the unperturbed lattice) the error-compensating parts vanish.
    EXPECT_NEAR(sourceAtCentre(mps::HigherOrderSource(k, true), b), sourceAtCentre(mps::HigherOrderSource(k, false), b),
                1e-9 * std::abs(sourceAtCentre(mps::HigherOrderSource(k, false), b)));
}

// DF+density's two parts are exact for smooth fields on the lattice: a
// uniform compression u = -e x at rest density gives -rho/dt div u = 2 e rho/dt
// (the divergence part alone), and a block compressed by 1 % in each
// direction, at rest, gives gamma rho/dt^2 (2 %) (the density part alone,
// dn/n0 = -c div xi with c = slope/(d n0)), both within 2 % at the centre
// (measured: 0 % and 0.6 %)
TEST(SourceTerms, DivergenceDensityIsNormalisedToTheDivergence) {
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    EXPECT_NEAR(k.slope / (2 * k.n0), 1.417, 1e-3);
    const double dt = 1e-3, rho = 1000.0, gamma = 0.05, e = 0.5;
    {
        Block b = block(l0, 6, 0.0, k.radius);
        mps::numberDensity(b.particles.position, b.neighbours, k.radius, b.particles.numberDensity);
        for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.velocity[i] = -e * b.particles.position[i];
        std::vector<double> source;
        mps::DivergenceDensitySource(k, gamma).compute({b.particles, b.neighbours, dt, rho}, source);
        EXPECT_NEAR(source[b.centre], 2 * e * rho / dt, 0.02 * 2 * e * rho / dt);
    }
    {
        Block b = block(0.99 * l0, 6, 0.0, k.radius);
        mps::numberDensity(b.particles.position, b.neighbours, k.radius, b.particles.numberDensity);
        std::vector<double> source;
        mps::DivergenceDensitySource(k, gamma).compute({b.particles, b.neighbours, dt, rho}, source);
        const double expected = gamma * rho / (dt * dt) * (1.0 / (0.99 * 0.99) - 1.0);
        EXPECT_NEAR(source[b.centre], expected, 0.02 * expected);
    }
}

TEST(SourceTerms, ErrorCompensationAddsTheDocumentedTerms) {
    // A compressing flow (u = -a x) on a lattice packed to 0.97 l0, so n > n0
    // and Dn/Dt > 0: ECS = HS (1 + |n - n0|/n0) + |dt Dn/Dt / n0| rho/(n0 dt^2) (n - n0),
    // both extra parts positive: more pressure where the state is already compressed.
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    const double a = 0.5, dt = 1e-3, rho = 1000.0;
    Block b = block(0.97 * l0, 6, 0.0, k.radius);
    for (std::size_t i = 0; i < b.particles.size(); ++i) b.particles.velocity[i] = -a * b.particles.position[i];
    mps::numberDensity(b.particles.position, b.neighbours, k.radius, b.particles.numberDensity);
    const double n = b.particles.numberDensity[b.centre];
    const double rate = mps::HigherOrderSource::numberDensityRate(b.particles, b.neighbours, b.centre, k.radius);
    ASSERT_GT(n, k.n0);
    ASSERT_GT(rate, 0.0);
    const double hs = sourceAtCentre(mps::HigherOrderSource(k, false), b);
    const double ecs = sourceAtCentre(mps::HigherOrderSource(k, true), b);
    EXPECT_NEAR(hs, rho / (k.n0 * dt) * rate, 1e-9 * hs);
    const double expected = hs * (1.0 + (n - k.n0) / k.n0) + dt * rate / k.n0 * rho / (k.n0 * dt * dt) * (n - k.n0);
    EXPECT_NEAR(ecs, expected, 1e-9 * expected);
    EXPECT_GT(ecs, hs);
}

// --- free surface -------------------------------------------------------------

TEST(FreeSurfaceCriteria, EachFlagsTheEdgesOfABlockAndNotItsInterior) {
    const mps::Parameters p = parameters();
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    Block b = block(l0, 6, 0.0, k.radius);
    mps::numberDensity(b.particles.position, b.neighbours, k.radius, b.particles.numberDensity);
    const mps::StepState state{b.particles, b.neighbours, 1e-3, 1000.0};
    const mps::SchemeContext context{p, k, mps::Kernel::forSquareLattice(l0, 4.0)};
    for (const std::string name : {"numberDensity", "neighbourCount", "distribution", "mixed"}) {
        std::vector<char> flags;
        mps::Registry<mps::FreeSurfaceScheme>::instance().create(name, context)->detect(state, flags);
        for (std::size_t i = 0; i < b.particles.size(); ++i) {
            const double edge = std::max(std::abs(b.particles.position[i][0]), std::abs(b.particles.position[i][1]));
            if (edge > 5.5 * l0) {
                EXPECT_TRUE(flags[i]) << name << ": outer row particle " << i;
            }
            if (edge < 3.5 * l0) {
                EXPECT_FALSE(flags[i]) << name << ": interior particle " << i;
            }
        }
    }
}

// --- surface pressure -----------------------------------------------------------

// On a lattice block the top row's outward normal is +y at its middle, so
// `hydrostatic` gives it rho g l0/2, the water's weight over the half spacing
// between its centre and the surface; the middle of a side (normal
// horizontal) and of the bottom (normal down) keep 0, as does every particle
// off the surface; `zero` gives 0 everywhere.
TEST(SurfacePressure, HydrostaticGivesHalfASpacingOfWaterUnderAFaceUpSurfaceOnly) {
    const mps::Parameters p = parameters();
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    Block b = block(l0, 6, 0.0, k.radius);
    mps::numberDensity(b.particles.position, b.neighbours, k.radius, b.particles.numberDensity);
    const mps::StepState state{b.particles, b.neighbours, 1e-3, p.density};
    const mps::SchemeContext context{p, k, mps::Kernel::forSquareLattice(l0, 4.0)};
    std::vector<char> surface;
    mps::NumberDensitySurface(k.n0, p.surfaceThreshold).detect(state, surface);
    auto at = [&](double x, double y) {
        for (std::size_t i = 0; i < b.particles.size(); ++i)
            if ((b.particles.position[i] - mps::Vector(x, y)).norm() < 1e-3 * l0) return i;
        ADD_FAILURE() << "no particle at (" << x << ", " << y << ")";
        return std::size_t(0);
    };
    const std::size_t top = at(0.0, 6 * l0), side = at(6 * l0, 0.0), bottom = at(0.0, -6 * l0);
    ASSERT_TRUE(surface[top] && surface[side] && surface[bottom]);

    std::vector<double> value;
    mps::Registry<mps::SurfacePressure>::instance().create("hydrostatic", context)->compute(state, surface, value);
    const double halfSpacingOfWater = p.density * -p.gravity[1] * 0.5 * l0;
    EXPECT_NEAR(value[top], halfSpacingOfWater, 1e-9 * halfSpacingOfWater);
    EXPECT_NEAR(value[side], 0.0, 1e-9 * halfSpacingOfWater);
    EXPECT_EQ(value[bottom], 0.0);
    for (std::size_t i = 0; i < b.particles.size(); ++i) {
        if (!surface[i]) {
            EXPECT_EQ(value[i], 0.0) << "interior particle " << i;
        }
        EXPECT_GE(value[i], 0.0);
        EXPECT_LE(value[i], halfSpacingOfWater * (1.0 + 1e-12));
    }

    mps::Registry<mps::SurfacePressure>::instance().create("zero", context)->compute(state, surface, value);
    for (double v : value) EXPECT_EQ(v, 0.0);
}

TEST(SurfacePressure, ALoneParticleHasNoNormalAndKeepsZero) {
    const mps::Parameters p = parameters();
    const mps::Kernel k = mps::Kernel::forSquareLattice(l0, 2.1);
    mps::Particles lone;
    lone.add(mps::Vector(0.0, 0.0), mps::ParticleKind::fluid);
    mps::NeighbourList neighbours;
    neighbours.build(lone.position, k.radius);
    const mps::StepState state{lone, neighbours, 1e-3, p.density};
    std::vector<double> value;
    mps::HydrostaticSurfacePressure(p.gravity, l0, k.radius).compute(state, {1}, value);
    EXPECT_EQ(value[0], 0.0);
}
