#pragma once
// Particle data as a structure of arrays: one array per property, index i is
// one particle. `id` is stable across reordering so output can be sorted by it.
#include "mps/core/Vector.hpp"

#include <cstdint>
#include <vector>

namespace mps {

enum class ParticleKind : std::uint8_t {
    fluid = 0, // moves; all equations
    wall = 1,  // fixed or prescribed motion; in the pressure equation
    dummy = 2, // behind the wall; only fills the number-density support
};

inline constexpr int noBoundary = -1;

class Particles {
public:
    std::vector<Vector> position;       // [m]
    std::vector<Vector> velocity;       // [m/s]
    std::vector<double> pressure;       // [Pa], gauge
    std::vector<double> numberDensity;  // [-], particle number density n
    std::vector<ParticleKind> kind;
    std::vector<int> id;                // stable identity
    std::vector<int> boundary;          // owning moving boundary, or noBoundary

    std::size_t size() const { return position.size(); }

    // Append one particle; its id is the current size unless given.
    void add(const Vector& x, ParticleKind k, int boundaryIndex = noBoundary);

    // Append every particle of `other` with all its values (ids included)
    void append(const Particles& other);

    std::size_t count(ParticleKind k) const;

    // Reorder every array so that new index i holds old index order[i]; an
    // order that leaves indices out drops those particles.
    void permute(const std::vector<std::size_t>& order);

    // Keep the first n particles
    void truncate(std::size_t n);
};

inline bool isFluid(ParticleKind k) { return k == ParticleKind::fluid; }

// Particles whose pressure is an unknown: fluid and the first wall layer.
inline bool carriesPressure(ParticleKind k) { return k != ParticleKind::dummy; }

} // namespace mps
