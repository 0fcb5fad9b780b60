// The Hertz-Mindlin contact kernel shared by particle-particle and particle-wall contacts.
//
// Normal:     F_n = max(0, 4/3 E* sqrt(R*) delta^1.5 - gamma_n v_n)                 (Hertz, Tsuji)
//             gamma_n = 2 sqrt(5/6) |beta| sqrt(S_n m*), S_n = 2 E* a, a = sqrt(R* delta),
//             |beta| calibrated for the clipping (hertz.hpp) so the realised e is the input.
// Tangential: xi rotated into the current tangent plane (projected, length kept), xi += v_t dt,
//             F_t = -S_t xi - gamma_t v_t, S_t = 8 G* a, gamma_t = 2 sqrt(5/6)|beta| sqrt(S_t m*);
//             if |F_t| > mu F_n: F_t = mu F_n F_t/|F_t| and xi = -F_t/S_t (gross sliding).
// Rolling:    EPSD (Ai, Chen, Rotter & Ooi 2011, Powder Technol. 206:269): k_r = 2.25 S_n mu_r^2 R*^2,
//             M_k += -k_r omega_r dt (kept in the tangent plane), |M_k| <= mu_r R* F_n;
//             damping -eta_r 2 sqrt(I_r k_r) omega_r while the spring is not fully mobilised
//             (model A of Ai et al.; the dashpot is not capped, as published).
// Validity: as hertz.hpp; sliding friction of Coulomb type; rolling resistance of EPSD type.
// Units SI. n points from the partner to particle i; forces/torques returned act on i.
#pragma once

#include "thermalDEM/dem/hertz.hpp"
#include "thermalDEM/dem/material.hpp"
#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/common/vec3.hpp"

#include <cmath>

namespace thermalDEM {

struct ContactGeometry
{
    Vec3 n;                 // unit normal, partner -> i
    double delta = 0;       // overlap > 0 [m]
    Vec3 vc;                // velocity of i's contact point relative to the partner's [m/s]
    Vec3 omegaRel;          // omega_i - omega_j (rolling) [rad/s]
    double Rstar = 0, mstar = 0;    // [m], [kg]
    double Iroll = 0;       // effective rolling inertia [kg m2] (used with rolling friction)
};

struct ContactResult
{
    Vec3 force;             // total contact force on i [N]
    Vec3 ft;                // its tangential part [N]
    Vec3 mroll;             // rolling torque on i [N m] (partner gets -mroll)
    double a = 0;           // contact radius [m]
    double fn = 0;          // normal force magnitude [N]
    double dampPower = 0;   // power taken by normal and tangential damping [W]
    double slipPower = 0;   // power taken by sliding friction [W]
};

struct KernelOptions
{
    double dt = 0;          // history increment step [s]
    bool advance = true;    // false: evaluate the forces only, leave the history as it is
    bool rolling = false;
    // Exact tangential budget: count the change of the spring energy 1/2 S_t |xi|^2 (S_t varies
    // with the overlap, so the spring is not conservative) in the dissipated power. For heating.
    bool budget = false;
};

// Coefficients of one pair: moduli, the calibrated damping ratio |beta| and the
// tangential/normal stiffness ratio sqrt(S_t/S_n) = sqrt(4 G*/E*) (a constant of the pair), so
// that gamma_t = dampingCoefficient(|beta|, S_t, m*) = gamma_n sqrt(S_t/S_n).
struct KernelCoefficients
{
    double Estar, Gstar, dampRatio, tanRatio, mu, muRoll, rollDamping;
    static KernelCoefficients from(const PairCoefficients& c);
};

// History in three references (flat arrays in the neighbour list, or a ContactState of a wall).
// Compile-time switches so that the batched pair loop has no dead branches to vectorise:
// Rolling (EPSD torque), Budget (exact tangential energy budget), Advance (dt > 0: update the
// history). hertzMindlin() below picks the instance from KernelOptions.
template<bool Rolling, bool Budget, bool Advance>
__attribute__((always_inline)) inline ContactResult
hertzMindlinT(const ContactGeometry& g, const KernelCoefficients& c, Vec3& shear, Vec3& roll,
              double& vn0, double dt)
{
    ContactResult r;
    const Vec3& n = g.n;
    const double a = contactRadius(g.Rstar, g.delta);
    const double Sn = hertzStiffness(c.Estar, g.Rstar, g.delta);
    const double vn = dot(g.vc, n);
    const double gn = dampingCoefficient(c.dampRatio, Sn, g.mstar);
    const double fel = hertzForce(c.Estar, g.Rstar, g.delta);
    double fn = fel - gn * vn;
    double dampPower = gn * vn * vn;
    if (fn < 0)
    {
        fn = 0;
        dampPower = fel * vn;       // all of the elastic force is cancelled
    }
    if (Advance && vn0 == 0) vn0 = vn < 0 ? -vn : 1e-300;         // first touch: approach speed

    // Tangential spring, rotated into the current tangent plane.
    const Vec3 vt = g.vc - vn * n;
    Vec3 xi = shear;
    const double xi2 = norm2(xi);
    if (xi2 > 0)
    {
        xi -= dot(xi, n) * n;
        const double p2 = norm2(xi);
        if (p2 > 0) xi *= std::sqrt(xi2 / p2);
    }
    const double St = mindlinStiffness(c.Gstar, g.Rstar, g.delta);
    double springOld = 0;
    if (Budget && Advance)
    {
        const double dOld = g.delta + vn * dt;       // overlap a step ago (delta' = -vn)
        springOld = dOld > 0 ? 0.5 * mindlinStiffness(c.Gstar, g.Rstar, dOld) * norm2(xi) : 0;
    }
    xi += dt * vt;
    const double gt = gn * c.tanRatio;     // dampingCoefficient(|beta|, S_t, m*)
    Vec3 ft = -St * xi - gt * vt;
    const double ft2 = norm2(ft), fmax = c.mu * fn;
    double slipPower = 0;
    const bool sliding = ft2 > fmax * fmax;
    if (sliding)
    {
        ft *= (ft2 > 0 ? fmax / std::sqrt(ft2) : 0.0);
        xi = St > 0 ? (-1.0 / St) * ft : Vec3{};
        slipPower = -dot(ft, vt);
    }
    else
    {
        dampPower += gt * norm2(vt);
    }
    if (Budget && Advance)
    {
        // work done on the tangential motion minus the energy left in the spring
        const double p = -dot(ft, vt) - (0.5 * St * norm2(xi) - springOld) / dt;
        if (sliding) slipPower = p;
        else dampPower += p - gt * norm2(vt);
    }
    if (Advance) shear = xi;

    if (Rolling && c.muRoll > 0)
    {
        Vec3 wr = g.omegaRel - dot(g.omegaRel, n) * n;
        const double kr = 2.25 * Sn * c.muRoll * c.muRoll * g.Rstar * g.Rstar;
        Vec3 mk = roll - dot(roll, n) * n;
        mk -= (kr * dt) * wr;
        const double mmax = c.muRoll * g.Rstar * fn, mk2 = norm2(mk);
        Vec3 md;
        if (mk2 > mmax * mmax)
        {
            mk *= mmax / std::sqrt(mk2);
            slipPower -= dot(mk, wr);
        }
        else
        {
            const double cr = c.rollDamping * 2 * std::sqrt(g.Iroll * kr);
            md = -cr * wr;
            dampPower += cr * norm2(wr);
        }
        if (Advance) roll = mk;
        r.mroll = mk + md;
    }

    r.force = fn * n + ft;
    r.ft = ft;
    r.a = a;
    r.fn = fn;
    r.dampPower = dampPower;
    r.slipPower = slipPower;
    return r;
}

inline ContactResult hertzMindlin(const ContactGeometry& g, const KernelCoefficients& c,
                                  Vec3& shear, Vec3& roll, double& vn0, const KernelOptions& o)
{
    const bool adv = o.advance;
    if (o.rolling)
    {
        if (o.budget) return adv ? hertzMindlinT<true, true, true>(g, c, shear, roll, vn0, o.dt)
                                 : hertzMindlinT<true, true, false>(g, c, shear, roll, vn0, o.dt);
        return adv ? hertzMindlinT<true, false, true>(g, c, shear, roll, vn0, o.dt)
                   : hertzMindlinT<true, false, false>(g, c, shear, roll, vn0, o.dt);
    }
    if (o.budget) return adv ? hertzMindlinT<false, true, true>(g, c, shear, roll, vn0, o.dt)
                             : hertzMindlinT<false, true, false>(g, c, shear, roll, vn0, o.dt);
    return adv ? hertzMindlinT<false, false, true>(g, c, shear, roll, vn0, o.dt)
               : hertzMindlinT<false, false, false>(g, c, shear, roll, vn0, o.dt);
}

// Elastic energy stored in a contact: 8/15 E* sqrt(R*) delta^2.5 + 1/2 S_t |xi|^2  [J].
double contactElasticEnergy(const KernelCoefficients& c, double Rstar, double delta,
                            const Vec3& shear);

} // namespace thermalDEM
