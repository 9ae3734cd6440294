/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsCellGrid

Description
    Which cell of a 2D mesh (x-y, one cell thick) holds a point: the cells
    are listed in a uniform x-y grid of buckets by their bounding boxes, and
    a point is tested against the few cells of its bucket only.

    OpenFOAM's cell octree (polyMesh::cellTree, meshSearch) splits z as
    well; on a one-cell-thick mesh every cell straddles each z split, so the
    duplicity limit stops the refinement with leaves of many cells: about
    1 ms a point on the flume and Zhou meshes, and its build (every cell's
    bounding box recomputed at every overlap test) was half of the 5 mm
    flume's start-up. Building this grid is one pass over the cells.

    The inside test is polyMesh::pointInCell with the decomposition given
    (FACE_PLANES: exact for convex cells, the cheaper; CELL_TETS: the tets
    of polyMesh::findCell). A point on a face shared by two cells gets the
    first of them in the bucket's list (either holds it).

SourceFiles
    mpsCellGrid.C

\*---------------------------------------------------------------------------*/

#ifndef mpsCellGrid_H
#define mpsCellGrid_H

#include "polyMesh.H"

#include <vector>

namespace Foam
{

class mpsCellGrid
{
        const polyMesh& mesh_;
        const polyMesh::cellDecomposition test_;
        scalar x0_ = 0, y0_ = 0, dx_ = 1, dy_ = 1;
        label nx_ = 0, ny_ = 0;
        //- Cells of bucket b: cells_[start_[b]] ... cells_[start_[b + 1] - 1]
        std::vector<label> start_;
        std::vector<label> cells_;

        //- The bucket column (row) of coordinate v, clamped to the grid
        label column(scalar x) const;
        label row(scalar y) const;

        //- The bucket of p, or -1 outside the grid
        label bucket(const point& p) const;

        //- p moved to the mesh's mid-plane in z
        point midPlane(const point& p) const;

public:

        mpsCellGrid(const polyMesh& mesh, polyMesh::cellDecomposition test);

        //- The cell holding p (its z ignored), or -1 outside the mesh
        label findCell(const point& p) const;

        //- The cell and the tet of it (polyMesh::findTetFacePt: CELL_TETS's
        //  own test) holding p, its z ignored; false outside the mesh.  A
        //  particle built on them needs no search of its own
        bool findTet
        (
            const point& p, label& celli, label& tetFacei, label& tetPti
        ) const;

        //- The cell whose centre is nearest p in x-y (-1: a mesh without
        //  cells), for points outside the mesh
        label findNearestCell(const point& p) const;
};

} // End namespace Foam

#endif
