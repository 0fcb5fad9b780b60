#include "dem/system.hpp"

#include "dem/contact.hpp"
#include "dem/hertz.hpp"

#include "common/error.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <type_traits>
#include <unordered_map>

namespace thermalDEM {

namespace {
const double inf = std::numeric_limits<double>::infinity();

// phi(z) = (1 - exp(-z))/z, the exact-integration weight of a linear relaxation over one step;
// phi -> 1 for z -> 0 (explicit limit), phi ~ 1/z for z -> inf (relaxed state).
inline double relaxWeight(double z)
{
    return z < 1e-8 ? 1 - 0.5 * z : -std::expm1(-z) / z;
}

std::string particleName(const Particles& p, std::size_t i)
{
    return "particle " + str(p.gid[i]);
}
}

const Selector<TemperatureIntegrator>& temperatureIntegrators()
{
    static const Selector<TemperatureIntegrator> s(
        "temperatureIntegrator",
        {{"explicit", TemperatureIntegrator::explicitEuler},
         {"exponential", TemperatureIntegrator::exponential}});
    return s;
}

System::System(MaterialTable materials, DEMSettings settings)
:
    mats_(std::move(materials)), set_(std::move(settings))
{
    correction_ = conductionCorrections().select(set_.conductionCorrection);
    tint_ = temperatureIntegrators().select(set_.temperatureIntegrator);
}

void System::log(const std::string& s) const
{
    if (set_.log) set_.log(s);
    else std::clog << s << std::flush;
}

std::int64_t System::addParticle(const ParticleInit& q, bool ghost)
{
    if (q.material < 0 || q.material >= mats_.size())
    {
        throw InputError("particle " + str(q.gid), "material", str(q.material),
                         "an index in [0, " + str(mats_.size()) + ")");
    }
    ParticleInit c = q;
    if (c.gid < 0) c.gid = nextGid_;
    nextGid_ = std::max(nextGid_, c.gid + 1);
    const Material& m = mats_[c.material];
    p_.add(c, m.rho, m.cp, ghost);
    if (initialised_) rebuildLists();
    return c.gid;
}

int System::addWall(const PlaneWall& w)
{
    PlaneWall c = w;
    const double l = norm(c.normal);
    if (!(l > 0) || !isFinite(c.point) || !std::isfinite(l))
    {
        throw InputError("wall " + c.name, "normal", str(c.normal.x) + " " + str(c.normal.y) + " "
                         + str(c.normal.z), "a finite non-zero vector");
    }
    c.normal *= 1 / l;
    planes_.push_back(c);
    return int(planes_.size()) - 1;
}

int System::addWall(const TriangleWall& w)
{
    for (const auto& t : w.triangles)
    {
        for (int k : t)
        {
            if (k < 0 || k >= int(w.vertices.size()))
            {
                throw InputError("wall " + w.name, "triangle vertex", str(k),
                                 "an index in [0, " + str(w.vertices.size()) + ")");
            }
        }
    }
    meshes_.push_back(w);
    return int(meshes_.size()) - 1;
}

void System::setMeshVertices(int k, const std::vector<Vec3>& vertices)
{
    meshes_.at(k).vertices = vertices;
    if (initialised_) rebuildWallLists();
}

void System::initialise()
{
    mats_.finalise();
    const int nm = mats_.size();
    pairKernel_.resize(nm * nm);
    for (int a = 0; a < nm; ++a)
    {
        for (int b = 0; b < nm; ++b)
        {
            const PairCoefficients& c = mats_.pair(a, b);
            pairKernel_[a * nm + b] = {KernelCoefficients::from(c),
                2 * c.lambdaH * conductanceCorrection(correction_, c.Estar, c.EstarReal), c.e};
        }
    }
    pairTable_ = PairTable();
    for (const auto& q : pairKernel_)
    {
        pairTable_.Estar.push_back(q.k.Estar);
        pairTable_.Gstar.push_back(q.k.Gstar);
        pairTable_.damp.push_back(q.k.damp);
        pairTable_.tanRatio.push_back(q.k.tanRatio);
        pairTable_.mu.push_back(q.k.mu);
        pairTable_.muRoll.push_back(q.k.muRoll);
        pairTable_.rollDamping.push_back(q.k.rollDamping);
        pairTable_.cond.push_back(q.cond);
    }
    auto wallKernels = [&](int mat, bool rigid)
    {
        std::vector<PairKernel> k(nm);
        for (int a = 0; a < nm; ++a)
        {
            const PairCoefficients c = mats_.wallPair(a, mat, rigid);
            k[a] = {KernelCoefficients::from(c),
                    2 * c.lambdaH * conductanceCorrection(correction_, c.Estar, c.EstarReal), c.e};
        }
        return k;
    };
    planeKernel_.clear();
    for (const auto& w : planes_)
    {
        if (w.material < 0 || w.material >= nm)
            throw InputError("wall " + w.name, "material", str(w.material), "a material index");
        auto k = wallKernels(w.material, w.rigid);
        planeKernel_.insert(planeKernel_.end(), k.begin(), k.end());
    }
    meshKernel_.clear();
    for (const auto& w : meshes_)
    {
        if (w.material < 0 || w.material >= nm)
            throw InputError("wall " + w.name, "material", str(w.material), "a material index");
        auto k = wallKernels(w.material, w.rigid);
        meshKernel_.insert(meshKernel_.end(), k.begin(), k.end());
    }
    validateParticles();
    if (set_.skin <= 0)
    {
        double rmax = 0;
        for (double r : p_.radius) rmax = std::max(rmax, r);
        set_.skin = 0.1 * rmax;
    }
    anyRolling_ = false;
    if (set_.rollingFriction)
    {
        for (const auto& k : pairKernel_) anyRolling_ |= k.k.muRoll > 0;
        for (const auto& k : planeKernel_) anyRolling_ |= k.k.muRoll > 0;
        for (const auto& k : meshKernel_) anyRolling_ |= k.k.muRoll > 0;
    }
    rebuildLists();
    validateOverlaps();
    computeForces(0);
    assessStability();
    initialised_ = true;
}

void System::validateParticles() const
{
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        const std::string w = particleName(p_, i);
        if (!(std::isfinite(p_.radius[i]) && p_.radius[i] > 0))
            throw InputError(w, "radius", str(p_.radius[i]), "a finite value > 0 [m]");
        auto vec = [&](const char* k, const Vec3& a)
        {
            if (!isFinite(a))
                throw InputError(w, k, str(a.x) + " " + str(a.y) + " " + str(a.z), "finite values");
        };
        vec("position", p_.x[i]);
        vec("velocity", p_.v[i]);
        vec("angular velocity", p_.omega[i]);
        if (!(std::isfinite(p_.T[i]) && p_.T[i] > 0))
            throw InputError(w, "temperature", str(p_.T[i]), "a finite value > 0 [K]");
        for (const auto& pl : planes_)
        {
            const double d = signedDistance(pl, p_.x[i]);
            if (d < 0)
                throw InputError(w, "position (outside wall " + pl.name + ")",
                                 str(p_.x[i].x) + " " + str(p_.x[i].y) + " " + str(p_.x[i].z),
                                 "a centre on the inner side of the wall (signed distance "
                                 + str(d) + " m)");
        }
    }
}

void System::validateOverlaps() const
{
    const double lim = set_.maxInitialOverlap;
    for (std::size_t i = 0; i < p_.size(); ++i)
    {
        for (std::uint32_t e = nl_.start[i]; e < nl_.start[i + 1]; ++e)
        {
            const std::size_t k = nl_.j[e];
            const double delta = p_.radius[i] + p_.radius[k] - norm(p_.x[i] - p_.x[k]);
            const double frac = delta / std::min(p_.radius[i], p_.radius[k]);
            if (frac > lim)
                throw InputError(particleName(p_, i) + " and " + particleName(p_, k),
                                 "initial overlap / smaller radius", str(frac),
                                 "<= maxInitialOverlap = " + str(lim));
        }
        for (const auto& pl : planes_)
        {
            const double frac = (p_.radius[i] - signedDistance(pl, p_.x[i])) / p_.radius[i];
            if (frac > lim)
                throw InputError(particleName(p_, i) + " and wall " + pl.name,
                                 "initial overlap / radius", str(frac),
                                 "<= maxInitialOverlap = " + str(lim));
        }
    }
}

void System::assessStability()
{
    StabilityReport r;
    r.dt = set_.dt;
    if (!(std::isfinite(set_.dt) && set_.dt > 0))
        throw InputError("DEM settings", "dt", str(set_.dt), "a finite value > 0 [s]");
    const std::size_t n = p_.nOwned;
    // Largest expected impact speed
    double v = set_.maxImpactSpeed;
    if (v <= 0)
    {
        const double g = norm(set_.gravity);
        const Vec3 gh = g > 0 ? (1 / g) * set_.gravity : Vec3{};
        double lo = inf, hi = -inf, vmax = 0, umax = 0, rmax = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            lo = std::min(lo, dot(p_.x[i], gh));
            hi = std::max(hi, dot(p_.x[i], gh));
            vmax = std::max(vmax, norm(p_.v[i]));
            umax = std::max(umax, norm(p_.uFluid[i]));
            rmax = std::max(rmax, p_.radius[i]);
        }
        const double H = n ? hi - lo + 2 * rmax : 0;
        v = 2 * vmax + std::sqrt(2 * g * H) + umax;
        if (!(v > 0)) v = 1e-3;
    }
    r.impactSpeed = v;
    r.rayleigh = r.contactDuration = r.thermalExplicit = r.thermalConduction = inf;
    r.dragRelaxation = inf;
    const int nm = mats_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        const Material& m = mats_[p_.material[i]];
        const double R = p_.radius[i], mass = p_.mass[i];
        r.rayleigh = std::min(r.rayleigh, rayleighTimeStep(R, m.rho, m.E, m.nu));
        const double Es = pairKernel_[p_.material[i] * (nm + 1)].k.Estar;
        r.contactDuration = std::min(r.contactDuration,
                                     hertzContactDuration(0.5 * mass, Es, 0.5 * R, v));
        for (std::size_t w = 0; w < planes_.size(); ++w)
        {
            const double Ew = planeKernel_[w * nm + p_.material[i]].k.Estar;
            r.contactDuration = std::min(r.contactDuration, hertzContactDuration(mass, Ew, R, v));
        }
        for (std::size_t w = 0; w < meshes_.size(); ++w)
        {
            const double Ew = meshKernel_[w * nm + p_.material[i]].k.Estar;
            r.contactDuration = std::min(r.contactDuration, hertzContactDuration(mass, Ew, R, v));
        }
        const double mc = 1 / p_.invHeatCapacity[i];
        if (set_.conduction && sumH_[i] > 0)
            r.thermalConduction = std::min(r.thermalConduction, mc / sumH_[i]);
        if (sumH_[i] + p_.hS[i] > 0)
            r.thermalExplicit = std::min(r.thermalExplicit, mc / (sumH_[i] + p_.hS[i]));
        if (p_.beta[i] > 0) r.dragRelaxation = std::min(r.dragRelaxation, mass / p_.beta[i]);
    }
    const double dtR = set_.rayleighFraction * r.rayleigh;
    const double dtC = r.contactDuration / set_.contactSteps;
    r.dtMechanical = std::min(dtR, dtC);
    r.dtThermal = tint_ == TemperatureIntegrator::explicitEuler ? r.thermalExplicit
                                                                : r.thermalConduction;
    const double dtLim = std::min(r.dtMechanical, r.dtThermal);
    if (dtLim == dtR) r.limiting = "Rayleigh time step x rayleighFraction";
    else if (dtLim == dtC) r.limiting = "Hertz contact time / contactSteps";
    else r.limiting = "thermal limit of the " + set_.temperatureIntegrator + " integrator";
    report_ = r;
    log(r.text());

    if (set_.dt > r.dtMechanical)
    {
        const std::string msg =
            (dtR <= dtC ? "dt <= " + str(set_.rayleighFraction) + " x Rayleigh time step "
                              + str(r.rayleigh) + " s = " + str(dtR) + " s"
                        : "dt <= Hertz contact time " + str(r.contactDuration) + " s at impact speed "
                              + str(v) + " m/s / contactSteps " + str(set_.contactSteps) + " = "
                              + str(dtC) + " s")
            + "; remedies: a smaller dt, a softer Young's modulus (contact time grows as "
              "E^-2/5, use a conductionCorrection for heat), a smaller maxImpactSpeed if the "
              "estimate " + str(v) + " m/s is pessimistic, or allowUnstableTimeStep";
        if (!set_.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(set_.dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(set_.dt) + " s exceeds " + msg + "\n");
    }
    if (set_.dt > r.dtThermal)
    {
        const std::string msg =
            "dt <= " + str(r.dtThermal) + " s, the stability limit m c_p/(sum H + h S) of the "
            + set_.temperatureIntegrator + " temperature integrator; remedies: "
              "temperatureIntegrator exponential (convection exact), a smaller dt, or "
              "allowUnstableTimeStep";
        if (!set_.allowUnstableTimeStep) throw InputError("DEM time step", "dt", str(set_.dt), msg);
        log("Warning (allowUnstableTimeStep): dt = " + str(set_.dt) + " s exceeds " + msg + "\n");
    }
}

void System::rebuildLists()
{
    nl_.rebuild(p_, set_.skin, anyRolling_);
    rebuildWallLists();
}

void System::rebuildWallLists()
{
    const std::size_t n = p_.nOwned;
    // Carry history over by (owner gid, wall, triangle).
    auto rebuild = [&](WallList& L, auto&& candidates)
    {
        WallList old;
        std::swap(old, L);
        std::unordered_map<std::int64_t, std::size_t> oldOf;
        for (std::size_t k = 0; k + 1 < old.start.size(); ++k)
            if (old.start[k + 1] > old.start[k]) oldOf.emplace(old.ownerGid[k], k);
        L.start.assign(n + 1, 0);
        L.ownerGid.assign(p_.gid.begin(), p_.gid.begin() + n);
        for (std::size_t i = 0; i < n; ++i)
        {
            std::uint32_t os = 0, oe = 0;
            if (!oldOf.empty())
            {
                auto it = oldOf.find(p_.gid[i]);
                if (it != oldOf.end()) { os = old.start[it->second]; oe = old.start[it->second + 1]; }
            }
            candidates(i, [&](std::uint32_t w, std::uint32_t t)
            {
                L.wall.push_back(w);
                L.tri.push_back(t);
                ContactState st;
                for (std::uint32_t o = os; o < oe; ++o)
                    if (old.wall[o] == w && old.tri[o] == t) { st = old.state[o]; break; }
                L.state.push_back(st);
            });
            L.start[i + 1] = std::uint32_t(L.wall.size());
        }
    };
    rebuild(planeList_, [&](std::size_t i, auto&& add)
    {
        for (std::size_t w = 0; w < planes_.size(); ++w)
            if (signedDistance(planes_[w], p_.x[i]) < p_.radius[i] + set_.skin) add(std::uint32_t(w), 0);
    });
    if (meshes_.empty())
    {
        triList_ = WallList();
        return;
    }
    // Brute force over triangles with a bounding-box reject: fine for walls of up to some
    // thousands of triangles, rebuilt with the neighbour list.
    std::vector<Vec3> bmin, bmax;
    std::vector<std::uint32_t> bm, bt;
    for (std::size_t m = 0; m < meshes_.size(); ++m)
    {
        const auto& W = meshes_[m];
        for (std::size_t t = 0; t < W.triangles.size(); ++t)
        {
            const Vec3& a = W.vertices[W.triangles[t][0]];
            const Vec3& b = W.vertices[W.triangles[t][1]];
            const Vec3& c = W.vertices[W.triangles[t][2]];
            bmin.push_back({std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::min({a.z, b.z, c.z})});
            bmax.push_back({std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y}), std::max({a.z, b.z, c.z})});
            bm.push_back(std::uint32_t(m));
            bt.push_back(std::uint32_t(t));
        }
    }
    rebuild(triList_, [&](std::size_t i, auto&& add)
    {
        const double cut = p_.radius[i] + set_.skin;
        const Vec3& x = p_.x[i];
        for (std::size_t q = 0; q < bm.size(); ++q)
        {
            if (x.x < bmin[q].x - cut || x.x > bmax[q].x + cut || x.y < bmin[q].y - cut
                || x.y > bmax[q].y + cut || x.z < bmin[q].z - cut || x.z > bmax[q].z + cut)
                continue;
            const auto& W = meshes_[bm[q]];
            const auto& T = W.triangles[bt[q]];
            const Vec3 cp = closestPointOnTriangle(x, W.vertices[T[0]], W.vertices[T[1]],
                                                   W.vertices[T[2]]);
            if (norm2(x - cp) < cut * cut) add(bm[q], bt[q]);
        }
    });
}

void System::computeForces(double dtHist, std::size_t from)
{
    const std::size_t n = p_.size();
    // Sum of conductances per particle, for the stability report only: kept at set-up.
    trackConductance_ = dtHist == 0;
    if (trackConductance_) sumH_.assign(n, 0.0);
    // f = fExt, torque = 0, Q = qExt; step() has done this for the owned ones (from = nOwned)
    for (std::size_t i = from; i < n; ++i)
    {
        p_.f[i] = p_.fExt[i];
        p_.torque[i] = Vec3{};
        p_.Q[i] = p_.qExt[i];
    }
    pairForces(dtHist);
    planeForces(dtHist);
    triangleForces(dtHist);
}

void System::checkRelease(double& vn0, double vn, double e, const char* kind, std::size_t i,
                          long other)
{
    // vn > 0: separating speed at release; vn0: approach speed at first touch.
    const double floor = 1e-3 * report_.impactSpeed;
    if (vn0 > 1e-299 && vn > floor)
    {
        const double ratio = vn / (e * vn0);
        if (ratio > 1 + set_.energyGainTolerance)
        {
            ++diag_.energyGainContacts;
            if (ratio > diag_.worstReboundRatio)
            {
                diag_.worstReboundRatio = ratio;
                const std::string who = std::string(kind) == "particle"
                    ? particleName(p_, std::size_t(other)) : "wall " + std::string(kind);
                diag_.lastWarning = particleName(p_, i) + " - " + who + " contact released at "
                    + str(vn) + " m/s after arriving at " + str(vn0) + " m/s (e = " + str(e)
                    + "): the contact created energy; the time step is too large for it";
            }
        }
    }
    vn0 = 0;
}

void System::pairForces(double dtHist)
{
    const bool uniform = mats_.size() == 1;
    const bool budget = set_.impactHeating || set_.frictionalHeating;
    // One instance per switch combination: the batched loop has no dead branches.
    auto run = [&](auto U, auto Ro)
    {
        constexpr bool u = decltype(U)::value, r = decltype(Ro)::value;
        if (dtHist == 0) pairBatch<u, r, false, false>(dtHist);
        else if (budget) pairBatch<u, r, true, true>(dtHist);
        else pairBatch<u, r, false, true>(dtHist);
    };
    using T = std::true_type;
    using F = std::false_type;
    // The list is processed in chunks small enough for the batch to stay in the L1/L2 cache.
    const std::size_t m = nl_.j.size();
    for (std::size_t e0 = 0; e0 < m; e0 += ContactBatch::chunk)
    {
        collectContacts(e0, std::min(m, e0 + ContactBatch::chunk));
        if (uniform) { if (anyRolling_) run(T(), T()); else run(T(), F()); }
        else { if (anyRolling_) run(F(), T()); else run(F(), F()); }
        scatterContacts(dtHist);
    }
}

// Phase 1: the touching pairs among list entries [e0, e1) into a compact batch; pairs that
// stopped touching are checked for energy gain and their history reset.
void System::collectContacts(std::size_t e0, std::size_t e1)
{
    if (batch_.e.empty()) batch_.resize(ContactBatch::chunk);
    const double* x = &p_.x.data()->x;
    const double* rad = p_.radius.data();
    const std::uint32_t* __restrict own = nl_.owner.data();
    const std::uint32_t* __restrict jl = nl_.j.data();
    std::uint8_t* __restrict touch = batch_.touch.data();
    // (a) touching flags, vectorised over entries
#pragma omp simd
    for (std::size_t e = e0; e < e1; ++e)
    {
        const std::size_t i = own[e], k = jl[e];
        const double dx = x[3 * i] - x[3 * k], dy = x[3 * i + 1] - x[3 * k + 1];
        const double dz = x[3 * i + 2] - x[3 * k + 2], R = rad[i] + rad[k];
        touch[e - e0] = dx * dx + dy * dy + dz * dz < R * R;
    }
    // (b) branch-free compaction (touching is a coin toss in a dense bed)
    std::uint32_t* __restrict bi = batch_.i.data();
    std::uint32_t* __restrict be = batch_.e.data();
    std::uint32_t* __restrict bk = batch_.k.data();
    std::uint32_t* __restrict rel = batch_.released.data();
    std::uint8_t* __restrict was = nl_.wasTouching.data();
    std::size_t nc = 0, nr = 0;
    for (std::size_t e = e0; e < e1; ++e)
    {
        const std::uint8_t t = touch[e - e0];
        bi[nc] = own[e];
        be[nc] = std::uint32_t(e);
        bk[nc] = jl[e];
        nc += t;
        rel[nr] = std::uint32_t(e);
        nr += was[e] & (t ^ 1);     // touched last time, not now
        was[e] = t;
    }
    batch_.n = nc;
    const int nm = mats_.size();
    if (nm > 1)
    {
        const int* mat = p_.material.data();
        for (std::size_t c = 0; c < nc; ++c)
            batch_.pairType[c] = std::uint32_t(mat[bi[c]] * nm + mat[bk[c]]);
    }
    // (c) contacts that ended this step (rare)
    for (std::size_t r = 0; r < nr; ++r)
    {
        const std::uint32_t e = rel[r], i = own[e], k = jl[e];
        const Vec3 d = p_.x[i] - p_.x[k];
        const Vec3 nn = (1 / norm(d)) * d;
        checkRelease(nl_.vn0[e], dot(p_.v[i] - p_.v[k], nn),
                     pairKernel_[p_.material[i] * nm + p_.material[k]].e, "particle", i, long(k));
        nl_.shear[e] = Vec3{};
        if (!nl_.roll.empty()) nl_.roll[e] = Vec3{};
    }
}

// Phase 2: the contact law on the batch, written so the compiler can vectorise it (SIMD over
// contacts); results go to per-contact arrays, the history is updated in place.
template<bool Uniform, bool Rolling, bool Budget, bool Advance>
void System::pairBatch(double dt)
{
    const std::size_t nc = batch_.n;
    // Vec3 arrays seen as flat doubles (3 per particle): gathers the vectoriser understands
    const double* x = &p_.x.data()->x;
    const double* v = &p_.v.data()->x;
    const double* w = &p_.omega.data()->x;
    const double* rad = p_.radius.data();
    const double* mass = p_.mass.data();
    const double* T = p_.T.data();
    double* shear = &nl_.shear.data()->x;
    double* vn0 = nl_.vn0.data();
    double* roll = Rolling ? &nl_.roll.data()->x : nullptr;
    const std::uint32_t* bi = batch_.i.data();
    const std::uint32_t* be = batch_.e.data();
    const std::uint32_t* bk = batch_.k.data();
    const std::uint32_t* bp = batch_.pairType.data();
    double* fx = batch_.fx.data(); double* fy = batch_.fy.data(); double* fz = batch_.fz.data();
    double* tx = batch_.tx.data(); double* ty = batch_.ty.data(); double* tz = batch_.tz.data();
    double* mx = batch_.mx.data(); double* my = batch_.my.data(); double* mz = batch_.mz.data();
    double* qc = batch_.q.data();
    double* hc = batch_.h.data();
    double* pd = batch_.damp.data();
    double* ps = batch_.slip.data();
    // per-pair coefficients as flat arrays (field-wise gathers vectorise, struct refs do not)
    const double* tE = pairTable_.Estar.data();
    const double* tG = pairTable_.Gstar.data();
    const double* tD = pairTable_.damp.data();
    const double* tT = pairTable_.tanRatio.data();
    const double* tM = pairTable_.mu.data();
    const double* tMr = pairTable_.muRoll.data();
    const double* tRd = pairTable_.rollDamping.data();
    const double* tC = pairTable_.cond.data();
    const KernelCoefficients& k0 = pairKernel_[0].k;
    const double E0 = k0.Estar, G0 = k0.Gstar, d0 = k0.damp, t0 = k0.tanRatio, mu0 = k0.mu;
    const double mr0 = k0.muRoll, rd0 = k0.rollDamping, c0 = pairKernel_[0].cond;
    const bool conduct = set_.conduction;

#pragma omp simd
    for (std::size_t c = 0; c < nc; ++c)
    {
        // component-wise loads and stores: aggregate copies would stop the vectoriser
        const std::uint32_t i = bi[c], e = be[c], k = bk[c];   // no gather of gathered indices
        const std::uint32_t q = Uniform ? 0 : bp[c];          // pair type, from the compaction
        const KernelCoefficients kc{Uniform ? E0 : tE[q], Uniform ? G0 : tG[q],
                                    Uniform ? d0 : tD[q], Uniform ? t0 : tT[q],
                                    Uniform ? mu0 : tM[q], Uniform ? mr0 : tMr[q],
                                    Uniform ? rd0 : tRd[q]};
        const double cond = Uniform ? c0 : tC[q];
        const Vec3 d{x[3 * i + 0] - x[3 * k + 0], x[3 * i + 1] - x[3 * k + 1], x[3 * i + 2] - x[3 * k + 2]};
        const double ri = rad[i], rk = rad[k], R = ri + rk;
        const double dist = std::sqrt(norm2(d));
        ContactGeometry g;
        g.n = (1 / dist) * d;
        g.delta = R - dist;
        g.Rstar = ri * rk / R;
        const double mi = mass[i], mk = mass[k];
        g.mstar = mi * mk / (mi + mk);
        const Vec3 wi{w[3 * i + 0], w[3 * i + 1], w[3 * i + 2]}, wk{w[3 * k + 0], w[3 * k + 1], w[3 * k + 2]};
        const Vec3 vr{v[3 * i + 0] - v[3 * k + 0], v[3 * i + 1] - v[3 * k + 1], v[3 * i + 2] - v[3 * k + 2]};
        g.vc = vr - cross(ri * wi + rk * wk, g.n);
        Vec3 rl;
        if (Rolling)
        {
            g.omegaRel = wi - wk;
            const double Ii = 1.4 * mi * ri * ri, Ik = 1.4 * mk * rk * rk;
            g.Iroll = Ii * Ik / (Ii + Ik);
            rl = Vec3{roll[3 * e + 0], roll[3 * e + 1], roll[3 * e + 2]};
        }
        Vec3 sh{shear[3 * e + 0], shear[3 * e + 1], shear[3 * e + 2]};
        double v0 = vn0[e];
        const ContactResult r = hertzMindlinT<Rolling, Budget, Advance>(g, kc, sh, rl, v0, dt);
        shear[3 * e + 0] = sh.x; shear[3 * e + 1] = sh.y; shear[3 * e + 2] = sh.z;
        vn0[e] = v0;
        if (Rolling)
        {
            roll[3 * e + 0] = rl.x; roll[3 * e + 1] = rl.y; roll[3 * e + 2] = rl.z;
            mx[c] = r.mroll.x; my[c] = r.mroll.y; mz[c] = r.mroll.z;
        }
        fx[c] = r.force.x; fy[c] = r.force.y; fz[c] = r.force.z;
        const Vec3 tt = cross(g.n, r.ft);
        tx[c] = tt.x; ty[c] = tt.y; tz[c] = tt.z;
        const double H = conduct ? cond * r.a : 0.0;
        hc[c] = H;
        qc[c] = H * (T[k] - T[i]);
        pd[c] = r.dampPower;
        ps[c] = r.slipPower;
    }
}

// Phase 3: add the batch results to both particles of each contact.
void System::scatterContacts(double dtHist)
{
    const std::size_t nc = batch_.n;
    const double* __restrict rad = p_.radius.data();
    Vec3* __restrict f = p_.f.data();
    Vec3* __restrict tq = p_.torque.data();
    double* __restrict Q = p_.Q.data();
    double* __restrict sumH = trackConductance_ ? sumH_.data() : nullptr;
    const std::uint32_t* __restrict bi = batch_.i.data();
    const std::uint32_t* __restrict bk = batch_.k.data();
    const double* __restrict fx = batch_.fx.data();
    const double* __restrict fy = batch_.fy.data();
    const double* __restrict fz = batch_.fz.data();
    const double* __restrict tx = batch_.tx.data();
    const double* __restrict ty = batch_.ty.data();
    const double* __restrict tz = batch_.tz.data();
    const double* __restrict qc = batch_.q.data();
    const double* __restrict hc = batch_.h.data();
    const double* __restrict pd = batch_.damp.data();
    const double* __restrict ps = batch_.slip.data();
    const bool heatImpact = set_.impactHeating, heatFriction = set_.frictionalHeating;
    double damp = 0, slip = 0, conducted = 0;
    const std::uint32_t nOwned = std::uint32_t(p_.nOwned);
    for (std::size_t c = 0; c < nc; ++c)
    {
        const std::uint32_t i = bi[c], k = bk[c];
        const Vec3 F{fx[c], fy[c], fz[c]};
        const Vec3 tt{tx[c], ty[c], tz[c]};
        f[i] += F;
        f[k] -= F;
        tq[i] -= rad[i] * tt;
        tq[k] -= rad[k] * tt;
        Q[i] += qc[c];
        Q[k] -= qc[c];
        damp += pd[c];
        slip += ps[c];
        // heat through the contact, for the mechanism budget; a pair with a ghost is
        // computed on both ranks, so each counts half of it
        conducted += (i < nOwned && k < nOwned ? 1.0 : 0.5) * std::abs(qc[c]);
    }
    if (anyRolling_)
    {
        for (std::size_t c = 0; c < nc; ++c)
        {
            const Vec3 M{batch_.mx[c], batch_.my[c], batch_.mz[c]};
            tq[bi[c]] += M;
            tq[bk[c]] -= M;
        }
    }
    if (sumH)
    {
        for (std::size_t c = 0; c < nc; ++c)
        {
            sumH[bi[c]] += hc[c];
            sumH[bk[c]] += hc[c];
        }
    }
    if (heatImpact || heatFriction)
    {
        for (std::size_t c = 0; c < nc; ++c)
        {
            const double heat = (heatImpact ? pd[c] : 0.0) + (heatFriction ? ps[c] : 0.0);
            Q[bi[c]] += 0.5 * heat;        // shared equally by the two bodies
            Q[bk[c]] += 0.5 * heat;
        }
    }
    if (dtHist > 0)
    {
        conducted_ += conducted * dtHist;
        dissipated_ += (damp + slip) * dtHist;
        if (heatImpact) impactHeat_ += damp * dtHist;
        if (heatFriction) frictionHeat_ += slip * dtHist;
    }
}

void System::planeForces(double dtHist)
{
    const std::size_t n = planeList_.start.empty() ? 0 : p_.nOwned;
    const int nm = mats_.size();
    const KernelOptions opt{dtHist, anyRolling_, set_.impactHeating || set_.frictionalHeating};
    for (std::size_t i = 0; i < n; ++i)
    {
        const double ri = p_.radius[i];
        for (std::uint32_t e = planeList_.start[i]; e < planeList_.start[i + 1]; ++e)
        {
            const std::uint32_t wl = planeList_.wall[e];
            const PlaneWall& W = planes_[wl];
            const double dist = signedDistance(W, p_.x[i]);
            ContactState& s = planeList_.state[e];
            const PairKernel& K = planeKernel_[wl * nm + p_.material[i]];
            if (dist >= ri)
            {
                if (s.vn0 != 0)
                {
                    checkRelease(s.vn0, dot(p_.v[i], W.normal), K.e, W.name.c_str(), i, -1);
                    s = ContactState();
                }
                continue;
            }
            wallContact(i, W.normal, ri - dist, K, s, opt, W.thermal, dtHist);
        }
    }
}

void System::wallContact(std::size_t i, const Vec3& n, double delta, const PairKernel& K,
                         ContactState& s, const KernelOptions& opt, const WallThermal& th,
                         double dtHist)
{
    const double ri = p_.radius[i], mi = p_.mass[i];
    ContactGeometry g;
    g.n = n;
    g.delta = delta;
    g.Rstar = ri;
    g.mstar = mi;
    g.vc = p_.v[i] - cross(ri * p_.omega[i], n);
    g.omegaRel = p_.omega[i];
    g.Iroll = 1.4 * mi * ri * ri;
    const ContactResult c = hertzMindlin(g, K.k, s.shear, s.roll, s.vn0, opt);
    p_.f[i] += c.force;
    p_.torque[i] += c.mroll - ri * cross(n, c.ft);
    if (set_.conduction && !th.adiabatic)
    {
        const double H = K.cond * c.a;
        const double q = H * (th.T - p_.T[i]);
        p_.Q[i] += q;
        if (trackConductance_) sumH_[i] += H;
        if (dtHist > 0) wallHeat_ += q * dtHist;
    }
    if (dtHist > 0)
    {
        dissipated_ += (c.dampPower + c.slipPower) * dtHist;
        double heat = 0;
        if (set_.impactHeating) { heat += c.dampPower; impactHeat_ += c.dampPower * dtHist; }
        if (set_.frictionalHeating) { heat += c.slipPower; frictionHeat_ += c.slipPower * dtHist; }
        p_.Q[i] += 0.5 * heat;                 // the wall keeps the other half
        wallHeat_ -= 0.5 * heat * dtHist;      // ... counted as heat the particles gave the wall
    }
}

void System::triangleForces(double dtHist)
{
    if (triList_.start.empty()) return;
    const std::size_t n = p_.nOwned;
    const int nm = mats_.size();
    const KernelOptions opt{dtHist, anyRolling_, set_.impactHeating || set_.frictionalHeating};
    struct Touch { double dist; Vec3 cp; std::uint32_t e; };
    std::vector<Touch> touch;
    std::vector<std::pair<Vec3, Vec3>> accepted;    // (contact point, normal)
    for (std::size_t i = 0; i < n; ++i)
    {
        const double ri = p_.radius[i];
        const Vec3 x = p_.x[i];
        touch.clear();
        for (std::uint32_t e = triList_.start[i]; e < triList_.start[i + 1]; ++e)
        {
            const auto& W = meshes_[triList_.wall[e]];
            const auto& T = W.triangles[triList_.tri[e]];
            const Vec3 cp = closestPointOnTriangle(x, W.vertices[T[0]], W.vertices[T[1]],
                                                   W.vertices[T[2]]);
            const double d2 = norm2(x - cp);
            if (d2 >= ri * ri || d2 == 0)
            {
                ContactState& s = triList_.state[e];
                if (s.vn0 != 0)
                {
                    const Vec3 nn = d2 > 0 ? (1 / std::sqrt(d2)) * (x - cp) : Vec3{};
                    checkRelease(s.vn0, dot(p_.v[i], nn),
                                 meshKernel_[triList_.wall[e] * nm + p_.material[i]].e,
                                 W.name.c_str(), i, -1);
                    s = ContactState();
                }
                continue;
            }
            touch.push_back({std::sqrt(d2), cp, e});
        }
        if (touch.empty()) continue;
        // Nearest first; a point that is not in front of an accepted contact plane is the same
        // contact seen from a neighbouring triangle (shared edge or vertex, flat or convex) and
        // is skipped; concave corners give two contacts, as they should.
        std::sort(touch.begin(), touch.end(),
                  [](const Touch& a, const Touch& b) { return a.dist < b.dist; });
        accepted.clear();
        for (const Touch& t : touch)
        {
            const Vec3 nrm = (1 / t.dist) * (x - t.cp);
            bool shadowed = false;
            for (const auto& a : accepted) shadowed |= dot(t.cp - a.first, a.second) <= 1e-9 * ri;
            ContactState& s = triList_.state[t.e];
            if (shadowed)
            {
                s = ContactState();
                continue;
            }
            accepted.push_back({t.cp, nrm});
            const auto& W = meshes_[triList_.wall[t.e]];
            wallContact(i, nrm, ri - t.dist, meshKernel_[triList_.wall[t.e] * nm + p_.material[i]],
                        s, opt, W.thermal, dtHist);
        }
    }
}

// Half kick of particle i: v += h (f/m + g), drag exactly; omega += h torque/I.
inline void System::kickOne(std::size_t i, double h)
{
    const Vec3 g = set_.gravity;
    const double im = p_.invMass[i];
    const Vec3 a = im * p_.f[i] + g;
    const double b = p_.beta[i];
    if (b == 0)
    {
        p_.v[i] += h * a;
    }
    else
    {
        // dv/dt = a + k (u_f - v), k = beta/m, integrated exactly over h with a frozen.
        const double k = b * im;
        const Vec3 dv = (h * relaxWeight(k * h)) * (a + k * (p_.uFluid[i] - p_.v[i]));
        p_.v[i] += dv;
        p_.fluidImpulse[i] += p_.mass[i] * dv - h * (p_.f[i] + p_.mass[i] * g);
    }
    p_.omega[i] += (h * p_.invInertia[i]) * p_.torque[i];
}

// Temperature of particle i over dt with the heat rate Q of this step.
inline void System::heatOne(std::size_t i, double dt)
{
    if (tint_ == TemperatureIntegrator::explicitEuler)
    {
        // seed eq. 14: T += dt/(m c) (sum H (T_j - T_i) + hS (T_f - T_i) + other heat rates)
        const double qc = p_.hS[i] * (p_.TFluid[i] - p_.T[i]);
        p_.T[i] += dt * p_.invHeatCapacity[i] * (p_.Q[i] + qc);
        p_.fluidHeat[i] += dt * qc;
    }
    else
    {
        // m c dT/dt = Q + hS (T_f - T): exact for the linear convective relaxation, Q frozen.
        const double ic = p_.invHeatCapacity[i];
        const double gr = p_.hS[i] * ic;
        const double dT = dt * relaxWeight(gr * dt) * (p_.Q[i] * ic + gr * (p_.TFluid[i] - p_.T[i]));
        p_.T[i] += dT;
        p_.fluidHeat[i] += dT / ic - dt * p_.Q[i];
    }
}

void System::step()
{
    if (!initialised_) initialise();
    const double dt = set_.dt, h = 0.5 * dt;
    const std::size_t n = p_.nOwned;
    // First half kick and drift in one pass, with the skin check of the owned particles.
    const Vec3* xb = nl_.buildPositions(p_);
    const double lim = 0.25 * set_.skin * set_.skin;        // (skin/2)^2
    bool moved = xb == nullptr;
    for (std::size_t i = 0; i < n; ++i)
    {
        kickOne(i, h);
        p_.x[i] += dt * p_.v[i];
        if (xb) moved |= norm2(p_.x[i] - xb[i]) > lim;
        // the old forces are used up: start this step's sums
        p_.f[i] = p_.fExt[i];
        p_.torque[i] = Vec3{};
        p_.Q[i] = p_.qExt[i];
    }
    if (set_.afterDrift) set_.afterDrift();
    if (moved || nl_.needsRebuild(p_, n)) rebuildLists();   // ghosts checked here
    computeForces(dt, n);
    // Second half kick and the temperatures in one pass.
    for (std::size_t i = 0; i < n; ++i)
    {
        kickOne(i, h);
        heatOne(i, dt);
    }
    time_ += dt;
    ++steps_;
}

void System::run(long n)
{
    for (long k = 0; k < n; ++k) step();
}

void System::resetExchange()
{
    std::fill(p_.fluidImpulse.begin(), p_.fluidImpulse.end(), Vec3{});
    std::fill(p_.fluidHeat.begin(), p_.fluidHeat.end(), 0.0);
}

EnergyBudget System::energy() const
{
    EnergyBudget E;
    const std::size_t n = p_.nOwned;
    const int nm = mats_.size();
    for (std::size_t i = 0; i < n; ++i)
    {
        E.kinetic += 0.5 * p_.mass[i] * norm2(p_.v[i]);
        E.rotational += 0.5 / p_.invInertia[i] * norm2(p_.omega[i]);
        E.gravity -= p_.mass[i] * dot(set_.gravity, p_.x[i]);
        E.heat += p_.T[i] / p_.invHeatCapacity[i];
    }
    for (std::size_t i = 0; i < p_.size() && !nl_.start.empty(); ++i)
    {
        for (std::uint32_t e = nl_.start[i]; e < nl_.start[i + 1]; ++e)
        {
            const std::size_t k = nl_.j[e];
            const double R = p_.radius[i] + p_.radius[k];
            const double delta = R - norm(p_.x[i] - p_.x[k]);
            E.elastic += contactElasticEnergy(pairKernel_[p_.material[i] * nm + p_.material[k]].k,
                                              p_.radius[i] * p_.radius[k] / R, delta, nl_.shear[e]);
        }
    }
    for (std::size_t i = 0; i + 1 < planeList_.start.size(); ++i)
    {
        for (std::uint32_t e = planeList_.start[i]; e < planeList_.start[i + 1]; ++e)
        {
            const std::uint32_t w = planeList_.wall[e];
            const double delta = p_.radius[i] - signedDistance(planes_[w], p_.x[i]);
            E.elastic += contactElasticEnergy(planeKernel_[w * nm + p_.material[i]].k,
                                              p_.radius[i], delta, planeList_.state[e].shear);
        }
    }
    E.dissipated = dissipated_;
    E.frictionHeat = frictionHeat_;
    E.impactHeat = impactHeat_;
    E.wallHeat = wallHeat_;
    E.conducted = conducted_;
    return E;
}

namespace {
// Spread the low 21 bits of v so that two zero bits separate each (Morton / Z-order code).
std::uint64_t spreadBits(std::uint64_t v)
{
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffULL;
    v = (v | v << 16) & 0x1f0000ff0000ffULL;
    v = (v | v << 8) & 0x100f00f00f00f00fULL;
    v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
    v = (v | v << 2) & 0x1249249249249249ULL;
    return v;
}
}

void System::sortSpatially()
{
    // Morton order of the cells of a grid one particle diameter wide: particles close in
    // space are close in memory in all three directions, so a contact's two particles (and
    // the next contacts') share cache lines.
    const std::size_t n = p_.size();
    if (n == 0) return;
    Vec3 lo{1e300, 1e300, 1e300};
    double rmax = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        lo = {std::min(lo.x, p_.x[i].x), std::min(lo.y, p_.x[i].y), std::min(lo.z, p_.x[i].z)};
        rmax = std::max(rmax, p_.radius[i]);
    }
    const double h = std::max(2 * rmax, 1e-300);
    std::vector<std::pair<std::uint64_t, std::size_t>> key(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        auto q = [&](double a, double l) { return std::uint64_t(std::max(0.0, (a - l) / h)); };
        const std::uint64_t m = spreadBits(q(p_.x[i].x, lo.x)) | spreadBits(q(p_.x[i].y, lo.y)) << 1
                              | spreadBits(q(p_.x[i].z, lo.z)) << 2;
        // owned before ghosts, then Morton code, then gid for a deterministic order
        key[i] = {(std::uint64_t(i >= p_.nOwned) << 63) | m, i};
    }
    std::sort(key.begin(), key.end(), [&](const auto& a, const auto& b)
    {
        return a.first != b.first ? a.first < b.first : p_.gid[a.second] < p_.gid[b.second];
    });
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
    p_.permute(order);
    if (sumH_.size() == n)
    {
        std::vector<double> s(n);
        for (std::size_t k = 0; k < n; ++k) s[k] = sumH_[order[k]];
        sumH_.swap(s);
    }
    rebuildLists();     // history follows by gid
}

ParticleRecord System::extractParticle(std::size_t i)
{
    ParticleRecord r;
    const Particles& p = p_;
    r.init.gid = p.gid[i];
    r.init.x = p.x[i];
    r.init.v = p.v[i];
    r.init.omega = p.omega[i];
    r.init.radius = p.radius[i];
    r.init.T = p.T[i];
    r.init.material = p.material[i];
    r.f = p.f[i];
    r.torque = p.torque[i];
    r.Q = p.Q[i];
    r.fExt = p.fExt[i];
    r.uFluid = p.uFluid[i];
    r.fluidImpulse = p.fluidImpulse[i];
    r.qExt = p.qExt[i];
    r.beta = p.beta[i];
    r.hS = p.hS[i];
    r.TFluid = p.TFluid[i];
    r.fluidHeat = p.fluidHeat[i];
    if (!nl_.start.empty())
    {
        r.ownPairs = nl_.history(i);
        for (std::size_t e = 0; e < nl_.j.size(); ++e)
        {
            if (nl_.j[e] != i || nl_.vn0[e] == 0) continue;
            ContactState s;
            s.shear = nl_.shear[e];
            s.vn0 = nl_.vn0[e];
            if (!nl_.roll.empty()) s.roll = nl_.roll[e];
            r.heldByPartners.push_back({p.gid[nl_.owner[e]], s});
        }
    }
    auto walls = [&](const WallList& L, bool mesh)
    {
        if (i + 1 >= L.start.size()) return;
        for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            if (L.state[e].vn0 != 0) r.walls.push_back({mesh, L.wall[e], L.tri[e], L.state[e]});
    };
    walls(planeList_, false);
    walls(triList_, true);
    p_.remove(i);
    if (initialised_) rebuildLists();
    return r;
}

std::size_t System::insertParticle(const ParticleRecord& r, bool ghost)
{
    addParticle(r.init, ghost);
    const std::size_t i = std::size_t(indexOf(r.init.gid));
    Particles& p = p_;
    p.f[i] = r.f;
    p.torque[i] = r.torque;
    p.Q[i] = r.Q;
    p.fExt[i] = r.fExt;
    p.uFluid[i] = r.uFluid;
    p.fluidImpulse[i] = r.fluidImpulse;
    p.qExt[i] = r.qExt;
    p.beta[i] = r.beta;
    p.hS[i] = r.hS;
    p.TFluid[i] = r.TFluid;
    p.fluidHeat[i] = r.fluidHeat;
    if (!initialised_) return i;
    nl_.restore(i, r.ownPairs, p_);
    for (const auto& h : r.heldByPartners)
    {
        const long k = indexOf(h.partnerGid);
        if (k < 0) continue;
        nl_.restore(std::size_t(k), {{r.init.gid, h.state}}, p_);
    }
    auto walls = [&](WallList& L, bool mesh)
    {
        if (i + 1 >= L.start.size()) return;
        for (std::uint32_t e = L.start[i]; e < L.start[i + 1]; ++e)
            for (const auto& w : r.walls)
                if (w.mesh == mesh && w.wall == L.wall[e] && w.tri == L.tri[e]) L.state[e] = w.state;
    };
    walls(planeList_, false);
    walls(triList_, true);
    return i;
}

long System::indexOf(std::int64_t gid) const
{
    for (std::size_t i = 0; i < p_.size(); ++i) if (p_.gid[i] == gid) return long(i);
    return -1;
}

} // namespace thermalDEM
