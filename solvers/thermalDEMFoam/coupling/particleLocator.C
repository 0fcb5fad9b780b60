#include "particleLocator.H"
#include "vectorConversion.H"

#include <sstream>

Foam::particleLocator::particleLocator(const fvMesh& mesh)
:
    // face-plane point-in-cell tests: exact for the convex cells of a block mesh, and several
    // times cheaper than the default tet decomposition (every particle and divided point
    // is located every step)
    search_(mesh, polyMesh::FACE_PLANES),
    localBox_(mesh.points(), false)
{
    localBox_.inflate(1e-6);
}


Foam::particleLocator::outside Foam::particleLocator::locate
(
    const thermalDEM::Particles& P,
    std::vector<long>& cell
) const
{
    cell.resize(P.nOwned, -1);
    outside out;
    std::ostringstream first;
    for (std::size_t i = 0; i < P.nOwned; ++i)
    {
        const label c = relocate(toVector(P.x[i]), cell[i]);
        cell[i] = c;
        if (c < 0)
        {
            if (out.n < 5) first << " " << P.gid[i];
            ++out.n;
        }
    }
    out.firstIds = first.str();
    return out;
}
