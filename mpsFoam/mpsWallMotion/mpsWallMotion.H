/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsWallMotion

Description
    Prescribed motion of wall patches (a piston wavemaker): the wall and
    dummy particles behind each moving patch follow a displacement table,
    the same file interFoam's displacementInterpolation motion solver reads:
    constant/tables/<table>, FoamFile class scalarVectorTable, body
    ( (t (X Y Z)) ... ), interpolated linearly in time, held at its ends.

    mpsProperties:
    \verbatim
    movingWalls
    {
        paddle { table paddle; }     // patch paddle follows constant/tables/paddle
    }
    \endverbatim

    The tables are checked at start (check): times must increase, the wall
    must not move more than maxCo spacings in one time step, and a table
    that ends before endTime is warned about.

    The order of the entries is the boundary index that mpsScene gives the
    particles of each patch (the cloud's `boundary` field).

SourceFiles
    mpsWallMotion.C

\*---------------------------------------------------------------------------*/

#ifndef mpsWallMotion_H
#define mpsWallMotion_H

#include "Time.H"
#include "Tuple2.H"
#include "vector.H"
#include "List.H"
#include "PtrList.H"
#include "fileNameList.H"
#include "mps/Simulation.hpp"

namespace Foam
{

class mpsWallMotion
{
        //- Patch names in boundary-index order
        wordList patches_;

        //- Displacement table of each moving patch
        List<List<Tuple2<scalar, vector>>> tables_;

        //- Each table's file and the movingWalls entry naming it
        fileNameList paths_;
        PtrList<dictionary> entries_;

public:

        //- Read the movingWalls entry of mpsProperties (may be absent)
        mpsWallMotion(const dictionary& mpsProperties, const Time& runTime);

        const wordList& patches() const { return patches_; }

        //- Displacement of moving patch b at time t [m]
        vector displacement(label b, scalar t) const;

        //- Check each table against the run before it starts: times that
        //  do not increase (out of order or repeated) and a move of the wall
        //  in one time step of up to maxStep [s] of more than maxCo
        //  spacings (the time step follows the fluid, not the wall) are a
        //  FatalIOError naming the table, its rows and what to change; a
        //  table that ends before endTime (or starts after the start time)
        //  a Warning: the wall holds the table's last (first) displacement
        void check
        (
            const Time& runTime,
            scalar spacing,
            scalar maxCo,
            scalar maxStep,
            const word& stepName
        ) const;

        //- Attach every motion to the simulation
        void attach(mps::Simulation& simulation) const;

        //- Move the particles of moving walls, placed at rest from the
        //  mesh, to where their tables put them at time t (the mesh at rest
        //  is displacement zero, as for interFoam's displacementInterpolation),
        //  with the velocity of the wall over the step deltaT before t
        void place(mps::Particles& particles, scalar t, scalar deltaT) const;

        //- The moving patch names of an mpsProperties dictionary, in order
        static wordList patchNames(const dictionary& mpsProperties);
};

} // End namespace Foam

#endif
