#include "mps/schemes/surfacePressure/SurfacePressureConditions.hpp"

#include "mps/Parameters.hpp"
#include "mps/operators/NumberDensity.hpp"

#include <algorithm>

namespace mps {

void ZeroSurfacePressure::compute(const StepState& state, const std::vector<char>&,
                                  std::vector<double>& value) const {
    value.assign(state.particles.size(), 0.0);
}

void HydrostaticSurfacePressure::compute(const StepState& state, const std::vector<char>& surface,
                                         std::vector<double>& value) const {
    const std::vector<Vector>& x = state.particles.position;
    value.assign(x.size(), 0.0);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!surface[i]) continue;
        const Vector inward = neighbourMoment(x, state.neighbours, i, radius_);
        const double length = inward.norm();
        if (length == 0.0) continue;
        // -g . n with n = -inward / |inward|
        const double downward = gravity_.dot(inward) / length;
        value[i] = state.density * 0.5 * spacing_ * std::max(0.0, downward);
    }
}

namespace {
using SurfacePressureRegistry = Registry<SurfacePressure>;
const bool registeredZero = SurfacePressureRegistry::instance().add(
    "zero", [](const SchemeContext&) { return std::make_unique<ZeroSurfacePressure>(); });
const bool registeredHydrostatic =
    SurfacePressureRegistry::instance().add("hydrostatic", [](const SchemeContext& c) {
        return std::make_unique<HydrostaticSurfacePressure>(c.parameters.gravity, c.parameters.spacing,
                                                            c.numberDensity.radius);
    });
} // namespace

} // namespace mps
