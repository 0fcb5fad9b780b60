#include "thermalDEM/dem/pairContacts.hpp"

#include "thermalDEM/dem/contact.hpp"
#include "thermalDEM/dem/conduction.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

#if defined(__AVX512F__) && defined(__AVX512VL__) && defined(__AVX512BW__)
#include <immintrin.h>
#define THERMALDEM_AVX512_COMPACTION 1   // collect() compresses eight entries at a time
#endif

namespace thermalDEM {

void PairContacts::Batch::resize(std::size_t m)
{
    for (auto* a : {&i, &e, &k, &released, &pairType}) a->resize(m);
    touch.resize(m);
    for (auto* a : {&fx, &fy, &fz, &tx, &ty, &tz, &mx, &my, &mz, &q, &h, &damp, &slip})
        a->resize(m);
}

void PairContacts::compute(Particles& p, NeighbourList& nl, const PairTable& table,
                           const ContactPass& pass, ReleaseCheck& release, EnergyLedger& ledger)
{
    const bool uniform = table.materials() == 1;
    // One instance per switch combination: the batched loop has no dead branches.
    auto run = [&](auto U, auto Ro)
    {
        constexpr bool u = decltype(U)::value, r = decltype(Ro)::value;
        if (!pass.advance()) kernel<u, r, false, false>(p, nl, table, pass);
        else if (pass.heating()) kernel<u, r, true, true>(p, nl, table, pass);
        else kernel<u, r, false, true>(p, nl, table, pass);
    };
    using T = std::true_type;
    using F = std::false_type;
    // The list is processed in chunks small enough for the batch to stay in the L1/L2 cache.
    const std::size_t m = nl.j.size();
    for (std::size_t e0 = 0; e0 < m; e0 += Batch::chunk)
    {
        collect(p, nl, table, release, e0, std::min(m, e0 + Batch::chunk));
        if (uniform) { if (pass.rolling) run(T(), T()); else run(T(), F()); }
        else { if (pass.rolling) run(F(), T()); else run(F(), F()); }
        scatter(p, pass, ledger);
    }
}

// Phase 1: the touching pairs among list entries [e0, e1) into a compact batch; pairs that
// stopped touching are checked for energy gain and their history reset.
void PairContacts::collect(Particles& p, NeighbourList& nl, const PairTable& table,
                           ReleaseCheck& release, std::size_t e0, std::size_t e1)
{
    if (batch_.e.empty()) batch_.resize(Batch::chunk);
    const double* x = &p.x.data()->x;
    const double* rad = p.radius.data();
    const std::uint32_t* __restrict own = nl.owner.data();
    const std::uint32_t* __restrict jl = nl.j.data();
    std::uint32_t* __restrict bi = batch_.i.data();
    std::uint32_t* __restrict be = batch_.e.data();
    std::uint32_t* __restrict bk = batch_.k.data();
    std::uint32_t* __restrict rel = batch_.released.data();
    std::uint8_t* __restrict was = nl.wasTouching.data();
    std::size_t nc = 0, nr = 0, e = e0;
#ifdef THERMALDEM_AVX512_COMPACTION
    // (a, b) eight entries at a time: the touching test, then the touching entries and the
    // ended contacts compressed in registers and stored whole; the lanes past the count are
    // overwritten by the next store and stay within the chunk (nc, nr <= e - e0 before each
    // store). The gathers index with 3 i in 32 bits: below 715 million particles per rank.
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m512d zero = _mm512_setzero_pd();
    auto gather = [zero](__m256i index, const double* base)
    { return _mm512_mask_i32gather_pd(zero, __mmask8(0xff), index, base, 8); };
    for (; e + 8 <= e1; e += 8)
    {
        const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(own + e));
        const __m256i vk = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(jl + e));
        const __m256i i3 = _mm256_add_epi32(vi, _mm256_add_epi32(vi, vi));
        const __m256i k3 = _mm256_add_epi32(vk, _mm256_add_epi32(vk, vk));
        const __m512d dx = _mm512_sub_pd(gather(i3, x), gather(k3, x));
        const __m512d dy = _mm512_sub_pd(gather(i3, x + 1), gather(k3, x + 1));
        const __m512d dz = _mm512_sub_pd(gather(i3, x + 2), gather(k3, x + 2));
        const __m512d R = _mm512_add_pd(gather(vi, rad), gather(vk, rad));
        const __m512d d2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
        const __mmask8 t = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(R, R), _CMP_LT_OQ);
        const __m256i ve = _mm256_add_epi32(_mm256_set1_epi32(int(e)), lane);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(bi + nc), _mm256_maskz_compress_epi32(t, vi));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(be + nc), _mm256_maskz_compress_epi32(t, ve));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(bk + nc), _mm256_maskz_compress_epi32(t, vk));
        nc += std::size_t(__builtin_popcount(unsigned(t)));
        const __m128i w = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(was + e));
        const __mmask8 ended = __mmask8(_mm_test_epi8_mask(w, w)) & __mmask8(~t);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(rel + nr),
                            _mm256_maskz_compress_epi32(ended, ve));
        nr += std::size_t(__builtin_popcount(unsigned(ended)));
        _mm_storel_epi64(reinterpret_cast<__m128i*>(was + e), _mm_maskz_set1_epi8(t, 1));
    }
#endif
    // (a) touching flags of the rest, vectorised over entries
    std::uint8_t* __restrict touch = batch_.touch.data();
    const std::size_t eA = e;
#pragma omp simd
    for (std::size_t f = eA; f < e1; ++f)
    {
        const std::size_t i = own[f], k = jl[f];
        const double dx = x[3 * i] - x[3 * k], dy = x[3 * i + 1] - x[3 * k + 1];
        const double dz = x[3 * i + 2] - x[3 * k + 2], R = rad[i] + rad[k];
        touch[f - eA] = dx * dx + dy * dy + dz * dz < R * R;
    }
    // (b) branch-free compaction (touching is a coin toss in a dense bed)
    for (; e < e1; ++e)
    {
        const std::uint8_t t = touch[e - eA];
        bi[nc] = own[e];
        be[nc] = std::uint32_t(e);
        bk[nc] = jl[e];
        nc += t;
        rel[nr] = std::uint32_t(e);
        nr += was[e] & (t ^ 1);     // touched last time, not now
        was[e] = t;
    }
    batch_.n = nc;
    const int nm = table.materials();
    if (nm > 1)
    {
        const int* mat = p.material.data();
        for (std::size_t c = 0; c < nc; ++c)
            batch_.pairType[c] = std::uint32_t(mat[bi[c]] * nm + mat[bk[c]]);
    }
    // (c) contacts that ended this step (rare)
    for (std::size_t r = 0; r < nr; ++r)
    {
        const std::uint32_t e = rel[r], i = own[e], k = jl[e];
        const Vec3 d = p.x[i] - p.x[k];
        const Vec3 nn = (1 / norm(d)) * d;
        release.release(nl.vn0[e], dot(p.v[i] - p.v[k], nn),
                        table.pair(p.material[i], p.material[k]).e, "particle", i, long(k), p);
        nl.shear[e] = Vec3{};
        if (!nl.roll.empty()) nl.roll[e] = Vec3{};
    }
}

// Phase 2: the contact law on the batch, written so the compiler can vectorise it (SIMD over
// contacts); results go to per-contact arrays, the history is updated in place.
template<bool Uniform, bool Rolling, bool Budget, bool Advance>
void PairContacts::kernel(Particles& p, NeighbourList& nl, const PairTable& table,
                          const ContactPass& pass)
{
    const std::size_t nc = batch_.n;
    const double dt = pass.dt;
    // Vec3 arrays seen as flat doubles (3 per particle): gathers the vectoriser understands
    const double* x = &p.x.data()->x;
    const double* v = &p.v.data()->x;
    const double* w = &p.omega.data()->x;
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    const double* T = p.T.data();
    double* shear = &nl.shear.data()->x;
    double* vn0 = nl.vn0.data();
    double* roll = Rolling ? &nl.roll.data()->x : nullptr;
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
    const PairTable::Fields& pf = table.fields();
    const double* Estar = pf.Estar.data();
    const double* Gstar = pf.Gstar.data();
    const double* dampRatio = pf.dampRatio.data();
    const double* tanRatio = pf.tanRatio.data();
    const double* mu = pf.mu.data();
    const double* muRoll = pf.muRoll.data();
    const double* rollDamping = pf.rollDamping.data();
    const double* lambda = pf.lambda.data();
    // the one pair type when Uniform, copied: the loop's stores cannot alias these
    const KernelCoefficients k0 = table.pair(0u).k;
    const double lambda0 = table.pair(0u).lambda;
    const bool conduct = pass.conduction;

#pragma omp simd
    for (std::size_t c = 0; c < nc; ++c)
    {
        // component-wise loads and stores: aggregate copies would stop the vectoriser
        const std::uint32_t i = bi[c], e = be[c], k = bk[c];   // no gather of gathered indices
        const std::uint32_t q = Uniform ? 0 : bp[c];          // pair type, from the compaction
        const KernelCoefficients kc{Uniform ? k0.Estar : Estar[q], Uniform ? k0.Gstar : Gstar[q],
                                    Uniform ? k0.dampRatio : dampRatio[q],
                                    Uniform ? k0.tanRatio : tanRatio[q], Uniform ? k0.mu : mu[q],
                                    Uniform ? k0.muRoll : muRoll[q],
                                    Uniform ? k0.rollDamping : rollDamping[q]};
        const double lambdaPair = Uniform ? lambda0 : lambda[q];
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
        const double H = conduct ? contactConductance(lambdaPair, r.a) : 0.0;
        hc[c] = H;
        qc[c] = H * (T[k] - T[i]);
        pd[c] = r.dampPower;
        ps[c] = r.slipPower;
    }
}

// Phase 3: add the batch results to both particles of each contact.
void PairContacts::scatter(Particles& p, const ContactPass& pass, EnergyLedger& ledger)
{
    const std::size_t nc = batch_.n;
    const double* __restrict rad = p.radius.data();
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict tq = p.torque.data();
    double* __restrict Q = p.Q.data();
    double* __restrict sumH = pass.sumH ? pass.sumH->data() : nullptr;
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
    const bool heatImpact = pass.impactHeating, heatFriction = pass.frictionalHeating;
    double damp = 0, slip = 0, conducted = 0;
    const std::uint32_t nOwned = std::uint32_t(p.nOwned);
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
    if (pass.rolling)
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
    if (pass.advance())
    {
        const double dt = pass.dt;
        ledger.conducted += conducted * dt;
        ledger.dissipated += (damp + slip) * dt;
        if (heatImpact) ledger.impactHeat += damp * dt;
        if (heatFriction) ledger.frictionHeat += slip * dt;
    }
}

double PairContacts::elasticEnergy(const Particles& p, const NeighbourList& nl,
                                   const PairTable& table)
{
    double E = 0;
    for (std::size_t i = 0; i < p.size() && !nl.start.empty(); ++i)
    {
        for (std::uint32_t e = nl.start[i]; e < nl.start[i + 1]; ++e)
        {
            const std::size_t k = nl.j[e];
            const double R = p.radius[i] + p.radius[k];
            const double delta = R - norm(p.x[i] - p.x[k]);
            E += contactElasticEnergy(table.pair(p.material[i], p.material[k]).k,
                                      p.radius[i] * p.radius[k] / R, delta, nl.shear[e]);
        }
    }
    return E;
}

} // namespace thermalDEM
