/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsWater

Description
    Whether a point of a 2D case lies in the water that a volume-fraction
    field (alpha.water, from setFields or setAlphaField) describes: the
    test that decides where mpsScene places fluid particles.

    A cell full of water (alpha >= 1 - 1e-6) holds water at every point, an
    empty one (alpha <= 1e-6) at none. In a cell the surface cuts, the
    surface is rebuilt as a straight line (Youngs' piecewise-linear
    interface: D. L. Youngs, "Time-dependent multi-material flow with large
    fluid distortion", in Numerical Methods for Fluid Dynamics, Academic
    Press 1982; W. J. Rider and D. B. Kothe, J. Comput. Phys. 141, 1998,
    section 3): its normal is -grad(alpha) (Gauss linear, the normal
    pointing out of the water), and it is moved along that normal until
    the part of the cell's polygon behind it has the cell's water fraction
    (bisection on the exact clipped area); a point is water when it lies
    behind it.

    Why not alpha > 0.5 per cell, as before: setAlphaField fills the still
    water exactly, so the cells along the waterline hold fractions, and a
    lattice point in such a cell took the cell's majority whatever its
    height. On solitaryRunup's beach at l0 = 2.5 mm the MPS mesh's cells are
    5 mm wide, 3 mm tall and sheared; one reaching from 0.098 to 0.101 m is
    more than half water, so the point at y = 0.10125 m, above the 0.10 m
    still water, became fluid, a two-particle run the water-thickness check
    refused. With the line the water is where the field says, to the
    precision of a straight surface in each cell. Where the surface is
    straight and lattice points sit at cell centres (every tutorial but the
    beach at 2.5 mm) the two tests agree.

    Deviation from Youngs: the normal is OpenFOAM's cell gradient, not his
    3x3 stencil; on a plane surface both give its normal up to the cells'
    distortion. A gradient below 1e-9 /m (no direction) keeps alpha > 0.5.

SourceFiles
    mpsWater.C

\*---------------------------------------------------------------------------*/

#ifndef mpsWater_H
#define mpsWater_H

#include "fvMesh.H"
#include "volFields.H"
#include "mps/core/Vector.hpp"

#include <vector>

namespace Foam
{

class mpsWater
{
    const fvMesh& mesh_;
    const volScalarField& alpha_;

    //- -grad(alpha) in the plane, per cell
    std::vector<mps::Vector> normal_;

public:

    mpsWater(const fvMesh& mesh, const volScalarField& alpha);

    //- Whether x (in the 2D plane) holds water, x lying in cell celli
    bool at(label celli, const mps::Vector& x) const;

    //- The cell's polygon in the 2D plane: the points of one of its faces
    //  across the empty direction, in order
    std::vector<mps::Vector> polygon(label celli) const;

    //- The area of a polygon behind the line n.x = s (n.x <= s)
    static scalar areaBehind
    (
        const std::vector<mps::Vector>& poly,
        const mps::Vector& n,
        scalar s
    );

    //- The s at which the polygon's area behind n.x = s is `fraction` of
    //  its area
    static scalar lineAt
    (
        const std::vector<mps::Vector>& poly,
        const mps::Vector& n,
        scalar fraction
    );
};

} // End namespace Foam

#endif
