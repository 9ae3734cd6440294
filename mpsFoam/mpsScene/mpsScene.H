/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsScene

Description
    The MPS scene of a 2D OpenFOAM case: fluid particles on the l0 lattice
    wherever the water field puts water at the point (mpsWater: the
    surface rebuilt as a line in each cell it cuts), wall and dummy particles in
    layers behind every wall-type patch, corners included.

    Behind a wall that is neither horizontal nor vertical (a beach, a
    mound's face) the wall and dummy particles are laid along its true line
    (libmps mps/scene/WallLines.hpp: the wall model and its sources), not on
    the lattice, and no fluid particle is placed within l0/2 of it, the gap
    an axis-aligned wall leaves. The mesh's wall faces along one straight
    line are joined into one line (over all processors, so a decomposed
    case lays the particles of a serial one). Such a wall's corners may lie
    off the lattice; a horizontal or vertical wall must still lie on it.

    The lattice starts at the mesh's lower corner: particle centres lie at
    (i + 1/2) l0, so a wall that lies on a multiple of l0 is half a spacing
    from the first fluid and the first wall layer. A lattice point outside
    the mesh becomes a wall particle (d < l0) or a dummy particle
    (d < wallLayers l0) when the boundary face nearest to it is a wall;
    beyond an open patch (atmosphere) nothing is placed.

    Geometry checks, each a FatalIOError on particleSpacing: the case is 2D;
    it has a wall patch; every horizontal and vertical wall lies on the
    lattice; the water exists and is at least 3 particles thick in x and in
    y, except where it thins to nothing against a sloped wall (a shoreline,
    a wet/dry line: reported, not refused).

SourceFiles
    mpsScene.C

\*---------------------------------------------------------------------------*/

#ifndef mpsScene_H
#define mpsScene_H

#include "fvMesh.H"
#include "volFields.H"
#include "mpsSettings.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "mpsCellGrid.H"
#include "mps/core/Particles.hpp"
#include "mps/scene/Lattice.hpp"
#include "mps/scene/WallLines.hpp"

#include <cmath>
#include <vector>

namespace Foam
{

class mpsScene
{
public:

    //- Where a fluid particle is: in the mesh (or within the slack of a
    //  wall); beyond an open patch over the mesh (it may fall back in);
    //  beyond an open patch and beside the mesh's bounding box (it went over
    //  a side wall and cannot come back: it has left the domain); behind a
    //  wall (an error)
    enum class location
    {
        inside, aboveOpenBoundary, leftDomain, throughWall
    };

private:

    //- A boundary face seen in the 2D plane
    struct segment
    {
        mps::Vector a, b;
        mps::Vector inward; // unit normal into the mesh
        label patchi;
        bool wall;
        bool processor; // a processor patch: neither wall nor open
    };

        const fvMesh& mesh_;
        const mpsSettings& settings_;

        //- Lattice origin: the mesh's lower corner [m]
        mps::Vector origin_;

        //- The 2D plane's z [m]
        scalar zMid_;

        //- Boundary faces other than empty ones, as segments
        std::vector<segment> segments_;

        //- segments_ by square bucket (side bucketSide_ from bucketLower_,
        //  row by row): each segment in every bucket its bounding box
        //  touches, so nearest searches the buckets around a point
        //  instead of every segment
        std::vector<std::vector<label>> segmentBuckets_;
        mps::Vector bucketLower_;
        scalar bucketSide_ = 0;
        long bucketColumns_ = 0, bucketRows_ = 0;
        void bucketSegments();

        //- Patch index -> moving boundary index (or mps::noBoundary)
        labelList boundaryOfPatch_;

        //- The whole mesh's wall faces joined into straight lines (every
        //  processor holds all of them); group = patch index
        std::vector<mps::WallLine> wallLines_;

        //- Each line's first row behind it [l0] (one per wall line): 1/2
        //  for an axis-aligned line, mps::numberDensityRowOffset for a
        //  sloped one
        std::vector<scalar> rowOffsets_;

        void collectSegments();
        void joinWallLines();

        //- Whether a lattice point lies within l0/2 of a sloped wall line
        //  (no fluid particle there)
        bool besideSlopedWall(const mps::Vector& x) const;

        //- The wall and dummy particles laid along the sloped wall lines
        //  that this processor places: behind a wall nearest to their own
        //  line, outside this processor's mesh, in the box `around`, not
        //  closer than mps::minimumSeparation l0 to a particle of `lattice`
        mps::Particles slopedWallParticles
        (
            const mps::Particles& lattice,
            const mps::Vector& lower,
            const mps::Vector& upper
        ) const;

        //- The id of a particle off the lattice (along a sloped wall):
        //  after every lattice id, its index on a lattice four times finer
        int offLatticeId(const mps::Vector& x) const;

        //- base + the index, row by row, of the square of side l0/fine
        //  holding x on the whole mesh's lattice and its wall layers
        int idOn(const mps::Vector& x, long fine, long base) const;

        //- Columns and rows of the whole mesh's lattice with its wall layers
        std::pair<long, long> latticeExtent() const;
        void checkLattice() const;
        void checkWaterThickness(const mps::Particles& particles) const;

        //- Nearest boundary segment and its distance to x
        std::pair<scalar, const segment*> nearest(const mps::Vector& x) const;

        //- Distance from x to the nearest open (non-wall) segment
        scalar nearestOpenDistance(const mps::Vector& x) const;

        //- Point-in-mesh search by face planes (inMesh)
        mpsCellGrid insideGrid_;

        //- The cell of each lattice point of this processor's mesh box
        //  (-1 outside the mesh), found cell by cell: the lattice points in
        //  a cell's bounding box tested against that cell alone, with
        //  polyMesh::findCell's test (its tets), so the particles are those
        //  findCell placed. (polyMesh's cell octree, which this replaces,
        //  spent about 1 ms a point on these one-cell-thick meshes: 36 of
        //  the 44 s of CPU before the first step of damBreakZhou at 10 mm.)
        //  x must be a lattice point
        struct latticeCells
        {
            mps::Vector lower;        // centre of point (0, 0) minus l0/2
            long columns = 0, rows = 0;
            std::vector<label> cell;  // row by row
            label at(const mps::Vector& x, scalar l0) const;
        };
        latticeCells mapLatticeCells() const;

        //- mapLatticeCells, made on first use and kept: the interior map
        //  and build both place by it
        const latticeCells& latticeCellMap() const;
        mutable latticeCells latticeCells_;
        mutable bool latticeCellsMade_ = false;

        //- Squares of side l0 on the lattice (centred on the lattice
        //  points) that lie wholly inside this processor's mesh, row by row
        //  over its bounding box: a particle in one needs no search of the
        //  mesh to be known inside (buildInteriorMap)
        std::vector<char> interior_;
        long interiorColumns_ = 0, interiorRows_ = 0;
        mps::Vector interiorLower_;

        //- This processor's part of the mesh (all of it in a serial run)
        //  in the plane; the lattice and the ids are the whole mesh's
        mps::Box partBox() const;

public:

        mpsScene(const fvMesh& mesh, const mpsSettings& settings);

        //- Build the particles of the initial state from the water field
        //  (its fluid particles, then buildWalls')
        mps::Particles build(const volScalarField& water) const;

        //- The wall and dummy particles of the mesh's wall patches, at
        //  their places at rest (a moving wall's too), with their ids
        mps::Particles buildWalls() const;

        //- What a build from the water field would make, before it is
        //  made: fluid particles (the water's area over l0^2), wall and
        //  dummy particles (the walls' length times the layers) and the
        //  lattice points the build visits (this processor's mesh box with
        //  the wall layers around it)
        struct estimate { scalar fluid = 0, walls = 0, latticePoints = 0; };
        estimate estimateBuild(const volScalarField& water) const;

        //- A solid behind a wall thinner than the wall layers lets the
        //  particles on its two sides see each other through it: a
        //  FatalIOError naming the patch and the place
        void checkWallThickness() const;

        //- Set up surelyInside (once the particle estimate has passed: the
        //  map has a byte per l0 square of the mesh box)
        void buildInteriorMap();

        //- Whether x lies in a lattice square wholly inside the mesh: true
        //  for most particles, a table look-up; false means "look closer"
        //  (locate)
        bool surelyInside(const mps::Vector& x) const
        {
            const scalar l0 = settings_.spacing();
            const long i = long(std::floor((x[0] - interiorLower_[0])/l0));
            const long j = long(std::floor((x[1] - interiorLower_[1])/l0));
            return i >= 0 && j >= 0 && i < interiorColumns_ && j < interiorRows_
                && interior_[j*interiorColumns_ + i];
        }

        //- The id of the lattice point at x: its index in the whole mesh's
        //  lattice (wall layers included), row by row
        int latticeId(const mps::Vector& x) const;

        //- Whether x lies in a cell of this processor's mesh: the test of
        //  a point against the faces' planes (exact for convex cells; only
        //  inside or not matters here, not which cell) on the cells near x
        bool inMesh(const mps::Vector& x) const
        {
            return insideGrid_.findCell(toPoint(x)) >= 0;
        }

        //- The 3D point of a 2D position in the mesh's plane
        point toPoint(const mps::Vector& x) const { return point(x[0], x[1], zMid_); }

        //- Classify a particle position; slack [m] tolerates the gap
        //  between the wall surface and the particles' collision distance.
        //  Beyond a corner where a wall meets an open patch both are equally
        //  near; the open patch wins there, since a particle that got
        //  there came over the top of the wall, not through it
        location locate(const mps::Vector& x, scalar slack) const;

        //- How far x lies outside this processor's mesh [m] (0 inside) and
        //  the nearest boundary patch there
        std::pair<scalar, word> outside(const mps::Vector& x) const;

        //- Name of the nearest wall patch to x (for messages)
        word nearestPatch(const mps::Vector& x) const;

        //- Distance from x to the nearest wall face and that face's unit
        //  direction (along the wall); GREAT and zero if there is no wall
        std::pair<scalar, mps::Vector> nearestWall(const mps::Vector& x) const;

        //- Patch indices of the moving walls (mpsProperties movingWalls)
        const labelList& boundaryOfPatch() const { return boundaryOfPatch_; }

        //- The wall lines (all processors'): the sloped ones are laid with
        //  particles along them
        const std::vector<mps::WallLine>& wallLines() const { return wallLines_; }
};

} // End namespace Foam

#endif
