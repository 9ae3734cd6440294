#include "mpsCellGrid.H"

#include <algorithm>
#include <cmath>


Foam::mpsCellGrid::mpsCellGrid
(
    const polyMesh& mesh,
    polyMesh::cellDecomposition test
)
:
    mesh_(mesh),
    test_(test)
{
    const label nCells = mesh.nCells();
    if (nCells == 0) return;
    const pointField& points = mesh.points();
    const labelListList& cellPoints = mesh.cellPoints();
    // Each cell's x-y bounding box, and the grid over all of them with
    // about one bucket per cell (the buckets as square as the box allows)
    std::vector<scalar> box(4*nCells);
    scalar xMin = GREAT, yMin = GREAT, xMax = -GREAT, yMax = -GREAT;
    forAll(cellPoints, celli)
    {
        scalar* b = &box[4*celli];
        b[0] = b[1] = GREAT;
        b[2] = b[3] = -GREAT;
        for (const label pointi : cellPoints[celli])
        {
            const point& q = points[pointi];
            b[0] = std::min(b[0], q.x());
            b[1] = std::min(b[1], q.y());
            b[2] = std::max(b[2], q.x());
            b[3] = std::max(b[3], q.y());
        }
        xMin = std::min(xMin, b[0]);
        yMin = std::min(yMin, b[1]);
        xMax = std::max(xMax, b[2]);
        yMax = std::max(yMax, b[3]);
    }
    const scalar width = std::max(xMax - xMin, VSMALL);
    const scalar height = std::max(yMax - yMin, VSMALL);
    const scalar side = std::sqrt(width*height/nCells);
    nx_ = std::max(label(1), label(std::ceil(width/side)));
    ny_ = std::max(label(1), label(std::ceil(height/side)));
    x0_ = xMin;
    y0_ = yMin;
    dx_ = width/nx_;
    dy_ = height/ny_;

    // Two passes (count, then fill) into one array: a bucket's cells in
    // ascending order. Each box a hair wider: a point on a cell's edge and
    // that edge may round into neighbouring buckets (0.47/0.01 < 47)
    const scalar hair = 1e-6*std::min(dx_, dy_);
    start_.assign(nx_*ny_ + 1, 0);
    for (const int fill : {0, 1})
    {
        std::vector<label> next;
        if (fill)
        {
            for (label b = 0; b < nx_*ny_; ++b) start_[b + 1] += start_[b];
            cells_.resize(start_.back());
            next.assign(start_.begin(), start_.end() - 1);
        }
        for (label celli = 0; celli < nCells; ++celli)
        {
            const scalar* b = &box[4*celli];
            for (label j = row(b[1] - hair); j <= row(b[3] + hair); ++j)
            {
                for (label i = column(b[0] - hair); i <= column(b[2] + hair); ++i)
                {
                    if (fill) cells_[next[j*nx_ + i]++] = celli;
                    else ++start_[j*nx_ + i + 1];
                }
            }
        }
    }
}


Foam::label Foam::mpsCellGrid::column(scalar x) const
{
    return std::min(nx_ - 1, std::max(label(0), label(std::floor((x - x0_)/dx_))));
}


Foam::label Foam::mpsCellGrid::row(scalar y) const
{
    return std::min(ny_ - 1, std::max(label(0), label(std::floor((y - y0_)/dy_))));
}


Foam::label Foam::mpsCellGrid::bucket(const point& p) const
{
    if (cells_.empty()) return -1;
    // Outside the grid (beyond a hair): no cell
    const scalar hair = 1e-9*(dx_ + dy_);
    if
    (
        p.x() < x0_ - hair || p.x() > x0_ + nx_*dx_ + hair
     || p.y() < y0_ - hair || p.y() > y0_ + ny_*dy_ + hair
    )
    {
        return -1;
    }
    return row(p.y())*nx_ + column(p.x());
}


Foam::point Foam::mpsCellGrid::midPlane(const point& p) const
{
    // The tests are in 3D: p at the mesh's mid-plane
    return point(p.x(), p.y(), 0.5*(mesh_.bounds().min().z() + mesh_.bounds().max().z()));
}


Foam::label Foam::mpsCellGrid::findCell(const point& p) const
{
    const label b = bucket(p);
    if (b < 0) return -1;
    const point q = midPlane(p);
    for (label k = start_[b]; k < start_[b + 1]; ++k)
    {
        if (mesh_.pointInCell(q, cells_[k], test_)) return cells_[k];
    }
    return -1;
}


bool Foam::mpsCellGrid::findTet
(
    const point& p, label& celli, label& tetFacei, label& tetPti
) const
{
    celli = tetFacei = tetPti = -1;
    const label b = bucket(p);
    if (b < 0) return false;
    const point q = midPlane(p);
    for (label k = start_[b]; k < start_[b + 1]; ++k)
    {
        mesh_.findTetFacePt(cells_[k], q, tetFacei, tetPti);
        if (tetFacei != -1)
        {
            celli = cells_[k];
            return true;
        }
    }
    return false;
}


Foam::label Foam::mpsCellGrid::findNearestCell(const point& p) const
{
    if (cells_.empty()) return -1;
    const vectorField& centres = mesh_.cellCentres();
    const label ic = column(p.x()), jc = row(p.y());
    const scalar h = std::min(dx_, dy_);
    label best = -1;
    scalar bestDistance = GREAT;
    // Rings of buckets around p's (clamped) bucket: a centre in ring r is
    // at least (r - 1) h from p, so the search stops once that exceeds the
    // best distance found
    for (label r = 0; r <= std::max(nx_, ny_); ++r)
    {
        if (best >= 0 && (r - 1)*h > bestDistance) break;
        for (label j = jc - r; j <= jc + r; ++j)
        {
            if (j < 0 || j >= ny_) continue;
            for (label i = ic - r; i <= ic + r; ++i)
            {
                if (i < 0 || i >= nx_) continue;
                if (std::max(std::abs(i - ic), std::abs(j - jc)) != r) continue;
                const label b = j*nx_ + i;
                for (label k = start_[b]; k < start_[b + 1]; ++k)
                {
                    const vector& c = centres[cells_[k]];
                    const scalar d = std::hypot(c.x() - p.x(), c.y() - p.y());
                    if (d < bestDistance)
                    {
                        bestDistance = d;
                        best = cells_[k];
                    }
                }
            }
        }
    }
    return best;
}

