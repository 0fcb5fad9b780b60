#include "particleLocator.H"
#include "vectorConversion.H"

#include <sstream>

Foam::particleLocator::particleLocator(const fvMesh& mesh)
:
    // face-plane point-in-cell tests: exact for the convex cells of a block mesh, and several
    // times cheaper than the default tet decomposition (every particle and divided point
    // is located every step)
    search_(mesh, polyMesh::FACE_PLANES),
    localBox_(mesh.points(), false),
    Cf_(mesh.faceCentres()),
    Sf_(mesh.faceAreas()),
    C_(mesh.cellCentres())
{
    localBox_.inflate(1e-6);
    const cellList& cells = mesh.cells();
    const labelUList& own = mesh.faceOwner();
    const labelUList& nei = mesh.faceNeighbour();
    start_.reserve(cells.size() + 1);
    start_.push_back(0);
    forAll(cells, c)
    {
        for (const label f : cells[c])
        {
            face_.push_back(own[f] == c ? int(f) + 1 : -(int(f) + 1));
            across_.push_back
            (
                mesh.isInternalFace(f) ? int(own[f] == c ? nei[f] : own[f]) : -1
            );
        }
        start_.push_back(int(face_.size()));
    }
}


Foam::label Foam::particleLocator::walkFrom(const point& x, label seed) const
{
    label cur = seed;
    scalar nearest = magSqr(C_[cur] - x);
    for (;;)
    {
        label next = -1;
        for (int k = start_[cur]; k < start_[cur + 1]; ++k)
        {
            const label c = across_[k];
            if (c < 0) continue;
            if (inCell(x, c)) return c;
            const scalar d2 = magSqr(C_[c] - x);
            if (d2 < nearest) { nearest = d2; next = c; }
        }
        if (next < 0) return -1;
        cur = next;
    }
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
