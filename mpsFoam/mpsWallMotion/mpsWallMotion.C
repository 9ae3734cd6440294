#include "mpsWallMotion.H"
#include "IFstream.H"
#include "IOobject.H"

Foam::wordList Foam::mpsWallMotion::patchNames(const dictionary& mpsProperties)
{
    if (!mpsProperties.found("movingWalls")) return wordList();
    return mpsProperties.subDict("movingWalls").toc();
}


Foam::mpsWallMotion::mpsWallMotion
(
    const dictionary& mpsProperties,
    const Time& runTime
)
:
    patches_(patchNames(mpsProperties))
{
    tables_.setSize(patches_.size());
    paths_.setSize(patches_.size());
    entries_.setSize(patches_.size());
    forAll(patches_, b)
    {
        const dictionary& wall =
            mpsProperties.subDict("movingWalls").subDict(patches_[b]);
        entries_.set(b, new dictionary(wall));
        const word tableName = wall.get<word>("table");
        // The case's own constant/tables, in a decomposed run too (as
        // interFoam's tables are read from $FOAM_CASE/constant/tables)
        IOobject io
        (
            tableName, runTime.constant(), "tables", runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        const fileName path =
            runTime.globalPath()/runTime.constant()/"tables"/tableName;
        IFstream is(path);
        if (!is.good() || !io.readHeader(is))
        {
            FatalIOErrorInFunction(wall)
                << "movingWalls " << patches_[b] << ": cannot read the"
                << " displacement table " << path
                << " (a FoamFile with a ((t (X Y Z)) ...) list; the"
                << " wavePaddleTable utility writes it)" << exit(FatalIOError);
        }
        is >> tables_[b];
        paths_[b] = path;
        if (tables_[b].size() < 2)
        {
            FatalIOErrorInFunction(wall)
                << "movingWalls " << patches_[b] << ": the table "
                << path << " needs at least two rows"
                << exit(FatalIOError);
        }
        Info<< "Moving wall " << patches_[b] << " follows " << path
            << " (" << tables_[b].size() << " rows, t = "
            << tables_[b].first().first() << " .. "
            << tables_[b].last().first() << " s)" << endl;
    }
}


void Foam::mpsWallMotion::check
(
    const Time& runTime,
    const scalar spacing,
    const scalar maxCo,
    const scalar maxStep,
    const word& stepName
) const
{
    forAll(patches_, b)
    {
        const List<Tuple2<scalar, vector>>& table = tables_[b];
        const dictionary& wall = entries_[b];
        for (label k = 1; k < table.size(); ++k)
        {
            const scalar t0 = table[k - 1].first(), t1 = table[k].first();
            if (!(t1 > t0))
            {
                FatalIOErrorInFunction(wall)
                    << "movingWalls " << patches_[b] << ": the table "
                    << paths_[b] << " has row " << k << " at t = " << t1
                    << (t1 == t0 ? ", the same time as" : ", before")
                    << " row " << k - 1 << " (t = " << t0 << "): the times"
                    << " of a displacement table must increase row by row."
                    << nl << "    Fix or regenerate the table (wavePaddleTable"
                    << " writes the paddle's)" << exit(FatalIOError);
            }
        }
        // The largest move in one step: at the speed of each row interval,
        // over the step or the interval, whichever is shorter
        scalar worst = 0, speed = 0;
        label worstRow = 1;
        for (label k = 1; k < table.size(); ++k)
        {
            const scalar dt = table[k].first() - table[k - 1].first();
            const scalar moved = mag(table[k].second() - table[k - 1].second());
            const scalar move = moved*min(scalar(1), maxStep/dt);
            if (move > worst)
            {
                worst = move;
                speed = moved/dt;
                worstRow = k;
            }
        }
        const scalar courant = worst/spacing;
        Info<< "Moving wall " << patches_[b] << ": at most " << speed
            << " m/s, Courant number " << courant << " over a step of "
            << stepName << " " << maxStep << endl;
        if (courant > maxCo)
        {
            FatalIOErrorInFunction(wall)
                << "movingWalls " << patches_[b] << ": the table "
                << paths_[b] << " moves the wall by " << worst << " m in one"
                << " time step of up to " << maxStep << " s (" << stepName
                << "), between rows " << worstRow - 1 << " and " << worstRow
                << " (t = " << table[worstRow - 1].first() << " .. "
                << table[worstRow].first() << " s, " << speed << " m/s):"
                << " Courant number " << courant << " > maxCo " << maxCo
                << nl << "    The time step follows the fluid's speed, not"
                << " the wall's, and a wall that jumps so far in one step"
                << " throws the particles in front of it through the other"
                << " walls." << nl << "    Lower " << stepName << " to at most "
                << maxCo*spacing/speed << " s, or smooth the table"
                << exit(FatalIOError);
        }
        const scalar start = runTime.startTime().value();
        const scalar end = runTime.controlDict().get<scalar>("endTime");
        if (table.last().first() < end || table.first().first() > start)
        {
            const bool early = table.last().first() < end;
            WarningInFunction
                << "movingWalls " << patches_[b] << ": the table "
                << paths_[b] << " covers t = " << table.first().first()
                << " .. " << table.last().first() << " s, the run "
                << start << " .. " << end << " s: the wall holds the table's "
                << (early ? "last" : "first") << " displacement "
                << (early ? table.last().second() : table.first().second())
                << (early ? " after t = " : " before t = ")
                << (early ? table.last().first() : table.first().first())
                << " s. Extend the table if it should keep moving" << endl;
        }
    }
}


Foam::vector Foam::mpsWallMotion::displacement(label b, scalar t) const
{
    const List<Tuple2<scalar, vector>>& table = tables_[b];
    if (t <= table.first().first()) return table.first().second();
    if (t >= table.last().first()) return table.last().second();
    label hi = 1;
    while (table[hi].first() < t) ++hi;
    const scalar t0 = table[hi - 1].first(), t1 = table[hi].first();
    const scalar s = (t - t0)/(t1 - t0);
    return (1 - s)*table[hi - 1].second() + s*table[hi].second();
}


void Foam::mpsWallMotion::attach(mps::Simulation& simulation) const
{
    forAll(patches_, b)
    {
        simulation.setBoundaryMotion
        (
            b,
            [this, b](double t)
            {
                const vector d = displacement(b, t);
                return mps::Vector(d.x(), d.y());
            }
        );
    }
}


void Foam::mpsWallMotion::place
(
    mps::Particles& particles,
    const scalar t,
    const scalar deltaT
) const
{
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const label b = particles.boundary[i];
        if (b < 0 || b >= patches_.size()) continue;
        const vector d = displacement(b, t);
        const vector u = (d - displacement(b, t - deltaT))/deltaT;
        particles.position[i] += mps::Vector(d.x(), d.y());
        particles.velocity[i] = mps::Vector(u.x(), u.y());
    }
}
