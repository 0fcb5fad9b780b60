#include "particleEscape.H"
#include "vectorConversion.H"

#include "wordRes.H"

Foam::particleEscape::particleEscape
(
    const fvMesh& mesh,
    const dictionary& dict,
    const particleLocator& locator
)
:
    mesh_(mesh),
    locator_(locator)
{
    // a list of names or patterns; one name without parentheses is taken as a list of one
    wordRes names;
    if (const entry* e = dict.findEntry("escapePatches", keyType::LITERAL))
    {
        ITstream& is = e->stream();
        if (is.size() == 1 && is[0].isStringType())
        {
            names = wordRes(1, wordRe(is[0].stringToken(), wordRe::DETECT));
        }
        else
        {
            names = dict.get<wordRes>("escapePatches");
        }
    }
    if (names.empty()) return;
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const labelList ids = pbm.patchSet(names).sortedToc();
    if (ids.empty())
    {
        wordList valid;
        for (const polyPatch& pp : pbm) if (!pp.coupled()) valid.append(pp.name());
        FatalIOErrorInFunction(dict)
            << "escapePatches " << names << " names no patch of the mesh" << nl
            << "    Valid: the mesh's patches " << valid << nl << exit(FatalIOError);
    }
    const dictionary* walls = dict.findDict("walls");
    for (const label p : ids)
    {
        const polyPatch& pp = pbm[p];
        if (pp.coupled()) continue;
        if (walls && walls->found(pp.name(), keyType::REGEX))
        {
            FatalIOErrorInFunction(dict)
                << "escapePatches: patch " << pp.name() << " is also a DEM wall in walls {}"
                << nl << "    A patch is either a wall the particles meet or an open boundary"
                << " they leave through: remove it from one of the two" << nl
                << exit(FatalIOError);
        }
        const labelUList& owner = pp.faceCells();
        forAll(owner, k) faces_[owner[k]].push_back(pp.start() + k);
        Info<< "thermalDEM: particles leave through patch " << pp.name()
            << " (escapePatches)" << nl;
    }
}


Foam::particleEscape::carriedOut Foam::particleEscape::run
(
    thermalDEM::System& sys,
    particleCouplingValues& values
)
{
    carriedOut out;
    std::vector<std::size_t> leaving;
    const auto& P = sys.view();
    const std::size_t n = P.nOwned;
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    for (std::size_t i = 0; i < n; ++i)
    {
        const auto it = faces_.find(i < values.cell.size() ? values.cell[i] : -1);
        if (it == faces_.end()) continue;
        const point x = toVector(P.x[i]);
        bool beyond = false;
        for (const label f : it->second) beyond = beyond || ((x - Cf[f]) & Sf[f]) > 0;
        if (!beyond || locator_.treeFindCell(x) >= 0) continue;
        leaving.push_back(i);
        out.add(P, i);
    }
    if (!leaving.empty())
    {
        values.remove(leaving, n);
        sys.removeOwned(leaving);
    }
    out.reduce();
    total_ += out;
    return out;
}
