#include "demWalls.H"
#include "parallel/wholePatch.H"
#include "cloudSettings.H"
#include "propertiesKeywords.H"
#include "vectorConversion.H"

#include "thermalDEM/dem/inputValidation.hpp"

#include "labelIOList.H"
#include "wallPolyPatch.H"

namespace
{

using namespace Foam;

// Is the wall adiabatic (else at a fixed temperature)?
const thermalDEM::Selector<bool>& wallThermalModels()
{
    static const thermalDEM::Selector<bool> s
    (
        "thermal", {{"adiabatic", true}, {"fixedTemperature", false}}
    );
    return s;
}


// The patch's flat sides as DEM planes: faces grouped by plane (unit normal into the domain
// and offset n.x, to 1e-9 of the patch's size); more than six planes is not a set of flat
// sides. The particles must meet only the part of each plane the patch covers.
void addPlanes
(
    const dictionary& wallsDict,
    const word& name,
    const pointField& pts,
    const faceList& faces,
    const thermalDEM::TriangleWall& w,
    thermalDEM::System& sys
)
{
    const scalar tol = 1e-9*max(mag(boundBox(pts).span()), SMALL);
    struct plane { vector n; scalar offset; point x; };
    std::vector<plane> planes;
    for (const face& f : faces)
    {
        const vector n = -f.unitNormal(pts);        // boundary normals point outwards
        const point x = f.centre(pts);
        bool found = false;
        for (const plane& q : planes)
        {
            if (mag(n - q.n) < 1e-9 && mag((n & x) - q.offset) < tol) { found = true; break; }
        }
        if (!found) planes.push_back({n, n & x, x});
        if (planes.size() > 6)
        {
            FatalIOErrorInFunction(wallsDict)
                << "patch " << name << " is not made of flat sides (more than 6 planes)"
                << " but has plane yes" << nl << "    Remove plane yes to use its faces"
                << nl << exit(FatalIOError);
        }
    }
    for (std::size_t k = 0; k < planes.size(); ++k)
    {
        thermalDEM::PlaneWall pw;
        pw.name = name + (planes.size() > 1 ? "_" + std::to_string(k) : "");
        pw.point = toVec3(planes[k].x);
        pw.normal = toVec3(planes[k].n);
        pw.material = w.material;
        pw.rigid = w.rigid;
        pw.thermal = w.thermal;
        sys.addWall(pw);
    }
    Info<< "thermalDEM: wall patch " << name << ": " << label(planes.size())
        << " plane(s)" << nl;
}


// The entry of a patch in walls {}, or null when it is not a DEM wall
const dictionary* wallEntry(const dictionary& wallsDict, const polyPatch& pp)
{
    // Wall patches are DEM walls, and must have an entry (regular expressions allowed).
    // Other patches (an inlet that is also the distributor plate) are DEM walls only
    // when named literally in walls {}.
    if (!isA<wallPolyPatch>(pp)) return wallsDict.findDict(pp.name(), keyType::LITERAL);
    const dictionary* wd = wallsDict.findDict(pp.name(), keyType::REGEX);
    if (!wd)
    {
        FatalIOErrorInFunction(wallsDict)
            << "wall patch " << pp.name() << " has no entry in walls {}" << nl
            << "    Give it one: " << pp.name()
            << " { material <name>; rigid yes; thermal adiabatic; }"
            << " or thermal fixedTemperature; T <K>;" << nl
            << "    (regular expressions allowed; entries: " << wallsDict.toc() << ")"
            << nl << exit(FatalIOError);
    }
    return wd;
}

// Every entry of walls {} names a patch (literally or as a regular expression): an entry
// that names none (a misspelt patch) would be ignored, and its wall missing
void requireEveryEntryUsed(const fvMesh& mesh, const dictionary& wallsDict)
{
    const wordList patches(mesh.boundaryMesh().names());
    for (const entry& e : wallsDict)
    {
        bool used = false;
        for (const word& name : patches)
        {
            used = used || (e.keyword().isPattern() ? e.keyword().match(name) : e.keyword() == name);
        }
        if (!used)
        {
            FatalIOErrorInFunction(wallsDict)
                << "walls entry " << e.keyword() << " names no patch of the mesh; did you mean "
                << nearestKeyword(e.keyword(), patches) << "?" << nl
                << "    Patches: " << patches << nl << exit(FatalIOError);
        }
    }
}

} // namespace


void Foam::addDEMWalls(const fvMesh& mesh, const dictionary& dict, thermalDEM::System& sys)
{
    const dictionary& wallsDict = dict.subDict("walls");
    const auto& mats = sys.materials();
    requireEveryEntryUsed(mesh, wallsDict);

    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        const dictionary* wd = wallEntry(wallsDict, pp);
        if (!wd) continue;

        thermalDEM::TriangleWall w;
        w.name = pp.name();
        keywordReader r(*wd, propertiesKeywords::wall());
        const word matName = r.get<word>("material");
        w.material = mats.index(matName);
        if (w.material < 0)
        {
            FatalIOErrorInFunction(*wd)
                << "unknown material " << matName << " for wall " << pp.name() << nl
                << "    Valid materials are: " << dict.subDict("materials").sortedToc()
                << nl << exit(FatalIOError);
        }
        w.rigid = r.get<bool>("rigid");
        w.thermal.adiabatic = selectModel
        (
            *wd, "thermal", wallThermalModels(), r.deflt("thermal"), "walls." + pp.name() + ".thermal"
        ).value;
        if (!w.thermal.adiabatic)
        {
            w.thermal.T = r.get<scalar>("T");
            const scalar T = w.thermal.T;
            if (!(std::isfinite(T) && T > 0 && T <= thermalDEM::maxTemperature))
            {
                FatalIOErrorInFunction(*wd)
                    << "wall " << pp.name() << ": T " << T << " is not valid;"
                    << " expected a finite temperature > 0 [K] and at most "
                    << thermalDEM::maxTemperature << " K" << nl << exit(FatalIOError);
            }
            warnIfNotKelvin(*wd, "wall " + pp.name(), T);
        }
        const bool plane = r.get<bool>("plane");
        Info<< "thermalDEM: wall " << pp.name() << ": " << r.str().c_str() << nl;

        pointField pts(pp.localPoints());
        faceList faces(pp.localFaces());
        wholePatch(mesh, pp, pts, faces);

        if (plane)
        {
            addPlanes(wallsDict, pp.name(), pts, faces, w, sys);
            continue;
        }

        // The patch's faces, fan-triangulated from their first point
        for (const point& x : pts) w.vertices.push_back(toVec3(x));
        for (const face& f : faces)
        {
            for (label k = 1; k + 1 < f.size(); ++k)
            {
                w.triangles.push_back({int(f[0]), int(f[k]), int(f[k + 1])});
            }
        }
        sys.addWall(w);
    }
}
