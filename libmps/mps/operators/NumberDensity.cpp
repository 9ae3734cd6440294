#include "mps/operators/NumberDensity.hpp"

#include "mps/operators/Weight.hpp"

namespace mps {

void numberDensity(const std::vector<Vector>& positions, const NeighbourList& neighbours,
                   double radius, std::vector<double>& result) {
    result.resize(positions.size());
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < positions.size(); ++i) {
        double n = 0.0;
        for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k)
            n += weight((positions[neighbours[k]] - positions[i]).norm(), radius);
        result[i] = n;
    }
}

Vector neighbourMoment(const std::vector<Vector>& positions, const NeighbourList& neighbours,
                       std::size_t i, double radius) {
    Vector sum = Vector::Zero();
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k) {
        const Vector rij = positions[neighbours[k]] - positions[i];
        sum += rij * weight(rij.norm(), radius);
    }
    return sum;
}

} // namespace mps
