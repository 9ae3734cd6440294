#pragma once
// A run split over processes (a decomposed OpenFOAM case): which particles
// this process owns, and how it sees the other processes' particles near its
// own part of the domain. libmps asks at fixed points of the step
// (Simulation::advance); the application that owns the decomposition
// implements it (mpsFoam: OpenFOAM's Pstream, mpsFoam/mpsParallel). A serial
// run is this base class: one process owns every particle and has no ghosts.
//
// Particles are stored owned first, then ghosts: copies of other processes'
// particles within the halo of this one, refreshed from their owners after
// each stage of the step that changes what the next stage reads, so every
// operator of an owned particle sees the same neighbours with the same values
// as in a serial run. Only owned particles are advanced, written and counted.
#include "mps/core/Particles.hpp"

#include <cstddef>
#include <numeric>
#include <vector>

namespace mps {

class Distribution {
public:
    virtual ~Distribution() = default;

    virtual bool parallel() const { return false; }

    // The start of a step (and the start of a run): if `migrate`, the owned
    // fluid particles that left this process's part of the domain go to
    // their new owners and theirs arrive; then the ghosts are appended: every
    // particle of another process within `halo` [m] of this process's region
    // (its part of the domain and its owned particles, wherever they are). A
    // step without migration keeps every process's owned particles, so the
    // pressure equation keeps its rows (and BoomerAMG its hierarchy); an
    // owned particle then may lie a few steps' travel beyond its process's
    // part, which the ghosts cover. On entry particles holds `owned` owned
    // particles followed by the last ghosts; on return the owned particles
    // kept (in their order), the arrivals, then the ghosts. `kept` gets the
    // old indices of the owned particles kept. Returns the new number of
    // owned particles.
    virtual std::size_t redistribute(Particles& particles, std::size_t owned, double /*halo*/,
                                     std::vector<std::size_t>& kept, bool /*migrate*/ = true) {
        kept.resize(owned);
        std::iota(kept.begin(), kept.end(), std::size_t(0));
        if (particles.size() != owned) particles.permute(kept);
        return owned;
    }

    // Copy each ghost's value from its owner (the values of index >= the
    // owned count are overwritten; the arrays hold one value per particle)
    virtual void refresh(std::vector<double>&) const {}
    virtual void refresh(std::vector<Vector>&) const {}
    virtual void refresh(std::vector<char>&) const {}
    virtual void refresh(std::vector<int>&) const {}
    // Two arrays in one exchange (positions and velocities)
    virtual void refresh(std::vector<Vector>&, std::vector<Vector>&) const {}

    // Over all processes
    virtual double max(double value) const { return value; }
    virtual double sum(double value) const { return value; }
    virtual long sum(long value) const { return value; }
    // The sum of `value` over the processes before this one
    virtual long offset(long /*value*/) const { return 0; }
};

// The one serial distribution every Simulation without another uses
inline Distribution& serialDistribution() {
    static Distribution serial;
    return serial;
}

} // namespace mps
