/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsCloud

Description
    The MPS particles as an OpenFOAM lagrangian cloud, written at write times
    to TIME/lagrangian/<cloudName>/: positions ((x y z) celli, read by
    ParaView's built-in OpenFOAM reader), coordinates (barycentric, read by
    foamToVTK and on restart) and the fields U, p, n (number density),
    kind (0 fluid, 1 wall, 2 dummy), id (stable) and boundary (moving-wall
    index, -1 for none). Particles are written in id order.

    Wall and dummy particles lie behind the walls, outside every cell, and a
    splash may fly above the open top (mpsFoam keeps it while it is over the
    mesh, and removes it once it is beside the mesh, over a side wall).
    Such a particle is stored against
    its nearest cell with barycentric coordinates extrapolated from that
    cell's first tet, so its position is still exact in every file.

    writeObjects fills position and the fields for the vtkCloud function
    object, so a controlDict entry `type vtkCloud; clouds (mpsCloud);`
    writes .vtp series.

SourceFiles
    mpsCloud.C

\*---------------------------------------------------------------------------*/

#ifndef mpsCloud_H
#define mpsCloud_H

#include "Cloud.H"
#include "passiveParticle.H"
#include "mpsCellGrid.H"
#include "mps/core/Particles.hpp"

namespace Foam
{

class mpsCloud
:
    public Cloud<passiveParticle>
{
        //- Particle data in cloud order (id order), at the last update
        vectorField U_;
        scalarField p_;
        scalarField n_;
        labelField kind_;
        labelField id_;
        labelField boundary_;

        //- Which cell holds a particle, and the nearest cell of one outside
        mpsCellGrid grid_;

        //- Number of fluid particles outside the mesh at the last update
        label outside_;

        //- Whether the wall and dummy particles are written too
        //  (mpsProperties writeWallParticles)
        const bool wallParticles_;

public:

        //- Construct empty, registered with the mesh; without
        //  wallParticles it holds the fluid particles only
        mpsCloud
        (
            const polyMesh& mesh,
            const word& cloudName,
            bool wallParticles = true
        );

        //- Replace the cloud's contents by these particles (the fluid
        //  ones only, without wallParticles); midPlaneZ puts the 2D
        //  particles in the mesh's plane
        void update(const mps::Particles& particles, scalar midPlaneZ);

        //- Fluid particles outside the mesh at the last update (wall and
        //  dummy particles are outside by design and not counted)
        label nOutside() const { return outside_; }

        //- Write positions/coordinates and the fields
        virtual void writeFields() const;

        //- Fill an object registry for vtkCloud
        virtual void writeObjects(objectRegistry& obr) const;

        //- Whether a cloud of that name is written at the current time
        static bool found(const polyMesh& mesh, const word& cloudName);

        //- Read the particles of the cloud written at the current time.
        //  Every field must hold one value per particle, kind be 0, 1 or 2,
        //  boundary -1 or the index of one of the nBoundaries moving walls,
        //  ids unique and every value finite: a FatalIOError naming the
        //  field's file and the first bad entry otherwise
        static mps::Particles read
        (
            const polyMesh& mesh,
            const word& cloudName,
            label nBoundaries
        );
};

} // End namespace Foam

#endif
