#include "mps/schemes/gradient/ConsistentGradient.hpp"
#include "mps/Parameters.hpp"

#include <Eigen/Dense>

#include <algorithm>

namespace mps {

void ConsistentGradient::compute(const StepState& state, std::vector<Vector>& result) const {
    using Matrix = Eigen::Matrix<double, dimension, dimension>;
    const Particles& p = state.particles;
    const double re = kernel_.radius;
    result.assign(p.size(), Vector::Zero());
    if (dynamicRepulsion_) {
        dynamic_.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i)
            dynamic_[i] = p.pressure[i] - state.density * state.gravity.dot(p.position[i]);
        minimum_.assign(p.size(), 0.0);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < p.size(); ++i) {
            if (!isFluid(p.kind[i])) continue;
            double lowest = dynamic_[i];
            forEachPressureNeighbour(p, state.neighbours, i, re, [&](int j, const Vector&, double) {
                lowest = std::min(lowest, dynamic_[j]);
            });
            minimum_[i] = lowest;
        }
    }
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!isFluid(p.kind[i])) continue;
        Matrix moment = Matrix::Zero();
        Vector sum = Vector::Zero();
        const double repulsion = dynamicRepulsion_
            ? std::max(0.0, dynamic_[i] - minimum_[i] - repulsionThreshold * state.density * state.gravity.norm() * spacing_)
            : 0.0;
        forEachPressureNeighbour(p, state.neighbours, i, re, [&](int j, const Vector& rij, double r) {
            const double g = re / (r * r * r); // g(r) / r^2
            moment += g * rij * rij.transpose();
            sum += g * (p.pressure[j] - p.pressure[i] + repulsion) * rij;
        });
        // Normalised so that the lattice's moment is the identity: the
        // one-sided fallback below is then the plain (uncorrected) form
        const double scale = dimension / kernel_.slope;
        moment *= scale;
        sum *= scale;
        result[i] = moment.determinant() > 0.25 ? Vector(moment.inverse() * sum) : sum;
    }
}

namespace {
const bool registered = Registry<GradientScheme>::instance().add(
    "consistent", [](const SchemeContext& c) { return std::make_unique<ConsistentGradient>(c.numberDensity); });
const bool registeredRgh = Registry<GradientScheme>::instance().add(
    "consistentRgh", [](const SchemeContext& c) { return std::make_unique<ConsistentGradient>(c.numberDensity, true, c.parameters.spacing); });
} // namespace

} // namespace mps
