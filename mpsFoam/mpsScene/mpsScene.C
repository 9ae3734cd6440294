#include "mpsScene.H"
#include "wallPolyPatch.H"
#include "emptyPolyPatch.H"
#include "processorPolyPatch.H"
#include "mpsWallMotion.H"
#include "mpsWater.H"
#include "mps/scene/Lattice.hpp"
#include "mps/operators/Kernel.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace
{
    // Whether the segment a-b meets the box [lo, hi] (Liang & Barsky's
    // clipping: the parameter range of the segment inside each slab)
    bool segmentCrossesBox
    (
        const mps::Vector& a,
        const mps::Vector& b,
        const mps::Vector& lo,
        const mps::Vector& hi
    )
    {
        double t0 = 0, t1 = 1;
        for (const int axis : {0, 1})
        {
            const double d = b[axis] - a[axis];
            if (d == 0)
            {
                if (a[axis] < lo[axis] || a[axis] > hi[axis]) return false;
                continue;
            }
            double ta = (lo[axis] - a[axis])/d, tb = (hi[axis] - a[axis])/d;
            if (ta > tb) std::swap(ta, tb);
            t0 = std::max(t0, ta);
            t1 = std::min(t1, tb);
            if (t0 > t1) return false;
        }
        return true;
    }

    Foam::scalar segmentDistance
    (
        const mps::Vector& x,
        const mps::Vector& a,
        const mps::Vector& b
    )
    {
        const mps::Vector ab = b - a;
        const Foam::scalar len2 = ab.squaredNorm();
        const Foam::scalar t =
            len2 > 0 ? std::clamp((x - a).dot(ab)/len2, 0.0, 1.0) : 0.0;
        return (x - (a + t*ab)).norm();
    }
}


Foam::mpsScene::mpsScene(const fvMesh& mesh, const mpsSettings& settings)
:
    mesh_(mesh),
    settings_(settings),
    origin_(mesh.bounds().min().x(), mesh.bounds().min().y()),
    zMid_(0.5*(mesh.bounds().min().z() + mesh.bounds().max().z())),
    boundaryOfPatch_(mesh.boundaryMesh().size(), mps::noBoundary),
    insideGrid_(mesh, polyMesh::FACE_PLANES)
{
    if (mesh.nSolutionD() != 2)
    {
        FatalErrorInFunction
            << "mpsFoam solves 2D cases (x-y plane, empty front and back);"
            << " this mesh has " << mesh.nSolutionD() << " solution directions"
            << exit(FatalError);
    }

    const wordList moving = mpsWallMotion::patchNames(settings.dict());
    forAll(moving, i)
    {
        const label patchi = mesh.boundaryMesh().findPatchID(moving[i]);
        if (patchi < 0)
        {
            FatalIOErrorInFunction(settings.dict())
                << "movingWalls: no patch named " << moving[i] << nl
                << "    patches: " << flatOutput(mesh.boundaryMesh().names())
                << exit(FatalIOError);
        }
        boundaryOfPatch_[patchi] = i;
    }

    collectSegments();
    bucketSegments();
    joinWallLines();
    checkLattice();
    // The tets the cell searches test, built here on every processor
    // together (the tets' base points take a parallel exchange)
    (void)mesh_.tetBasePtIs();
}


void Foam::mpsScene::collectSegments()
{
    const pointField& pts = mesh_.points();
    bool anyWall = false;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<emptyPolyPatch>(pp)) continue;
        const bool wall = isA<wallPolyPatch>(pp);
        const bool processor = isA<processorPolyPatch>(pp);
        anyWall = anyWall || wall;
        for (const face& f : pp)
        {
            // A boundary face of the extruded 2D mesh: its vertices on the
            // front plane (z below the middle) form the 2D segment.
            std::vector<mps::Vector> front;
            for (const label pi : f)
            {
                if (pts[pi].z() < zMid_)
                {
                    front.emplace_back(pts[pi].x(), pts[pi].y());
                }
            }
            if (front.size() == 2)
            {
                // A boundary face's area vector points out of the mesh
                const vector n = f.areaNormal(pts);
                const mps::Vector inward = -mps::Vector(n.x(), n.y()).normalized();
                segments_.push_back
                (
                    {front[0], front[1], inward, pp.index(), wall, processor}
                );
            }
        }
    }
    if (!returnReduce(anyWall, orOp<bool>()))
    {
        FatalErrorInFunction
            << "the mesh has no wall-type patch: MPS needs walls to place"
            << " wall particles on; patches: "
            << flatOutput(mesh_.boundaryMesh().names()) << exit(FatalError);
    }
}


void Foam::mpsScene::joinWallLines()
{
    // Every processor's wall segments to every processor, so the lines (and
    // the particles laid along them) are the whole mesh's, as in serial
    List<scalarList> all(Pstream::nProcs());
    scalarList& mine = all[Pstream::myProcNo()];
    for (const segment& s : segments_)
    {
        if (!s.wall) continue;
        for (const scalar v : {s.a[0], s.a[1], s.b[0], s.b[1], s.inward[0], s.inward[1]})
        {
            mine.append(v);
        }
        mine.append(scalar(s.patchi));
    }
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    std::vector<mps::WallLine> pieces;
    for (const scalarList& part : all)
    {
        for (label k = 0; k + 6 < part.size(); k += 7)
        {
            mps::WallLine line;
            line.a = mps::Vector(part[k], part[k + 1]);
            line.b = mps::Vector(part[k + 2], part[k + 3]);
            line.inward = mps::Vector(part[k + 4], part[k + 5]);
            line.group = label(std::lround(part[k + 6]));
            pieces.push_back(line);
        }
    }
    const scalar l0 = settings_.spacing();
    wallLines_ = mps::joinCollinear(pieces, 1e-6*l0, 1e-3*l0);
    const scalar ratio = settings_.parameters().numberDensityRadius;
    const scalar n0 = mps::Kernel::forSquareLattice(l0, ratio).n0;
    rowOffsets_.assign(wallLines_.size(), 0.5);
    for (std::size_t k = 0; k < wallLines_.size(); ++k)
    {
        const mps::WallLine& line = wallLines_[k];
        if (!line.sloped()) continue;
        const mps::RowOffset row = mps::numberDensityRowOffset
        (
            line, origin_, l0, ratio, n0, int(settings_.wallLayers())
        );
        rowOffsets_[k] = row.offset;
        const mps::Vector d = line.b - line.a;
        Info<< "Sloped wall " << mesh_.boundaryMesh()[line.group].name()
            << " from (" << line.a[0] << ' ' << line.a[1] << ") to ("
            << line.b[0] << ' ' << line.b[1] << "), 1:"
            << std::abs(d[0]/d[1]) << ": wall and dummy particles along"
            << " its line, the first row " << row.offset << " l0 behind"
            << " it (the first fluid row's number density "
            << row.density << " n0 on average, at most " << row.largest
            << " n0)" << nl;
    }
}


void Foam::mpsScene::checkLattice() const
{
    // A wall lies on the lattice when its line does (the coordinate an
    // axis-aligned wall holds constant is a whole number of spacings from
    // the origin) and so do its corners and ends; the vertices in between
    // belong to the mesh, not the geometry, and may fall anywhere.
    const scalar l0 = settings_.spacing();
    const scalar tol = 1e-6;
    auto offLattice = [&](scalar value, int axis)
    {
        const scalar steps = (value - origin_[axis])/l0;
        return std::abs(steps - std::round(steps))
            > tol*std::max(1.0, std::abs(steps));
    };
    auto fail = [&](const segment& s, const mps::Vector& v, const char* what)
    {
        FatalIOErrorInFunction(settings_.dict())
            << "particleSpacing " << l0 << " does not fit the geometry: "
            << what << " (" << v[0] << ' ' << v[1] << ") of wall patch "
            << mesh_.boundaryMesh()[s.patchi].name()
            << " lies off the particle lattice." << nl
            << "    Walls must lie a whole number of spacings from the"
            << " mesh's lower corner (" << origin_[0] << ' ' << origin_[1]
            << ")" << exit(FatalIOError);
    };

    // Directions of the wall segments meeting at each vertex
    std::map<std::pair<long, long>, std::vector<int>> meeting;
    auto key = [&](const mps::Vector& v)
    {
        return std::make_pair
        (
            std::lround((v[0] - origin_[0])/(1e-3*l0)),
            std::lround((v[1] - origin_[1])/(1e-3*l0))
        );
    };
    // A wall vertex on a processor patch is inside the whole mesh's wall
    // (the wall goes on in the next processor's part): not a corner
    std::map<std::pair<long, long>, bool> cut;
    for (const segment& s : segments_)
    {
        if (s.processor) cut[key(s.a)] = cut[key(s.b)] = true;
    }
    for (const segment& s : segments_)
    {
        if (s.processor) continue;
        const mps::Vector d = s.b - s.a;
        const int direction = !s.wall ? -1
            : std::abs(d[1]) <= tol*d.norm() ? 0
            : std::abs(d[0]) <= tol*d.norm() ? 1 : 2;
        meeting[key(s.a)].push_back(direction);
        meeting[key(s.b)].push_back(direction);
        if (direction == 0 && offLattice(s.a[1], 1)) fail(s, s.a, "the wall line through");
        if (direction == 1 && offLattice(s.a[0], 0)) fail(s, s.a, "the wall line through");
    }
    for (const segment& s : segments_)
    {
        if (!s.wall) continue;
        for (const mps::Vector& v : {s.a, s.b})
        {
            const std::vector<int>& dirs = meeting[key(v)];
            // An end of a sloped wall may lie anywhere: the particles
            // behind it follow its line, not the lattice
            const bool sloped =
                std::find(dirs.begin(), dirs.end(), 2) != dirs.end();
            const bool straightThrough =
                (dirs.size() == 2 && dirs[0] == dirs[1] && dirs[0] >= 0)
             || cut.count(key(v)) || sloped;
            if (!straightThrough && (offLattice(v[0], 0) || offLattice(v[1], 1)))
            {
                fail(s, v, "the corner or end");
            }
        }
    }
}


void Foam::mpsScene::bucketSegments()
{
    if (segments_.empty()) return;
    mps::Vector lo = segments_.front().a, hi = lo;
    for (const segment& s : segments_)
    {
        for (const mps::Vector& v : {s.a, s.b})
        {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
    }
    // About one bucket per segment, none smaller than a particle spacing
    const mps::Vector size = hi - lo;
    bucketSide_ = std::max
    (
        settings_.spacing(),
        std::sqrt(size[0]*size[1]/segments_.size())
    );
    bucketLower_ = lo;
    bucketColumns_ = long(size[0]/bucketSide_) + 1;
    bucketRows_ = long(size[1]/bucketSide_) + 1;
    segmentBuckets_.assign(bucketColumns_*bucketRows_, {});
    forAll(segments_, k)
    {
        const segment& s = segments_[k];
        const mps::Vector a = (s.a.cwiseMin(s.b) - lo)/bucketSide_;
        const mps::Vector b = (s.a.cwiseMax(s.b) - lo)/bucketSide_;
        for (long j = long(a[1]); j <= std::min(long(b[1]), bucketRows_ - 1); ++j)
        {
            for (long i = long(a[0]); i <= std::min(long(b[0]), bucketColumns_ - 1); ++i)
            {
                segmentBuckets_[j*bucketColumns_ + i].push_back(k);
            }
        }
    }
}


std::pair<Foam::scalar, const Foam::mpsScene::segment*>
Foam::mpsScene::nearest(const mps::Vector& x) const
{
    // The candidates: the segments in the buckets of rings of growing
    // (Chebyshev) radius r around x's bucket, until the nearest found is
    // closer than any bucket of the next ring (r h away at least), by more
    // than the tie tolerance; then the scan below over them in index
    // order, which picks what a scan of every segment picks (no segment,
    // no bucket: no candidate either way)
    std::vector<label> candidates;
    if (!segmentBuckets_.empty())
    {
        const long bi = long(std::floor((x[0] - bucketLower_[0])/bucketSide_));
        const long bj = long(std::floor((x[1] - bucketLower_[1])/bucketSide_));
        scalar closest = GREAT;
        for (long r = 0; ; ++r)
        {
            for (long j = std::max(bj - r, 0L); j <= std::min(bj + r, bucketRows_ - 1); ++j)
            {
                const bool edgeRow = (j == bj - r || j == bj + r);
                for (long i = std::max(bi - r, 0L); i <= std::min(bi + r, bucketColumns_ - 1); ++i)
                {
                    if (!edgeRow && i != bi - r && i != bi + r) continue;
                    for (const label k : segmentBuckets_[j*bucketColumns_ + i])
                    {
                        candidates.push_back(k);
                        closest = std::min
                        (
                            closest,
                            segmentDistance(x, segments_[k].a, segments_[k].b)
                        );
                    }
                }
            }
            const bool allSeen =
                bi - r <= 0 && bj - r <= 0
             && bi + r >= bucketColumns_ - 1 && bj + r >= bucketRows_ - 1;
            if (allSeen || closest + 2*SMALL < r*bucketSide_) break;
        }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    }

    scalar best = GREAT;
    const segment* nearestSegment = nullptr;
    for (const label k : candidates)
    {
        const segment& s = segments_[k];
        const scalar d = segmentDistance(x, s.a, s.b);
        // On a tie (a corner) a wall beats an open patch, so the wall layers
        // reach up to the open boundary, and a fixed wall beats a moving
        // one, so the corner behind a paddle stays with the floor.
        const auto rank = [this](const segment* t)
        {
            return !t ? 0 : t->processor ? 1 : !t->wall ? 2
                 : boundaryOfPatch_[t->patchi] != mps::noBoundary ? 3 : 4;
        };
        if (d < best - SMALL || (d < best + SMALL && rank(&s) > rank(nearestSegment)))
        {
            best = d;
            nearestSegment = &s;
        }
    }
    return {best, nearestSegment};
}


mps::Particles Foam::mpsScene::build(const volScalarField& water) const
{
    const scalar l0 = settings_.spacing();
    const mps::LatticeSpec lattice{l0, origin_, int(settings_.wallLayers())};
    const mps::Box inside = partBox();
    const latticeCells& cells = latticeCellMap();
    auto cellOf = [&](const mps::Vector& x) { return cells.at(x, l0); };

    // A lattice point is fluid where the field puts water at the point
    // itself, not where its cell is more than half full (mpsWater.H)
    const mpsWater waterAt(mesh_, water);
    mps::Particles particles;
    mps::addFluidParticles
    (
        particles, lattice, inside,
        [&](const mps::Vector& x)
        {
            const label celli = cellOf(x);
            return celli >= 0 && waterAt.at(celli, x) && !besideSlopedWall(x);
        }
    );
    if (returnReduce(label(particles.size()), sumOp<label>()) == 0)
    {
        FatalErrorInFunction
            << "no water: " << water.name() << " puts water at no"
            << " lattice point of spacing " << l0 << nl
            << "    Run setFields first, or check setFieldsDict"
            << exit(FatalError);
    }
    checkWaterThickness(particles);
    // Ids are lattice indices: the same particle has the same id in a
    // serial and a decomposed run, and no two processors give one id twice
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.id[i] = latticeId(particles.position[i]);
    }
    particles.append(buildWalls());
    return particles;
}


mps::Box Foam::mpsScene::partBox() const
{
    const boundBox bb(mesh_.points(), false);
    return
    {
        mps::Vector(bb.min().x(), bb.min().y()),
        mps::Vector(bb.max().x(), bb.max().y())
    };
}


mps::Particles Foam::mpsScene::buildWalls() const
{
    const scalar l0 = settings_.spacing();
    const label layers = settings_.wallLayers();
    const mps::LatticeSpec lattice{l0, origin_, int(layers)};
    const mps::Box inside = partBox();
    const latticeCells& cells = latticeCellMap();
    auto cellOf = [&](const mps::Vector& x) { return cells.at(x, l0); };
    mps::Particles particles;

    // Wall and dummy particles, grouped by the patch they stand behind so
    // a moving wall's particles carry its boundary index.
    const scalar margin = layers*l0;
    const mps::Box around
    {
        inside.lower - mps::Vector::Constant(margin),
        inside.upper + mps::Vector::Constant(margin)
    };
    mps::Particles wallParticles;
    mps::addWallParticles
    (
        wallParticles, lattice, around,
        [&](const mps::Vector& x)
        {
            return cellOf(x) >= 0 ? 0.0 : nearest(x).first;
        },
        [&](const mps::Vector& x)
        {
            const segment* s = nearest(x).second;
            return s && s->wall && !mps::behindSlopedLine(wallLines_, x, l0);
        }
    );
    for (std::size_t i = 0; i < wallParticles.size(); ++i)
    {
        const mps::Vector& x = wallParticles.position[i];
        const int b = boundaryOfPatch_[nearest(x).second->patchi];
        particles.add(x, wallParticles.kind[i], b);
    }
    // Ids are lattice indices: the same particle has the same id in a
    // serial and a decomposed run, and no two processors give one id twice
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        particles.id[i] = latticeId(particles.position[i]);
    }
    const mps::Particles sloped =
        slopedWallParticles(wallParticles, around.lower, around.upper);
    for (std::size_t i = 0; i < sloped.size(); ++i)
    {
        particles.add(sloped.position[i], sloped.kind[i], sloped.boundary[i]);
        particles.id.back() = offLatticeId(sloped.position[i]);
    }
    return particles;
}


bool Foam::mpsScene::besideSlopedWall(const mps::Vector& x) const
{
    const scalar gap = mps::fluidGap*settings_.spacing()*(1 - 1e-6);
    for (const mps::WallLine& line : wallLines_)
    {
        if (line.sloped() && line.distance(x).first < gap) return true;
    }
    return false;
}


mps::Particles Foam::mpsScene::slopedWallParticles
(
    const mps::Particles& lattice,
    const mps::Vector& lower,
    const mps::Vector& upper
) const
{
    const scalar l0 = settings_.spacing();
    const int layers = int(settings_.wallLayers());
    // The rows of every sloped line, the wall rows first: thinning keeps the
    // earlier of two particles too close together
    std::vector<mps::LinePoint> rows;
    for (std::size_t k = 0; k < wallLines_.size(); ++k)
    {
        if (!wallLines_[k].sloped()) continue;
        for (const mps::LinePoint& p : mps::layBehindLine(wallLines_[k], int(k), l0, layers, rowOffsets_[k]))
        {
            const mps::Vector& x = p.x;
            if ((x.array() < lower.array()).any() || (x.array() > upper.array()).any()) continue;
            // This line's own side of a corner, in the solid, here
            if (mps::nearestLine(wallLines_, x).first != p.line) continue;
            if (inMesh(x)) continue;
            const segment* s = nearest(x).second;
            if (!s || !s->wall) continue;
            rows.push_back(p);
        }
    }
    std::stable_sort(rows.begin(), rows.end(), [](const mps::LinePoint& p, const mps::LinePoint& q)
    {
        return p.layer < q.layer;
    });
    std::vector<mps::Vector> candidates;
    for (const mps::LinePoint& p : rows) candidates.push_back(p.x);
    mps::Particles out;
    for (const std::size_t k : mps::thinWallParticles(lattice.position, candidates, l0))
    {
        const mps::LinePoint& p = rows[k];
        out.add
        (
            p.x,
            p.layer == 0 ? mps::ParticleKind::wall : mps::ParticleKind::dummy,
            boundaryOfPatch_[wallLines_[p.line].group]
        );
    }
    return out;
}


int Foam::mpsScene::latticeId(const mps::Vector& x) const
{
    return idOn(x, 1, 0);
}


int Foam::mpsScene::offLatticeId(const mps::Vector& x) const
{
    // After every id of the lattice (with its wall layers), a lattice four
    // times finer: particles thinned to 0.6 l0 apart never share a square
    // of l0/4 (its diagonal is 0.35 l0)
    const auto [columns, rows] = latticeExtent();
    return idOn(x, 4, columns*rows);
}


std::pair<long, long> Foam::mpsScene::latticeExtent() const
{
    const scalar l0 = settings_.spacing();
    const label layers = settings_.wallLayers();
    const boundBox& bb = mesh_.bounds();
    return
    {
        std::lround((bb.max().x() - bb.min().x())/l0) + 2*layers + 1,
        std::lround((bb.max().y() - bb.min().y())/l0) + 2*layers + 1
    };
}


int Foam::mpsScene::idOn(const mps::Vector& x, long fine, long base) const
{
    const scalar l0 = settings_.spacing();
    const label layers = settings_.wallLayers();
    const long columns = fine*latticeExtent().first;
    // the square of side l0/fine holding x (a lattice point is the centre
    // of its l0 square)
    const long i = long(std::floor((x[0] - origin_[0])/l0*fine)) + fine*layers;
    const long j = long(std::floor((x[1] - origin_[1])/l0*fine)) + fine*layers;
    const long id = base + j*columns + i;
    if (i < 0 || j < 0 || i >= columns || id > 2147483647L)
    {
        FatalErrorInFunction
            << "lattice index of (" << x[0] << ' ' << x[1] << ") out of the"
            << " id range" << exit(FatalError);
    }
    return int(id);
}


void Foam::mpsScene::checkWaterThickness(const mps::Particles& particles) const
{
    // The shortest run of consecutive fluid particles along any row and any
    // column of the lattice.  Each run is found once, from the lattice
    // indices sorted along it (a walk from every particle to both ends of its
    // run cost O(N x run length) map look-ups: 58 % of the start-up of an
    // 80,000-particle dam break).
    const scalar l0 = settings_.spacing();
    using Index = std::pair<long, long>;
    std::vector<Index> cells;
    cells.reserve(particles.position.size());
    for (const mps::Vector& x : particles.position)
    {
        const mps::Vector ij = (x - origin_)/l0;
        cells.push_back({std::lround(ij[0] - 0.5), std::lround(ij[1] - 0.5)});
    }
    // (an Eigen expression would outlive its temporaries: name the type)
    auto at = [&](long i, long j) -> mps::Vector
    {
        return origin_ + l0*mps::Vector(i + 0.5, j + 0.5);
    };
    // Where a run stops at a lattice point in another processor's part of
    // the mesh, the water goes on there: no verdict
    auto cutAt = [&](const Index& c)
    {
        const mps::Vector x = at(c.first, c.second);
        if (inMesh(x)) return false;
        const segment* s = nearest(x).second;
        return s && s->processor;
    };
    // Where it stops against a sloped wall the water may thin to nothing
    // (a shoreline): the point past its end lies within l0 of such a wall
    auto slopedAt = [&](const Index& c)
    {
        const auto [line, d] = mps::nearestLine(wallLines_, at(c.first, c.second));
        return line >= 0 && wallLines_[line].sloped() && d < l0;
    };
    // What the point past an end is, for the message
    auto endAt = [&](const Index& c) -> std::string
    {
        const mps::Vector x = at(c.first, c.second);
        if (inMesh(x)) return "the free surface";
        return "wall patch " + nearestPatch(x);
    };

    // A run too thin away from a shoreline; the one reported is at the first
    // particle in (i, j) order, along x before y there
    struct thinRun { Index first; int axis; long n; Index below, above; };
    std::optional<thinRun> refused;
    std::vector<Index> shoreline;
    for (const int axis : {0, 1})
    {
        // (along, across) for axis 0 (x) is (i, j): sort by (across, along)
        auto index = [axis](long along, long across) -> Index
        {
            return axis == 0 ? Index{along, across} : Index{across, along};
        };
        std::vector<Index> runs(cells.size());
        std::transform(cells.begin(), cells.end(), runs.begin(), [axis](const Index& c)
        {
            return axis == 0 ? Index{c.second, c.first} : c;
        });
        std::sort(runs.begin(), runs.end());
        runs.erase(std::unique(runs.begin(), runs.end()), runs.end());
        for (std::size_t a = 0, b = 0; a < runs.size(); a = b)
        {
            for (b = a + 1; b < runs.size() && runs[b].first == runs[a].first
                            && runs[b].second == runs[b - 1].second + 1; ++b) {}
            const long n = long(b - a);
            if (n >= 3) continue;
            const long across = runs[a].first;
            const Index below = index(runs[a].second - 1, across);
            const Index above = index(runs[b - 1].second + 1, across);
            if (Pstream::parRun() && (cutAt(above) || cutAt(below))) continue;
            if (slopedAt(above) || slopedAt(below))
            {
                for (std::size_t k = a; k < b; ++k)
                {
                    shoreline.push_back(index(runs[k].second, across));
                }
                continue;
            }
            const Index first = index(runs[a].second, across);
            if (!refused || first < refused->first)
            {
                refused = thinRun{first, axis, n, below, above};
            }
        }
    }
    if (refused)
    {
        const mps::Vector x = at(refused->first.first, refused->first.second);
        FatalIOErrorInFunction(settings_.dict())
            << "particleSpacing " << l0 << " leaves the water only "
            << refused->n << " particle(s) thick in " << (refused->axis ? "y" : "x")
            << " at (" << x[0] << ' ' << x[1] << "), between "
            << endAt(refused->below).c_str() << " and "
            << endAt(refused->above).c_str() << "; MPS needs at least 3 across away"
            << " from a shoreline (water thinning to nothing against a"
            << " sloped wall, which is allowed). Use a smaller"
            << " particleSpacing." << exit(FatalIOError);
    }
    std::sort(shoreline.begin(), shoreline.end());
    label shore = label(std::unique(shoreline.begin(), shoreline.end()) - shoreline.begin());
    reduce(shore, sumOp<label>());
    if (shore)
    {
        Info<< "Shoreline: " << shore << " fluid particle(s) where the water"
            << " thins to less than 3 particles against a sloped wall" << nl;
    }
}


Foam::mpsScene::location Foam::mpsScene::locate
(
    const mps::Vector& x,
    const scalar slack
) const
{
    if (inMesh(x)) return location::inside;
    const auto [d, s] = nearest(x);
    // Beyond a processor patch: in the next processor's part of the mesh
    if (s && s->processor) return location::inside;
    const bool beyondOpen = !s || !s->wall || nearestOpenDistance(x) < d + SMALL;
    if (!beyondOpen)
    {
        return d > slack ? location::throughWall : location::inside;
    }
    const boundBox& bb = mesh_.bounds();
    const bool beside =
        x[0] < bb.min().x() - slack || x[0] > bb.max().x() + slack;
    return beside ? location::leftDomain : location::aboveOpenBoundary;
}


Foam::scalar Foam::mpsScene::nearestOpenDistance(const mps::Vector& x) const
{
    scalar best = GREAT;
    for (const segment& s : segments_)
    {
        if (!s.wall && !s.processor) best = min(best, segmentDistance(x, s.a, s.b));
    }
    return best;
}


std::pair<Foam::scalar, Foam::word> Foam::mpsScene::outside
(
    const mps::Vector& x
) const
{
    if (inMesh(x)) return {0, word()};
    const auto [d, s] = nearest(x);
    return {d, s ? mesh_.boundaryMesh()[s->patchi].name() : word("none")};
}


Foam::word Foam::mpsScene::nearestPatch(const mps::Vector& x) const
{
    const segment* s = nearest(x).second;
    return s ? mesh_.boundaryMesh()[s->patchi].name() : word("none");
}


std::pair<Foam::scalar, mps::Vector> Foam::mpsScene::nearestWall
(
    const mps::Vector& x
) const
{
    scalar best = GREAT;
    mps::Vector direction = mps::Vector::Zero();
    for (const segment& s : segments_)
    {
        if (!s.wall) continue;
        const scalar d = segmentDistance(x, s.a, s.b);
        if (d < best)
        {
            best = d;
            direction = (s.b - s.a).normalized();
        }
    }
    return {best, direction};
}


Foam::mpsScene::estimate Foam::mpsScene::estimateBuild
(
    const volScalarField& water
) const
{
    const scalar l0 = settings_.spacing();
    const label layers = settings_.wallLayers();
    const boundBox bb(mesh_.points(), false);
    const scalar depth = bb.max().z() - bb.min().z();
    estimate e;
    forAll(water, celli)
    {
        if (water[celli] > 0.5) e.fluid += mesh_.V()[celli]/depth/(l0*l0);
    }
    for (const segment& s : segments_)
    {
        if (s.wall) e.walls += (s.b - s.a).norm()/l0*layers;
    }
    // The fluid pass visits the mesh box, the wall pass the box with the
    // wall layers around it
    const scalar w = bb.max().x() - bb.min().x(), h = bb.max().y() - bb.min().y();
    const scalar margin = 2*layers*l0;
    e.latticePoints = (w*h + (w + margin)*(h + margin))/(l0*l0);
    return e;
}


void Foam::mpsScene::checkWallThickness() const
{
    const scalar l0 = settings_.spacing();
    const label layers = settings_.wallLayers();
    for (const segment& s : segments_)
    {
        if (!s.wall) continue;
        const mps::Vector d = s.b - s.a;
        const scalar length = d.norm();
        if (length <= 0) continue;
        const mps::Vector normal(-d[1]/length, d[0]/length);
        const label samples = max(label(1), label(std::lround(length/l0)));
        for (label k = 0; k < samples; ++k)
        {
            const mps::Vector x = s.a + (k + 0.5)/samples*d;
            const bool plus = inMesh(x + 0.5*l0*normal);
            const bool minus = inMesh(x - 0.5*l0*normal);
            // Fluid on one side, the solid on the other: walk into the solid
            // through the layers; on a processor patch's side the next part
            // holds the fluid, and a face with mesh on neither side is the
            // mesh's other processors' business
            if (plus == minus && !plus) continue;
            const mps::Vector into = plus ? mps::Vector(-normal) : normal;
            label thickness = plus && minus ? 0 : layers;
            for (label layer = 1; layer < layers && plus != minus; ++layer)
            {
                if (inMesh(x + (layer + 0.5)*l0*into))
                {
                    thickness = layer;
                    break;
                }
            }
            if (thickness < layers)
            {
                FatalIOErrorInFunction(settings_.dict())
                    << "the solid behind wall patch "
                    << mesh_.boundaryMesh()[s.patchi].name() << " at ("
                    << x[0] << ' ' << x[1] << ") is only " << thickness
                    << " particle spacing(s) thick (l0 = " << l0 << " m),"
                    << " thinner than the wallLayers " << layers
                    << " that stand behind a wall: the particles on its two"
                    << " sides would see each other through it." << nl
                    << "    Make the solid at least wallLayers*l0 = "
                    << layers*l0 << " m thick in the mesh, or use a smaller"
                    << " particleSpacing" << exit(FatalIOError);
            }
        }
    }
}


Foam::mpsScene::latticeCells Foam::mpsScene::mapLatticeCells() const
{
    const scalar l0 = settings_.spacing();
    const boundBox bb(mesh_.points(), false);
    latticeCells map;
    map.lower = origin_;
    for (const int axis : {0, 1})
    {
        map.lower[axis] +=
            std::floor((bb.min()[axis] - origin_[axis])/l0 + 1e-9)*l0;
    }
    map.columns = long(std::ceil((bb.max().x() - map.lower[0])/l0 - 1e-9));
    map.rows = long(std::ceil((bb.max().y() - map.lower[1])/l0 - 1e-9));
    map.cell.assign(std::max(0L, map.columns*map.rows), -1);
    const pointField& points = mesh_.points();
    const labelListList& cellPoints = mesh_.cellPoints();
    const scalar tolerance = 1e-6*l0;
    forAll(cellPoints, celli)
    {
        mps::Vector lo = mps::Vector::Constant(GREAT);
        mps::Vector hi = mps::Vector::Constant(-GREAT);
        for (const label pointi : cellPoints[celli])
        {
            for (const int axis : {0, 1})
            {
                lo[axis] = std::min(lo[axis], points[pointi][axis]);
                hi[axis] = std::max(hi[axis], points[pointi][axis]);
            }
        }
        // Lattice points (i + 1/2, j + 1/2) l0 from map.lower in the box
        const long i0 = std::max(0L,
            long(std::ceil((lo[0] - tolerance - map.lower[0])/l0 - 0.5)));
        const long i1 = std::min(map.columns - 1,
            long(std::floor((hi[0] + tolerance - map.lower[0])/l0 - 0.5)));
        const long j0 = std::max(0L,
            long(std::ceil((lo[1] - tolerance - map.lower[1])/l0 - 0.5)));
        const long j1 = std::min(map.rows - 1,
            long(std::floor((hi[1] + tolerance - map.lower[1])/l0 - 0.5)));
        for (long j = j0; j <= j1; ++j)
        {
            for (long i = i0; i <= i1; ++i)
            {
                label& slot = map.cell[j*map.columns + i];
                if (slot >= 0) continue; // on a face: the first cell keeps it
                const mps::Vector x = map.lower + l0*mps::Vector(i + 0.5, j + 0.5);
                if (mesh_.pointInCell(toPoint(x), celli, polyMesh::CELL_TETS))
                {
                    slot = celli;
                }
            }
        }
    }
    return map;
}


const Foam::mpsScene::latticeCells& Foam::mpsScene::latticeCellMap() const
{
    if (!latticeCellsMade_)
    {
        latticeCells_ = mapLatticeCells();
        latticeCellsMade_ = true;
    }
    return latticeCells_;
}


Foam::label Foam::mpsScene::latticeCells::at
(
    const mps::Vector& x,
    scalar l0
) const
{
    const long i = long(std::floor((x[0] - lower[0])/l0));
    const long j = long(std::floor((x[1] - lower[1])/l0));
    if (i < 0 || j < 0 || i >= columns || j >= rows) return -1;
    return cell[j*columns + i];
}


void Foam::mpsScene::buildInteriorMap()
{
    const scalar l0 = settings_.spacing();
    const latticeCells& map = latticeCellMap();
    interiorLower_ = map.lower;
    interiorColumns_ = map.columns;
    interiorRows_ = map.rows;
    // A square is wholly inside when its centre is in a cell and no
    // boundary face of this processor's mesh (wall, open or processor)
    // crosses it: the square is connected, so the mesh's boundary would
    // have to cross it for part of it to lie outside. A face along the
    // square's edge does not count (the walls lie on the lattice lines):
    // the test square is a hair, l0/2000, inside the square on each side.
    // One look-up a square and a few per boundary face, instead of five
    // point-in-mesh searches a square (the centre and four corners), 23 %
    // of the start-up of an 80,000-particle dam break.
    interior_.assign(map.cell.size(), 0);
    forAll(map.cell, k)
    {
        interior_[k] = map.cell[k] >= 0;
    }
    const scalar hair = 0.5e-3*l0;
    for (const segment& s : segments_)
    {
        const long i0 = std::max(0L,
            long(std::floor((std::min(s.a[0], s.b[0]) - map.lower[0])/l0)));
        const long i1 = std::min(map.columns - 1,
            long(std::floor((std::max(s.a[0], s.b[0]) - map.lower[0])/l0)));
        const long j0 = std::max(0L,
            long(std::floor((std::min(s.a[1], s.b[1]) - map.lower[1])/l0)));
        const long j1 = std::min(map.rows - 1,
            long(std::floor((std::max(s.a[1], s.b[1]) - map.lower[1])/l0)));
        for (long j = j0; j <= j1; ++j)
        {
            for (long i = i0; i <= i1; ++i)
            {
                const mps::Vector lo =
                    map.lower + l0*mps::Vector(i, j) + mps::Vector::Constant(hair);
                const mps::Vector hi = lo + mps::Vector::Constant(l0 - 2*hair);
                if (segmentCrossesBox(s.a, s.b, lo, hi))
                {
                    interior_[j*map.columns + i] = 0;
                }
            }
        }
    }
}
