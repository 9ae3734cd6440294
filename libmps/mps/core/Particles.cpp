#include "mps/core/Particles.hpp"

#include <algorithm>

namespace mps {

void Particles::add(const Vector& x, ParticleKind k, int boundaryIndex) {
    id.push_back(static_cast<int>(position.size()));
    position.push_back(x);
    velocity.push_back(Vector::Zero());
    pressure.push_back(0.0);
    numberDensity.push_back(0.0);
    kind.push_back(k);
    boundary.push_back(boundaryIndex);
}

void Particles::append(const Particles& other) {
    auto extend = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
    extend(position, other.position);
    extend(velocity, other.velocity);
    extend(pressure, other.pressure);
    extend(numberDensity, other.numberDensity);
    extend(kind, other.kind);
    extend(id, other.id);
    extend(boundary, other.boundary);
}

std::size_t Particles::count(ParticleKind k) const {
    return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

namespace {
template <class T> void applyOrder(std::vector<T>& values, const std::vector<std::size_t>& order) {
    std::vector<T> reordered;
    reordered.reserve(values.size());
    for (std::size_t source : order) reordered.push_back(values[source]);
    values.swap(reordered);
}
} // namespace

void Particles::permute(const std::vector<std::size_t>& order) {
    applyOrder(position, order);
    applyOrder(velocity, order);
    applyOrder(pressure, order);
    applyOrder(numberDensity, order);
    applyOrder(kind, order);
    applyOrder(id, order);
    applyOrder(boundary, order);
}

void Particles::truncate(std::size_t n) {
    if (n >= size()) return;
    position.resize(n);
    velocity.resize(n);
    pressure.resize(n);
    numberDensity.resize(n);
    kind.resize(n);
    id.resize(n);
    boundary.resize(n);
}

} // namespace mps
