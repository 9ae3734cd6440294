#include "mps/schemes/freeSurface/FreeSurfaceCriteria.hpp"

#include "mps/Parameters.hpp"
#include "mps/operators/NumberDensity.hpp"

#include <cmath>

namespace mps {

namespace {
template <class Test> std::size_t flagWhere(const Particles& p, std::vector<char>& flags, Test test) {
    flags.assign(p.size(), 0);
    std::size_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (std::size_t i = 0; i < p.size(); ++i)
        if (carriesPressure(p.kind[i]) && test(i)) {
            flags[i] = 1;
            ++count;
        }
    return count;
}
} // namespace

std::size_t NumberDensitySurface::detect(const StepState& state, std::vector<char>& flags) const {
    const auto& n = state.particles.numberDensity;
    return flagWhere(state.particles, flags, [&](std::size_t i) { return n[i] < threshold_ * n0_; });
}

NeighbourCountSurface::NeighbourCountSurface(double spacing, double radius, double threshold)
    : radius_(radius) {
    const int reach = static_cast<int>(std::ceil(radius / spacing));
    int count = 0;
    for (int a = -reach; a <= reach; ++a)
        for (int b = -reach; b <= reach; ++b)
            if ((a != 0 || b != 0) && spacing * std::hypot(a, b) < radius) ++count;
    limit_ = threshold * count;
}

std::size_t NeighbourCountSurface::detect(const StepState& state, std::vector<char>& flags) const {
    const Particles& p = state.particles;
    return flagWhere(p, flags, [&](std::size_t i) {
        int count = 0;
        for (std::size_t k = state.neighbours.begin(i); k < state.neighbours.end(i); ++k)
            if ((p.position[state.neighbours[k]] - p.position[i]).norm() < radius_) ++count;
        return count < limit_;
    });
}

double DistributionSurface::offset(const StepState& state, std::size_t i) const {
    return neighbourMoment(state.particles.position, state.neighbours, i, kernel_.radius).norm() / kernel_.n0;
}

std::size_t DistributionSurface::detect(const StepState& state, std::vector<char>& flags) const {
    return flagWhere(state.particles, flags, [&](std::size_t i) { return onSurface(state, i); });
}

std::size_t MixedSurface::detect(const StepState& state, std::vector<char>& flags) const {
    std::vector<char> byDensity;
    density_.detect(state, byDensity);
    return flagWhere(state.particles, flags,
                     [&](std::size_t i) { return byDensity[i] || distribution_.onSurface(state, i); });
}

namespace {
NumberDensitySurface byDensity(const SchemeContext& c) {
    return NumberDensitySurface(c.numberDensity.n0, c.parameters.surfaceThreshold);
}
DistributionSurface byDistribution(const SchemeContext& c) {
    return DistributionSurface(c.numberDensity, c.parameters.spacing, c.parameters.schemes.distributionThreshold);
}
using SurfaceRegistry = Registry<FreeSurfaceScheme>;
const bool registeredDensity = SurfaceRegistry::instance().add(
    "numberDensity", [](const SchemeContext& c) { return std::make_unique<NumberDensitySurface>(byDensity(c)); });
const bool registeredCount = SurfaceRegistry::instance().add("neighbourCount", [](const SchemeContext& c) {
    return std::make_unique<NeighbourCountSurface>(c.parameters.spacing, c.numberDensity.radius,
                                                   c.parameters.schemes.neighbourCountThreshold);
});
const bool registeredDistribution = SurfaceRegistry::instance().add(
    "distribution", [](const SchemeContext& c) { return std::make_unique<DistributionSurface>(byDistribution(c)); });
const bool registeredMixed = SurfaceRegistry::instance().add("mixed", [](const SchemeContext& c) {
    return std::make_unique<MixedSurface>(byDensity(c), byDistribution(c));
});
} // namespace

} // namespace mps
