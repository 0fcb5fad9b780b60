#include "injectionSources.H"
#include "propertiesKeywords.H"
#include "parallel/ranks.H"
#include "parallel/wholePatch.H"

#include "thermalDEM/dem/inputValidation.hpp"

#include "IFstream.H"
#include "wallPolyPatch.H"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{

using namespace Foam;

// An entry that starts too late brings nothing in this run: valid (a later run continues),
// so a warning, not silence. A stream brings particles from its start on, a batch in the
// step that starts at its time (lead: the last step, by which its time must come).
void warnIfAfterEnd
(
    const dictionary& d, const word& name, const char* key, scalar t, const fvMesh& mesh,
    scalar lead
)
{
    const scalar tEnd = mesh.time().endTime().value();
    const scalar latest = tEnd - lead + 1e-6*mesh.time().deltaTValue();
    if (lead > 0 ? t <= latest : t < tEnd) return;
    IOWarningInFunction(d)
        << "injection " << name << " " << key << " " << t << " is too late to enter by endTime "
        << tEnd << " (system/controlDict)"
        << (lead > 0 ? ": a batch enters in the step that starts at its time" : "")
        << "; nothing enters in this run" << endl;
}


// A time, rate or velocity that is not a finite number is refused
void requireFinite(const dictionary& d, const word& key, scalar v, const char* valid)
{
    if (!std::isfinite(v))
    {
        FatalIOErrorInFunction(d)
            << "injection " << d.dictName() << " " << key << " " << v << " is not valid;"
            << " expected " << valid << nl << exit(FatalIOError);
    }
}


// The undecomposed case's constant/<file> on every rank: each rank must see every centre
// of an injection, in the file's order (the ids follow it)
pointField readAllPositions(const dictionary& d, const fvMesh& mesh, const word& file)
{
    const fileName f = mesh.time().globalPath()/mesh.time().constant()/file;
    IFstream is(f);
    if (!is.good())
    {
        FatalIOErrorInFunction(d)
            << "injection " << d.dictName() << " positionsFile " << file << ": cannot read "
            << f << nl << "    Expected a vectorField of centres (DPMFoam's format) there"
            << nl << exit(FatalIOError);
    }
    IOobject hdr(file, mesh.time().constant(), mesh);
    hdr.readHeader(is);
    return pointField(is);
}

} // namespace


Foam::wordList Foam::injectedKinds(const dictionary& props)
{
    wordList names;
    const dictionary* inj = props.findDict("injection");
    if (!inj) return names;
    for (const entry& e : *inj)
    {
        word k;
        if (e.isDict() && e.dict().readIfPresent("kind", k) && !names.found(k)) names.append(k);
    }
    return names;
}


Foam::injectionSource::injectionSource
(
    const word& name,
    label index,
    const dictionary& d,
    const dictionary& props,
    const List<particleKind>& kinds,
    const fvMesh& mesh,
    const particleLocator& locator,
    const dictionary& state,
    const std::function<bool(const point&, scalar)>& clearOfWalls
)
:
    name_(name)
{
    const word type = d.get<word>("type");
    if (type == "positions") type_ = sourceType::positions;
    else if (type == "patch") type_ = sourceType::patch;
    else
    {
        FatalIOErrorInFunction(d)
            << "injection " << name << " type " << type << " is not valid; expected one of"
            << " (positions patch)" << nl << exit(FatalIOError);
    }
    const keywordList& keys =
        type_ == sourceType::positions
      ? propertiesKeywords::injectionPositions()
      : propertiesKeywords::injectionPatch();
    checkKeywords(d, keys);

    const word kindName = d.get<word>("kind");
    forAll(kinds, k) if (kinds[k].name == kindName) kind_ = k;
    if (kind_ < 0)
    {
        FatalIOErrorInFunction(d)
            << "injection " << name << " kind " << kindName << " is not a kind of particles {}"
            << nl << "    Valid kinds: " << kindNames(kinds) << nl << exit(FatalIOError);
    }
    kindPtr_ = &kinds[kind_];

    keywordReader r(d, keys);
    U_ = r.get<vector>("U");
    for (direction c = 0; c < vector::nComponents; ++c)
    {
        requireFinite(d, "U", U_[c], "a finite velocity (x y z) [m/s]");
    }
    T_ = kindPtr_->T;
    if (d.readIfPresent("T", T_))
    {
        if (!(std::isfinite(T_) && T_ > 0 && T_ <= thermalDEM::maxTemperature))
        {
            FatalIOErrorInFunction(d)
                << "injection " << name << " T " << T_ << " is not valid; expected a finite"
                << " value > 0 [K] and at most " << thermalDEM::maxTemperature << " K" << nl
                << exit(FatalIOError);
        }
        warnIfNotKelvin(d, "injection " + name, T_);
    }
    const label seed = r.get<label>("seed");
    stream_ = std::uint64_t(seed) + ((std::uint64_t(index) + 1) << 32);

    state.readIfPresent("done", done_);
    state.readIfPresent("carry", carry_);
    state.readIfPresent("drawn", drawn_);
    state.readIfPresent("wallDropped", wallDropped_);

    if (type_ == sourceType::positions) readPositions(d, mesh, locator, clearOfWalls);
    else readPatch(d, mesh, props);
}


void Foam::injectionSource::readPositions
(
    const dictionary& d,
    const fvMesh& mesh,
    const particleLocator& locator,
    const std::function<bool(const point&, scalar)>& clearOfWalls
)
{
    time_ = d.get<scalar>("time");
    requireFinite(d, "time", time_, "a finite time [s]");
    const scalar t0 = mesh.time().startTime().value();
    if (!done_ && time_ < t0 - 1e-6*mesh.time().deltaTValue())
    {
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " time " << time_ << " is before the start time "
            << t0 << nl << "    Expected a time >= " << t0 << " (the particles of the start"
            << " are the kinds' fill or positionsFile)" << nl << exit(FatalIOError);
    }
    if (!done_) warnIfAfterEnd(d, name_, "time", time_, mesh, mesh.time().deltaTValue());
    const word file = d.get<word>("positionsFile");
    points_ = readAllPositions(d, mesh, file);
    if (points_.empty())
    {
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " positionsFile " << file << ": constant/" << file
            << " holds no particle" << nl << exit(FatalIOError);
    }
    d_.setSize(points_.size());
    forAll(d_, j)
    {
        d_[j] = kindPtr_->size(counterUniform(stream_, std::uint64_t(j)));
    }
    // every centre in some rank's cells, clear of the walls and of the others
    boolList inMesh(points_.size(), false);
    forAll(points_, j) inMesh[j] = locator.treeFindCell(points_[j]) >= 0;
    ranks::orOverRanks(inMesh);
    forAll(points_, j)
    {
        std::string why;
        if (!inMesh[j]) why = "is outside the mesh";
        else if (!clearOfWalls(points_[j], 0.5*d_[j])) why = "overlaps a DEM wall";
        for (label i = 0; i < j && why.empty(); ++i)
        {
            if (mag(points_[i] - points_[j]) < 0.5*(d_[i] + d_[j]))
            {
                why = "overlaps the sphere of entry " + std::to_string(i);
            }
        }
        if (why.empty()) continue;
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " positionsFile " << file << ": entry " << j
            << ", centre " << points_[j] << " (d " << d_[j] << " m) " << why.c_str() << nl
            << "    Expected centres in the mesh, each sphere clear of the DEM walls and of"
            << " the others" << nl << exit(FatalIOError);
    }
}


void Foam::injectionSource::readPatch
(
    const dictionary& d,
    const fvMesh& mesh,
    const dictionary& props
)
{
    keywordReader r(d, propertiesKeywords::injectionPatch());
    patch_ = d.get<word>("patch");
    const polyBoundaryMesh& pbm = mesh.boundaryMesh();
    const label p = pbm.findPatchID(patch_);
    const dictionary* walls = props.findDict("walls");
    wordList valid;
    for (const polyPatch& pp : pbm)
    {
        if
        (
            !pp.coupled() && !isA<wallPolyPatch>(pp) && pp.type() != "empty"
         && !(walls && walls->found(pp.name(), keyType::REGEX))
        )
        {
            valid.append(pp.name());
        }
    }
    std::string why;
    if (p < 0) why = "is no patch of the mesh";
    else if (pbm[p].coupled() || pbm[p].type() == "empty")
    {
        why = "is a " + pbm[p].type() + " patch";
    }
    else if (isA<wallPolyPatch>(pbm[p]) || (walls && walls->found(patch_, keyType::REGEX)))
    {
        why = "is a DEM wall (walls {})";
    }
    if (!why.empty())
    {
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " patch " << patch_ << " " << why.c_str() << nl
            << "    Valid: the open patches of the mesh that are not DEM walls " << valid << nl
            << exit(FatalIOError);
    }
    rate_ = r.get<scalar>("rate");
    if (!(std::isfinite(rate_) && rate_ > 0))
    {
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " rate " << rate_ << " is not valid; expected a"
            << " finite number of particles per second > 0 [1/s]" << nl << exit(FatalIOError);
    }
    start_ = r.get<scalar>("start");
    requireFinite(d, "start", start_, "a finite time [s]");
    if (d.readIfPresent("end", end_))
    {
        if (!(std::isfinite(end_) && end_ >= start_))
        {
            FatalIOErrorInFunction(d)
                << "injection " << name_ << " end " << end_ << " is not valid; expected a"
                << " finite time >= start " << start_ << " [s]" << nl << exit(FatalIOError);
        }
    }
    warnIfAfterEnd(d, name_, "start", start_, mesh, 0);

    // the whole patch on every rank, in the undecomposed face order: every rank draws the
    // same points
    const polyPatch& pp = pbm[p];
    pointField pts(pp.localPoints());
    faceList faces(pp.localFaces());
    wholePatch(mesh, pp, pts, faces);
    scalar total = 0;
    for (const face& f : faces)
    {
        const vector n = f.areaNormal(pts);
        const scalar A = mag(n);
        if (A <= 0) continue;
        for (label k = 1; k + 1 < f.size(); ++k)
        {
            triangle t{pts[f[0]], pts[f[k]], pts[f[k + 1]], -n/A};
            const scalar a = 0.5*mag((t.b - t.a) ^ (t.c - t.a));
            if (a <= 0) continue;
            total += a;
            triangles_.push_back(t);
            cumulativeArea_.push_back(total);
        }
    }
    if (triangles_.empty())
    {
        FatalIOErrorInFunction(d)
            << "injection " << name_ << " patch " << patch_ << " has no face of area > 0"
            << nl << exit(FatalIOError);
    }
}


Foam::point Foam::injectionSource::drawOnPatch(std::uint64_t k, scalar r) const
{
    // a triangle by area, then a uniform point in it (square-root parametrisation: Osada,
    // Funkhouser, Chazelle & Dobkin 2002, "Shape distributions")
    const scalar u = counterUniform(stream_, 4*k)*cumulativeArea_.back();
    const std::size_t i = std::min
    (
        std::size_t(std::upper_bound(cumulativeArea_.begin(), cumulativeArea_.end(), u)
                  - cumulativeArea_.begin()),
        triangles_.size() - 1
    );
    const triangle& t = triangles_[i];
    const scalar s = std::sqrt(counterUniform(stream_, 4*k + 1));
    const scalar v = counterUniform(stream_, 4*k + 2);
    return (1 - s)*t.a + s*(1 - v)*t.b + s*v*t.c + r*t.inward;
}


void Foam::injectionSource::candidates
(
    label index,
    scalar t1,
    scalar dt,
    const std::function<bool(const point&, scalar)>& clearOfWalls,
    std::vector<injectionCandidate>& out
)
{
    const scalar t0 = t1 - dt;
    const scalar tol = 1e-6*dt;
    if (type_ == sourceType::positions)
    {
        if (done_ || t0 < time_ - tol) return;
        forAll(points_, j) out.push_back({index, points_[j], d_[j], 0});
        done_ = true;
        return;
    }
    // the part of the step inside [start, end]; a whole step is dt itself
    const scalar lo = start_ <= t0 + tol ? t0 : start_;
    const scalar hi = end_ >= t1 - tol ? t1 : end_;
    if (!(hi > lo)) return;
    const scalar span = (lo == t0 && hi == t1) ? dt : hi - lo;
    const scalar due = rate_*span + carry_;
    const label n = label(std::floor(due));
    carry_ = due - n;
    for (label j = 0; j < n; ++j)
    {
        bool placed = false;
        for (label draw = 0; draw < maxWallDraws && !placed; ++draw)
        {
            const std::uint64_t k = nextDraw();
            const scalar d = kindPtr_->size(counterUniform(stream_, 4*k + 3));
            const point x = drawOnPatch(k, 0.5*d);
            if (clearOfWalls(x, 0.5*d))
            {
                out.push_back({index, x, d, 0});
                placed = true;
            }
        }
        if (!placed) ++wallDropped_;
    }
}


Foam::dictionary Foam::injectionSource::state() const
{
    dictionary s;
    s.add("done", done_);
    s.add("carry", carry_);
    s.add("drawn", drawn_);
    s.add("wallDropped", wallDropped_);
    return s;
}


std::string Foam::injectionSource::describe() const
{
    std::ostringstream os;
    os << "injection " << name_ << ": kind " << kindPtr_->name << ", ";
    if (type_ == sourceType::positions)
    {
        os << points_.size() << " particles at t = " << time_;
    }
    else
    {
        os << "patch " << patch_ << " (" << triangles_.size() << " triangles, "
           << cumulativeArea_.back() << " m2), rate " << rate_ << " 1/s from " << start_
           << " s to ";
        if (end_ < GREAT) os << end_ << " s"; else os << "the end";
    }
    os << ", U (" << U_.x() << " " << U_.y() << " " << U_.z() << ") m/s, T " << T_ << " K";
    return os.str();
}
