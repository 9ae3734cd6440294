/*---------------------------------------------------------------------------*\
  mpsFoam: MPS particle solver for OpenFOAM
\*---------------------------------------------------------------------------*/
/*
Class
    Foam::mpsDistribution

Description
    The MPS particles of a decomposed case (mpsFoam -parallel), on
    OpenFOAM's parallel machinery: each process owns the fluid particles in
    its processor mesh's cells and the wall and dummy particles its wall
    patches place; the rest of the domain it sees through ghosts. Implements
    libmps's mps::Distribution (libmps/mps/parallel/Distribution.hpp) with
    Pstream (PstreamBuffers, reductions).

    At the start of a step (redistribute):
    - migration, on the steps libmps asks for it (those that re-sort the
      particles, every sortInterval steps, and those whose result is
      written): each owned fluid particle is looked up in this processor's
      cells; one that is no longer in them is offered to every processor
      whose mesh box (grown by l0) holds it, which accepts it if it lies in
      one of its cells; the lowest accepting processor takes it. A particle
      no processor's cells hold (splash over the open top, wall and dummy
      particles) stays with its owner. Between migrations the owned
      particles stay as they are, so the pressure equation's rows (and
      BoomerAMG's hierarchy) stay too; the ghosts follow the particles
      wherever they go;
    - ghosts, every step: every owned particle within the halo (the
      operators' radius and two spacings) of another processor's region,
      the box around its mesh and its owned particles, is copied there. The
      plan (which particles go where) is kept for the step's refreshes,
      which send only the values.
    Boxes rather than the processor patches themselves, so a processor that
    touches another only at a corner, or a splash above the mesh, still gets
    its ghosts; the price is some ghosts more than needed for a subdomain
    that is far from box-shaped (scotch).

    Ids are the particles' lattice indices (mpsScene), the same in a serial
    and a decomposed run; where two processors' wall patches both place a
    wall or dummy particle at one lattice point (a wall cut by a processor
    boundary), or two processors' cells both hold a fluid lattice point (it
    lies on a face between them, as on a mesh whose faces slope),
    dropDuplicates keeps the lower processor's. Off the lattice (along a
    sloped wall) a particle's id is its place on a finer lattice, the same
    on every processor too.

SourceFiles
    mpsDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef mpsDistribution_H
#define mpsDistribution_H

#include "fvMesh.H"
#include "boundBox.H"
#include "mpsCellGrid.H"
#include "mps/parallel/Distribution.hpp"

#include <vector>

namespace Foam
{

class mpsDistribution
:
    public mps::Distribution
{
    //- A box in the 2D plane
    struct box
    {
        scalar xmin, ymin, xmax, ymax;
        bool near(const mps::Vector& x, scalar d) const
        {
            return x[0] > xmin - d && x[0] < xmax + d
                && x[1] > ymin - d && x[1] < ymax + d;
        }
    };

        const fvMesh& mesh_;
        const scalar spacing_;
        const scalar zMid_;
        //- This processor's cells, for inMyCells
        mpsCellGrid cells_;

        //- Every processor's mesh box (this one's too)
        std::vector<box> meshBoxes_;

        //- The ghost plan of this step: per processor the owned indices sent
        //  there, and where the ghosts received from it start and how many
        std::vector<std::vector<std::size_t>> send_;
        std::vector<std::size_t> ghostStart_, ghostCount_;
        std::size_t owned_ = 0;

        bool inMyCells(const mps::Vector& x) const;
        void migrate(mps::Particles& particles, std::size_t owned, std::vector<std::size_t>& kept);
        //- No particle changes processor: keep the owned ones, in order
        static void keepOwned(mps::Particles& particles, std::size_t owned, std::vector<std::size_t>& kept);
        void appendGhosts(mps::Particles& particles, scalar halo);

        //- Send each ghost's values from its owner: pack(os, values,
        //  indices) writes the owned ones, unpack(is, values, start, count)
        //  reads this processor's ghosts
        template<class Values, class Pack, class Unpack>
        void refreshWith(Values& values, Pack pack, Unpack unpack) const;

        //- refreshWith for `count` arrays of vectors in one message
        void refreshVectors(std::vector<mps::Vector>* const* arrays, label count) const;

public:

        mpsDistribution(const fvMesh& mesh, scalar spacing, scalar zMid);

        bool parallel() const override { return Pstream::parRun(); }

        std::size_t redistribute
        (
            mps::Particles& particles,
            std::size_t owned,
            double halo,
            std::vector<std::size_t>& kept,
            bool migrate
        ) override;

        void refresh(std::vector<double>& values) const override;
        void refresh(std::vector<mps::Vector>& values) const override;
        void refresh(std::vector<char>& values) const override;
        void refresh(std::vector<int>& values) const override;
        void refresh
        (
            std::vector<mps::Vector>& first,
            std::vector<mps::Vector>& second
        ) const override;

        double max(double value) const override;
        double sum(double value) const override;
        long sum(long value) const override;
        long offset(long value) const override;

        //- Drop this processor's particles that a lower processor also
        //  places (same id); returns how many went
        label dropDuplicates(mps::Particles& particles, scalar halo);
};

} // End namespace Foam

#endif
