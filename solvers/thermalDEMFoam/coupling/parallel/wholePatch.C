#include "wholePatch.H"

#include "labelIOList.H"

void Foam::wholePatch(const fvMesh& mesh, const polyPatch& pp, pointField& pts, faceList& faces)
{
    if (!Pstream::parRun()) return;
    labelList gFace(pp.size(), -1);
    IOobject io
    (
        "faceProcAddressing", mesh.facesInstance(), polyMesh::meshSubDir, mesh,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (io.typeHeaderOk<labelIOList>(true))
    {
        const labelIOList addr(io);
        forAll(gFace, i) gFace[i] = mag(addr[pp.start() + i]) - 1;
    }
    List<pointField> allPts(Pstream::nProcs());
    List<faceList> allFaces(Pstream::nProcs());
    List<labelList> allIds(Pstream::nProcs());
    allPts[Pstream::myProcNo()] = pts;
    allFaces[Pstream::myProcNo()] = faces;
    allIds[Pstream::myProcNo()] = gFace;
    Pstream::gatherList(allPts);
    Pstream::scatterList(allPts);
    Pstream::gatherList(allFaces);
    Pstream::scatterList(allFaces);
    Pstream::gatherList(allIds);
    Pstream::scatterList(allIds);
    DynamicList<point> p;
    DynamicList<face> f;
    DynamicList<label> ids;
    bool canonical = true;
    forAll(allPts, proci)
    {
        const label offset = p.size();
        p.append(allPts[proci]);
        forAll(allFaces[proci], k)
        {
            face fc = allFaces[proci][k];
            for (label& v : fc) v += offset;
            f.append(fc);
            ids.append(allIds[proci][k]);
            canonical = canonical && allIds[proci][k] >= 0;
        }
    }
    if (canonical)
    {
        labelList order;
        sortedOrder(ids, order);
        faceList sorted(f.size());
        forAll(order, k) sorted[k] = f[order[k]];
        f = sorted;
    }
    pts.transfer(p);
    faces.transfer(f);
}
