#include "mpsCloud.H"
#include "IOField.H"
#include "tetIndices.H"
#include "OSspecific.H"

#include <algorithm>
#include <cmath>
#include <numeric>
#include "HashSet.H"

Foam::mpsCloud::mpsCloud
(
    const polyMesh& mesh,
    const word& cloudName,
    const bool wallParticles
)
:
    Cloud<passiveParticle>(mesh, cloudName, IDLList<passiveParticle>()),
    grid_(mesh, polyMesh::CELL_TETS),
    outside_(0),
    wallParticles_(wallParticles)
{}


void Foam::mpsCloud::update(const mps::Particles& particles, scalar midPlaneZ)
{
    clear();
    std::vector<std::size_t> order(particles.size());
    std::iota(order.begin(), order.end(), 0);
    if (!wallParticles_)
    {
        order.erase
        (
            std::remove_if
            (
                order.begin(), order.end(),
                [&](std::size_t i) { return !mps::isFluid(particles.kind[i]); }
            ),
            order.end()
        );
    }
    std::sort
    (
        order.begin(), order.end(),
        [&](std::size_t a, std::size_t b)
        { return particles.id[a] < particles.id[b]; }
    );
    const label n = order.size();

    U_.setSize(n);
    p_.setSize(n);
    n_.setSize(n);
    kind_.setSize(n);
    id_.setSize(n);
    boundary_.setSize(n);
    outside_ = 0;

    const polyMesh& mesh = pMesh();
    label k = 0;
    for (const std::size_t i : order)
    {
        const mps::Vector& x2 = particles.position[i];
        const point x(x2[0], x2[1], midPlaneZ);
        // polyMesh::findCell's test (the cells' tets) on the cells near x
        // only: findCell sweeps every cell of the mesh for a point it does
        // not find near, as each wall and dummy particle outside the mesh
        // is.  The particle is built on the tet found: built from x it
        // would search the cell for it again (particle::locate: the t = 0
        // write of 320,000 particles took 2.27-3.33 s of CPU before,
        // 1.68-2.22 s after, at load 5.6-7)
        label celli, tetFacei, tetPti;
        if (grid_.findTet(x, celli, tetFacei, tetPti))
        {
            const tetIndices tet(celli, tetFacei, tetPti);
            addParticle
            (
                new passiveParticle
                (
                    mesh, tet.tet(mesh).pointToBarycentric(x), celli,
                    tetFacei, tetPti
                )
            );
        }
        else
        {
            // Outside the mesh: extrapolate from the nearest cell's first tet
            if (mps::isFluid(particles.kind[i])) ++outside_;
            const label nearCell = grid_.findNearestCell(x);
            const label facei = mesh.cells()[nearCell][0];
            const tetIndices tet(nearCell, facei, 1);
            const barycentric b = tet.tet(mesh).pointToBarycentric(x);
            addParticle(new passiveParticle(mesh, b, nearCell, facei, 1));
        }
        U_[k] = vector(particles.velocity[i][0], particles.velocity[i][1], 0);
        p_[k] = particles.pressure[i];
        n_[k] = particles.numberDensity[i];
        kind_[k] = label(particles.kind[i]);
        id_[k] = particles.id[i];
        boundary_[k] = particles.boundary[i];
        ++k;
    }
}


void Foam::mpsCloud::writeFields() const
{
    Cloud<passiveParticle>::writeFields();
    const bool valid = size();
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, time().timeName(), *this,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };
    IOField<vector>(io("U"), U_).write(valid);
    IOField<scalar>(io("p"), p_).write(valid);
    IOField<scalar>(io("n"), n_).write(valid);
    IOField<label>(io("kind"), kind_).write(valid);
    IOField<label>(io("id"), id_).write(valid);
    IOField<label>(io("boundary"), boundary_).write(valid);
}


void Foam::mpsCloud::writeObjects(objectRegistry& obr) const
{
    // Cloud<> leaves writeObjects to the particle type: position, origId
    passiveParticle::writeObjects(*this, obr);
    const label np = size();
    cloud::createIOField<vector>("U", np, obr) = U_;
    cloud::createIOField<scalar>("p", np, obr) = p_;
    cloud::createIOField<scalar>("n", np, obr) = n_;
    cloud::createIOField<label>("kind", np, obr) = kind_;
    cloud::createIOField<label>("id", np, obr) = id_;
}


bool Foam::mpsCloud::found(const polyMesh& mesh, const word& cloudName)
{
    const fileName dir =
        mesh.time().timePath()/cloud::prefix/cloudName;
    return isFile(dir/"coordinates") || isFile(dir/"positions");
}


mps::Particles Foam::mpsCloud::read
(
    const polyMesh& mesh,
    const word& cloudName,
    const label nBoundaries
)
{
    Cloud<passiveParticle> cloud(mesh, cloudName, false);
    // A processor whose part held no particle at the write (no water
    // there, and writeWallParticles no) has no files: it starts empty
    if (Pstream::parRun() && !found(mesh, cloudName)) return mps::Particles();
    auto io = [&](const word& name)
    {
        return IOobject
        (
            name, mesh.time().timeName(), cloud,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
    };
    const IOField<vector> U(io("U"));
    const IOField<scalar> p(io("p"));
    const IOField<scalar> n(io("n"));
    const IOField<label> kind(io("kind"));
    const IOField<label> id(io("id"));
    const IOField<label> boundary(io("boundary"));
    const label np = cloud.size();
    const fileName dir = cloud.path();
    const string restartHint =
        "    Remove this time folder (foamListTimes -rm -time "
      + mesh.time().timeName() + ") to go on from the latest before it";
    auto checkSize = [&](const regIOobject& field, const label size)
    {
        if (size != np)
        {
            FatalIOErrorInFunction(field.objectPath())
                << "cloud " << cloudName << " at time "
                << mesh.time().timeName() << ": " << field.objectPath()
                << " holds " << size << " values for the " << np
                << " particles of its positions/coordinates" << nl
                << restartHint << exit(FatalIOError);
        }
    };
    checkSize(U, U.size());
    checkSize(p, p.size());
    checkSize(n, n.size());
    checkSize(kind, kind.size());
    checkSize(id, id.size());
    checkSize(boundary, boundary.size());
    auto bad = [&](const regIOobject& field, const label i, const string& what)
    {
        FatalIOErrorInFunction(field.objectPath())
            << "cloud " << cloudName << " at time " << mesh.time().timeName()
            << ": entry " << i << " of " << field.objectPath() << ' '
            << what.c_str() << nl << restartHint << exit(FatalIOError);
    };
    labelHashSet ids(2*np);
    forAll(kind, i)
    {
        if (kind[i] < 0 || kind[i] > 2)
        {
            bad(kind, i, "is " + Foam::name(kind[i]) + ": a kind is 0 (fluid), 1 (wall) or 2 (dummy)");
        }
        if (boundary[i] < mps::noBoundary || boundary[i] >= nBoundaries)
        {
            bad
            (
                boundary, i, "is " + Foam::name(boundary[i]) + ": a boundary is -1 (none)"
              + (nBoundaries ? " or a moving wall's index, 0 to " + Foam::name(nBoundaries - 1) : "")
              + " (movingWalls of constant/mpsProperties lists "
              + Foam::name(nBoundaries) + ")"
            );
        }
        if (!ids.insert(id[i]))
        {
            bad(id, i, "repeats id " + Foam::name(id[i]) + ": ids are unique");
        }
        if (!std::isfinite(p[i]) || !std::isfinite(n[i]))
        {
            bad(std::isfinite(p[i]) ? n : p, i, "is not a finite number");
        }
        if (!std::isfinite(mag(U[i])))
        {
            bad(U, i, "is not a finite vector");
        }
    }

    mps::Particles particles;
    label k = 0;
    for (const passiveParticle& pp : cloud)
    {
        const point x = pp.position();
        if (!std::isfinite(mag(x)))
        {
            FatalErrorInFunction
                << "cloud " << cloudName << " at time "
                << mesh.time().timeName() << ": particle " << k << " of "
                << dir << " has a non-finite position" << nl << restartHint
                << exit(FatalError);
        }
        particles.add
        (
            mps::Vector(x.x(), x.y()),
            mps::ParticleKind(kind[k]),
            boundary[k]
        );
        particles.id.back() = id[k];
        particles.velocity.back() = mps::Vector(U[k].x(), U[k].y());
        particles.pressure.back() = p[k];
        particles.numberDensity.back() = n[k];
        ++k;
    }
    return particles;
}
