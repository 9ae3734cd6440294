#include "mpsWater.H"
#include "fvcGrad.H"

#include <algorithm>
#include <cmath>

namespace
{
    Foam::scalar polygonArea(const std::vector<mps::Vector>& poly)
    {
        Foam::scalar twice = 0;
        for (std::size_t k = 0; k < poly.size(); ++k)
        {
            const mps::Vector& a = poly[k];
            const mps::Vector& b = poly[(k + 1) % poly.size()];
            twice += a.x()*b.y() - b.x()*a.y();
        }
        return 0.5*std::abs(twice);
    }
}


Foam::mpsWater::mpsWater(const fvMesh& mesh, const volScalarField& alpha)
:
    mesh_(mesh),
    alpha_(alpha)
{
    const volVectorField grad(fvc::grad(alpha));
    normal_.resize(mesh.nCells());
    forAll(grad, celli)
    {
        normal_[celli] = -mps::Vector(grad[celli].x(), grad[celli].y());
    }
}


std::vector<mps::Vector> Foam::mpsWater::polygon(const label celli) const
{
    const cell& c = mesh_.cells()[celli];
    forAll(c, k)
    {
        const vector& area = mesh_.faceAreas()[c[k]];
        if (std::abs(area.z()) > 0.99*mag(area))
        {
            const face& f = mesh_.faces()[c[k]];
            std::vector<mps::Vector> poly;
            forAll(f, m)
            {
                const point& p = mesh_.points()[f[m]];
                poly.emplace_back(p.x(), p.y());
            }
            return poly;
        }
    }
    return {};
}


Foam::scalar Foam::mpsWater::areaBehind
(
    const std::vector<mps::Vector>& poly,
    const mps::Vector& n,
    const scalar s
)
{
    // Sutherland-Hodgman against the one half-plane n.x <= s
    std::vector<mps::Vector> kept;
    for (std::size_t k = 0; k < poly.size(); ++k)
    {
        const mps::Vector& a = poly[k];
        const mps::Vector& b = poly[(k + 1) % poly.size()];
        const scalar da = n.dot(a) - s;
        const scalar db = n.dot(b) - s;
        if (da <= 0) kept.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0))
        {
            kept.push_back(a + da/(da - db)*(b - a));
        }
    }
    return kept.size() < 3 ? 0 : polygonArea(kept);
}


Foam::scalar Foam::mpsWater::lineAt
(
    const std::vector<mps::Vector>& poly,
    const mps::Vector& n,
    const scalar fraction
)
{
    scalar lo = n.dot(poly.front()), hi = lo;
    for (const mps::Vector& p : poly)
    {
        lo = std::min(lo, n.dot(p));
        hi = std::max(hi, n.dot(p));
    }
    const scalar target = fraction*polygonArea(poly);
    // The area behind the line grows monotonically with s: 60 halvings
    // take the bracket to 1e-18 of the cell's width
    for (int it = 0; it < 60; ++it)
    {
        const scalar mid = 0.5*(lo + hi);
        (areaBehind(poly, n, mid) < target ? lo : hi) = mid;
    }
    return 0.5*(lo + hi);
}


bool Foam::mpsWater::at(const label celli, const mps::Vector& x) const
{
    const scalar a = alpha_[celli];
    if (a >= 1 - 1e-6) return true;
    if (a <= 1e-6) return false;
    const scalar g = normal_[celli].norm();
    const std::vector<mps::Vector> poly = polygon(celli);
    if (g < 1e-9 || poly.size() < 3) return a > 0.5;
    const mps::Vector n = normal_[celli]/g;
    // Strictly behind the line, by more than roundoff: a point on it (a
    // cell half full, its centre on the surface) stays dry, as alpha > 0.5
    // left it
    const scalar width = std::sqrt(polygonArea(poly));
    return n.dot(x) < lineAt(poly, n, a) - 1e-9*width;
}
