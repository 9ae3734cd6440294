#include "mpsDistribution.H"
#include "PstreamBuffers.H"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

namespace
{
    using namespace Foam;

    // The six scalars and three labels of a particle that travel
    void pack
    (
        const mps::Particles& p,
        const std::size_t i,
        DynamicList<scalar>& reals,
        DynamicList<label>& labels
    )
    {
        reals.append(p.position[i][0]);
        reals.append(p.position[i][1]);
        reals.append(p.velocity[i][0]);
        reals.append(p.velocity[i][1]);
        reals.append(p.pressure[i]);
        reals.append(p.numberDensity[i]);
        labels.append(label(p.kind[i]));
        labels.append(p.id[i]);
        labels.append(p.boundary[i]);
    }

    void unpack
    (
        const scalarList& reals,
        const labelList& labels,
        const label k,
        mps::Particles& p
    )
    {
        p.add
        (
            mps::Vector(reals[6*k], reals[6*k + 1]),
            mps::ParticleKind(labels[3*k]),
            labels[3*k + 2]
        );
        p.id.back() = labels[3*k + 1];
        p.velocity.back() = mps::Vector(reals[6*k + 2], reals[6*k + 3]);
        p.pressure.back() = reals[6*k + 4];
        p.numberDensity.back() = reals[6*k + 5];
    }
}


Foam::mpsDistribution::mpsDistribution
(
    const fvMesh& mesh,
    const scalar spacing,
    const scalar zMid
)
:
    mesh_(mesh),
    spacing_(spacing),
    zMid_(zMid),
    cells_(mesh, polyMesh::CELL_TETS)
{
    const label n = Pstream::nProcs();
    const boundBox local(mesh.points(), false);
    scalarList boxes(4*n, scalar(0));
    const label me = Pstream::myProcNo();
    boxes[4*me] = local.min().x();
    boxes[4*me + 1] = local.min().y();
    boxes[4*me + 2] = local.max().x();
    boxes[4*me + 3] = local.max().y();
    if (Pstream::parRun()) reduce(boxes, sumOp<scalarList>());
    for (label q = 0; q < n; ++q)
    {
        meshBoxes_.push_back
        ({boxes[4*q], boxes[4*q + 1], boxes[4*q + 2], boxes[4*q + 3]});
    }
    send_.resize(n);
    ghostStart_.assign(n, 0);
    ghostCount_.assign(n, 0);
}


bool Foam::mpsDistribution::inMyCells(const mps::Vector& x) const
{
    // polyMesh::findCell's test without its sweep over every cell for a
    // point it does not find near (every particle bound for another
    // processor)
    return cells_.findCell(point(x[0], x[1], zMid_)) >= 0;
}


void Foam::mpsDistribution::keepOwned
(
    mps::Particles& particles,
    const std::size_t owned,
    std::vector<std::size_t>& kept
)
{
    particles.truncate(owned);
    kept.resize(owned);
    for (std::size_t i = 0; i < owned; ++i) kept[i] = i;
}


void Foam::mpsDistribution::migrate
(
    mps::Particles& p,
    const std::size_t owned,
    std::vector<std::size_t>& kept
)
{
    p.truncate(owned);
    const label n = Pstream::nProcs(), me = Pstream::myProcNo();
    // Every owned fluid particle is looked up: between migrations (every
    // few steps) a particle may have travelled any distance from where it
    // was last found
    const box& mine = meshBoxes_[me];
    std::vector<std::size_t> candidates;
    for (std::size_t i = 0; i < owned; ++i)
    {
        if
        (
            mps::isFluid(p.kind[i])
         && (!mine.near(p.position[i], 0) || !inMyCells(p.position[i]))
        )
        {
            candidates.push_back(i);
        }
    }
    if (returnReduce(label(candidates.size()), sumOp<label>()) == 0)
    {
        keepOwned(p, owned, kept);
        return;
    }
    kept.clear();

    // 1. Offer each candidate to the processors whose mesh box holds it
    std::vector<DynamicList<scalar>> reals(n);
    std::vector<DynamicList<label>> labels(n), offered(n);
    for (const std::size_t i : candidates)
    {
        for (label q = 0; q < n; ++q)
        {
            if (q != me && meshBoxes_[q].near(p.position[i], spacing_))
            {
                pack(p, i, reals[q], labels[q]);
                offered[q].append(label(i));
            }
        }
    }
    std::vector<scalarList> gotReals(n);
    std::vector<labelList> gotLabels(n), gotIndex(n);
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || offered[q].empty()) continue;
            UOPstream os(q, buffers);
            os << scalarList(reals[q]) << labelList(labels[q]) << labelList(offered[q]);
        }
        labelList sizes;
        buffers.finishedSends(sizes);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || !sizes[q]) continue;
            UIPstream is(q, buffers);
            is >> gotReals[q] >> gotLabels[q] >> gotIndex[q];
        }
    }

    // 2. Answer which offers lie in this processor's cells
    std::vector<labelList> accepted(n);
    {
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || gotIndex[q].empty()) continue;
            DynamicList<label> yes;
            forAll(gotIndex[q], k)
            {
                if (inMyCells(mps::Vector(gotReals[q][6*k], gotReals[q][6*k + 1])))
                {
                    yes.append(gotIndex[q][k]);
                }
            }
            UOPstream os(q, buffers);
            os << labelList(yes);
        }
        labelList sizes;
        buffers.finishedSends(sizes);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || !sizes[q]) continue;
            UIPstream is(q, buffers);
            is >> accepted[q];
        }
    }

    // 3. The lowest processor that accepted takes it; tell it
    std::vector<label> goesTo(owned, -1);
    for (label q = n - 1; q >= 0; --q)
    {
        for (const label i : accepted[q]) goesTo[i] = q;
    }
    std::vector<labelList> confirmed(n);
    {
        std::vector<DynamicList<label>> taken(n);
        for (const std::size_t i : candidates)
        {
            if (goesTo[i] >= 0) taken[goesTo[i]].append(label(i));
        }
        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || taken[q].empty()) continue;
            UOPstream os(q, buffers);
            os << labelList(taken[q]);
        }
        labelList sizes;
        buffers.finishedSends(sizes);
        for (label q = 0; q < n; ++q)
        {
            if (q == me || !sizes[q]) continue;
            UIPstream is(q, buffers);
            is >> confirmed[q];
        }
    }

    // The particles that stay, then the arrivals in processor order
    for (std::size_t i = 0; i < owned; ++i)
    {
        if (goesTo[i] < 0) kept.push_back(i);
    }
    p.permute(kept);
    for (label q = 0; q < n; ++q)
    {
        if (confirmed[q].empty()) continue;
        const std::unordered_set<label> take(confirmed[q].begin(), confirmed[q].end());
        forAll(gotIndex[q], k)
        {
            if (take.count(gotIndex[q][k])) unpack(gotReals[q], gotLabels[q], k, p);
        }
    }
}


void Foam::mpsDistribution::appendGhosts(mps::Particles& p, const scalar halo)
{
    const label n = Pstream::nProcs(), me = Pstream::myProcNo();
    // Each processor's region: its mesh box and its owned particles
    box region = meshBoxes_[me];
    for (std::size_t i = 0; i < owned_; ++i)
    {
        region.xmin = Foam::min(region.xmin, p.position[i][0]);
        region.ymin = Foam::min(region.ymin, p.position[i][1]);
        region.xmax = Foam::max(region.xmax, p.position[i][0]);
        region.ymax = Foam::max(region.ymax, p.position[i][1]);
    }
    scalarList boxes(4*n, scalar(0));
    boxes[4*me] = region.xmin;
    boxes[4*me + 1] = region.ymin;
    boxes[4*me + 2] = region.xmax;
    boxes[4*me + 3] = region.ymax;
    reduce(boxes, sumOp<scalarList>());

    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < n; ++q)
    {
        send_[q].clear();
        if (q == me) continue;
        const box other{boxes[4*q], boxes[4*q + 1], boxes[4*q + 2], boxes[4*q + 3]};
        DynamicList<scalar> reals;
        DynamicList<label> labels;
        for (std::size_t i = 0; i < owned_; ++i)
        {
            if (other.near(p.position[i], halo))
            {
                send_[q].push_back(i);
                pack(p, i, reals, labels);
            }
        }
        if (send_[q].empty()) continue;
        UOPstream os(q, buffers);
        os << scalarList(reals) << labelList(labels);
    }
    labelList sizes;
    buffers.finishedSends(sizes);
    for (label q = 0; q < n; ++q)
    {
        ghostStart_[q] = p.size();
        ghostCount_[q] = 0;
        if (q == me || !sizes[q]) continue;
        UIPstream is(q, buffers);
        scalarList reals;
        labelList labels;
        is >> reals >> labels;
        const label count = labels.size()/3;
        for (label k = 0; k < count; ++k) unpack(reals, labels, k, p);
        ghostCount_[q] = count;
    }
}


std::size_t Foam::mpsDistribution::redistribute
(
    mps::Particles& particles,
    const std::size_t owned,
    const double halo,
    std::vector<std::size_t>& kept,
    const bool migrateNow
)
{
    if (migrateNow)
    {
        migrate(particles, owned, kept);
    }
    else
    {
        keepOwned(particles, owned, kept);
    }
    owned_ = particles.size();
    appendGhosts(particles, halo);
    return owned_;
}


template<class Values, class Pack, class Unpack>
void Foam::mpsDistribution::refreshWith
(
    Values& values,
    Pack packValue,
    Unpack unpackValue
) const
{
    const label n = Pstream::nProcs(), me = Pstream::myProcNo();
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    for (label q = 0; q < n; ++q)
    {
        if (q == me || send_[q].empty()) continue;
        UOPstream os(q, buffers);
        packValue(os, values, send_[q]);
    }
    labelList sizes;
    buffers.finishedSends(sizes);
    for (label q = 0; q < n; ++q)
    {
        if (q == me || !sizes[q]) continue;
        UIPstream is(q, buffers);
        unpackValue(is, values, ghostStart_[q], ghostCount_[q]);
    }
}


void Foam::mpsDistribution::refresh(std::vector<double>& values) const
{
    refreshWith
    (
        values,
        [](Ostream& os, const std::vector<double>& v, const std::vector<std::size_t>& idx)
        {
            scalarList out(idx.size());
            forAll(out, k) out[k] = v[idx[k]];
            os << out;
        },
        [](Istream& is, std::vector<double>& v, std::size_t start, std::size_t count)
        {
            scalarList in(is);
            for (std::size_t k = 0; k < count; ++k) v[start + k] = in[k];
        }
    );
}


void Foam::mpsDistribution::refresh(std::vector<mps::Vector>& values) const
{
    std::vector<mps::Vector>* arrays[1] = {&values};
    refreshVectors(arrays, 1);
}


void Foam::mpsDistribution::refresh(std::vector<char>& values) const
{
    refreshWith
    (
        values,
        [](Ostream& os, const std::vector<char>& v, const std::vector<std::size_t>& idx)
        {
            labelList out(idx.size());
            forAll(out, k) out[k] = v[idx[k]];
            os << out;
        },
        [](Istream& is, std::vector<char>& v, std::size_t start, std::size_t count)
        {
            labelList in(is);
            for (std::size_t k = 0; k < count; ++k) v[start + k] = char(in[k]);
        }
    );
}


void Foam::mpsDistribution::refresh(std::vector<int>& values) const
{
    refreshWith
    (
        values,
        [](Ostream& os, const std::vector<int>& v, const std::vector<std::size_t>& idx)
        {
            labelList out(idx.size());
            forAll(out, k) out[k] = v[idx[k]];
            os << out;
        },
        [](Istream& is, std::vector<int>& v, std::size_t start, std::size_t count)
        {
            labelList in(is);
            for (std::size_t k = 0; k < count; ++k) v[start + k] = in[k];
        }
    );
}


void Foam::mpsDistribution::refresh
(
    std::vector<mps::Vector>& first,
    std::vector<mps::Vector>& second
) const
{
    std::vector<mps::Vector>* arrays[2] = {&first, &second};
    refreshVectors(arrays, 2);
}


void Foam::mpsDistribution::refreshVectors
(
    std::vector<mps::Vector>* const* arrays,
    const label count
) const
{
    // The arrays' values of each ghost side by side in one message: 2 count
    // scalars a ghost
    const label width = 2*count;
    refreshWith
    (
        arrays,
        [&](Ostream& os, std::vector<mps::Vector>* const* v, const std::vector<std::size_t>& idx)
        {
            scalarList out(width*idx.size());
            forAll(idx, k)
            {
                for (label a = 0; a < count; ++a)
                {
                    out[width*k + 2*a] = (*v[a])[idx[k]][0];
                    out[width*k + 2*a + 1] = (*v[a])[idx[k]][1];
                }
            }
            os << out;
        },
        [&](Istream& is, std::vector<mps::Vector>* const* v, std::size_t start, std::size_t n)
        {
            scalarList in(is);
            for (std::size_t k = 0; k < n; ++k)
            {
                for (label a = 0; a < count; ++a)
                {
                    (*v[a])[start + k] =
                        mps::Vector(in[width*k + 2*a], in[width*k + 2*a + 1]);
                }
            }
        }
    );
}


double Foam::mpsDistribution::max(const double value) const
{
    return returnReduce(value, maxOp<scalar>());
}


double Foam::mpsDistribution::sum(const double value) const
{
    return returnReduce(value, sumOp<scalar>());
}


long Foam::mpsDistribution::sum(const long value) const
{
    return returnReduce(label(value), sumOp<label>());
}


long Foam::mpsDistribution::offset(const long value) const
{
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = label(value);
    reduce(counts, sumOp<labelList>());
    long before = 0;
    for (label q = 0; q < Pstream::myProcNo(); ++q) before += counts[q];
    return before;
}


Foam::label Foam::mpsDistribution::dropDuplicates
(
    mps::Particles& particles,
    const scalar halo
)
{
    if (!Pstream::parRun()) return 0;
    owned_ = particles.size();
    appendGhosts(particles, halo);
    // Every other processor's copy of a lattice point, by id: the lower
    // processor keeps the particle; where two processors classify it
    // differently (one sees only the part of a wall up to the cut, so its
    // distance to the wall is too long) the wall layer wins, as the whole
    // wall gives it in a serial run
    std::unordered_map<label, label> lowerKind, anyKind;
    for (label q = 0; q < Pstream::nProcs(); ++q)
    {
        for (std::size_t k = 0; k < ghostCount_[q]; ++k)
        {
            const std::size_t g = ghostStart_[q] + k;
            const label id = particles.id[g], kind = label(particles.kind[g]);
            auto put = [&](std::unordered_map<label, label>& m)
            {
                auto it = m.find(id);
                if (it == m.end()) m[id] = kind;
                else it->second = Foam::min(it->second, kind);
            };
            put(anyKind);
            if (q < Pstream::myProcNo()) put(lowerKind);
        }
    }
    // A fluid lattice point on a face between two processors' cells (a
    // mesh whose faces are not the lattice's lines: a slope's) is in the
    // cells of both: the lower processor keeps it too
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < owned_; ++i)
    {
        if (lowerKind.count(particles.id[i])) continue;
        if (mps::isFluid(particles.kind[i])) { keep.push_back(i); continue; }
        const auto other = anyKind.find(particles.id[i]);
        if (other != anyKind.end() && other->second < label(particles.kind[i]))
        {
            particles.kind[i] = mps::ParticleKind(other->second);
        }
        keep.push_back(i);
    }
    const label dropped = label(owned_ - keep.size());
    particles.permute(keep);
    owned_ = particles.size();
    for (auto& s : send_) s.clear();
    return dropped;
}
