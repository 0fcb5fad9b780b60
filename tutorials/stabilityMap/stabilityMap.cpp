// stabilityMap: run each method that can fail across a range of steps dt / (the stability
// advisor's predicted limit) and write what happened, for plotMap.py.
//
//   stabilityMap [map.csv [failures.csv]]
//
// map.csv:      experiment,method,ratio,dt_s,limit_s,stable,oscillates,error,change,note
//               one line per run; ratio = dt / limit; error = the experiment's error measure
//               (contact: |KE after/before - 1|, worst of 8 touch phases; thermal:
//               max |T - T_exact|/|T0 - T_f|; drag: max |v - v_reference|/v_terminal);
//               change = the signed KE change (contact only).
// failures.csv: experiment,method,criterion,limit_s,failure_ratio
//               the first failure from small steps up on a 2^(1/8) grid, refined by bisection
//               (to 1e-3); criteria: contact "|dE/E| > 1e-3 or gain/miss" (the test's) and
//               "library detects energy gain" (System::diagnostics()); thermal and drag
//               "grows" (the test's: a perturbation of the equilibrium grows) and "overshoots";
//               restitution (damped impacts, e = 1, 0.9, 0.5) "|e_real - e| > 1e-3";
//               coupling (a dense layer's collective motion, experiments.hpp) "collective
//               motion grows".
// The experiments are those of tests/stability/experiments.hpp (the test asserts on them).
#include "experiments.hpp"

#include <cstdio>
#include <iostream>
#include <string>

using namespace thermalDEM;
using namespace thermalDEM::stability;

namespace {

std::FILE* openOrDie(const std::string& name)
{
    std::FILE* f = std::fopen(name.c_str(), "w");
    if (!f)
    {
        std::cerr << "stabilityMap: cannot write " << name << "\n";
        std::exit(1);
    }
    return f;
}

// The grid dt/limit = lo .. hi, 8 points per octave (exact powers of 2 included).
std::vector<double> grid(double lo, double hi)
{
    std::vector<double> g;
    for (int k = int(std::lround(8 * std::log2(lo))); k <= int(std::lround(8 * std::log2(hi))); ++k)
        g.push_back(std::pow(2.0, k / 8.0));
    return g;
}

void row(std::FILE* f, const std::string& exp, const std::string& method, const Sample& s,
         double limit)
{
    std::fprintf(f, "%s,%s,%.6g,%.6g,%.6g,%d,%d,%.6g,%.6g,%s\n", exp.c_str(), method.c_str(),
                 s.ratio, s.dt, limit, int(s.stable), int(s.oscillates), s.error, s.change,
                 s.note.c_str());
}

void failure(std::FILE* f, const std::string& exp, const std::string& method,
             const std::string& criterion, double limit, double ratio)
{
    std::fprintf(f, "%s,%s,%s,%.6g,%.6g\n", exp.c_str(), method.c_str(), criterion.c_str(), limit,
                 ratio);
    std::printf("  %-8s %-34s %-28s fails at dt = %8.4g x predicted limit (%.4g s)\n",
                exp.c_str(), method.c_str(), criterion.c_str(), ratio, limit);
}

} // namespace

int main(int argc, char** argv)
{
    const std::string mapName = argc > 1 ? argv[1] : "map.csv";
    const std::string failName = argc > 2 ? argv[2] : "failures.csv";
    std::FILE* map = openOrDie(mapName);
    std::FILE* fail = openOrDie(failName);
    std::fprintf(map, "experiment,method,ratio,dt_s,limit_s,stable,oscillates,error,change,note\n");
    std::fprintf(fail, "experiment,method,criterion,limit_s,failure_ratio\n");
    std::printf("stabilityMap: observed failure / the advisor's predicted limit\n");

    // Contact: velocity Verlet through an elastic Hertz impact. Soft 2 mm spheres (E 10 MPa,
    // like the flagship's softened beads) at 1 m/s, on a wall, and slow pair impacts where the
    // Rayleigh part of the limit binds.
    struct Named { std::string label; ContactCase c; };
    std::vector<Named> contacts;
    {
        ContactCase c;
        contacts.push_back({"pair 1 m/s", c});
        c.wall = true;
        contacts.push_back({"wall 1 m/s", c});
        c.wall = false;
        const std::pair<double, const char*> slow[] = {
            {1e-3, "pair 1 mm/s"}, {1e-4, "pair 0.1 mm/s"}, {1e-5, "pair 0.01 mm/s"}};
        for (const auto& [v, name] : slow)
        {
            c.speed = v;
            contacts.push_back({name, c});
        }
    }
    for (const auto& [label, c] : contacts)
    {
        const StabilityReport r = contactReport(c);
        const std::string method = label + (r.limiting.find("Rayleigh") != std::string::npos
                                            ? " (Rayleigh-bound)" : " (t_c-bound)");
        for (double q : grid(0.125, 64))
        {
            Sample s = contactWorst(c, q * r.dtMechanical);
            s.ratio = q;
            row(map, "contact", method, s, r.dtMechanical);
        }
        const double f = failureRatio(
            [&](double q) { return !contactWorst(c, q * r.dtMechanical).stable; }, 0.125, 64);
        failure(fail, "contact", method, "|dE/E| > 1e-3 or gain/miss", r.dtMechanical, f);
        const double g = failureRatio(
            [&](double q) { return contactWorst(c, q * r.dtMechanical).detected; }, 0.125, 64);
        failure(fail, "contact", method, "library detects energy gain", r.dtMechanical, g);
    }

    // Restitution: the same impacts damped (e = 1, 0.9, 0.5), pair and wall: the first step
    // at which |e_real - e| > 1e-3, against the advisor's dtMechanical (t_c /
    // restitutionContactSteps(e)); failures.csv only (not plotted).
    for (double e : {1.0, 0.9, 0.5})
        for (bool wall : {false, true})
        {
            ContactCase c;
            c.e = e;
            c.wall = wall;
            const StabilityReport r = contactReport(c);
            const std::string method =
                std::string(wall ? "wall" : "pair") + " 1 m/s e " + str(e);
            const double f = failureRatio(
                [&](double q) { return !restitutionWorst(c, q * r.dtMechanical).stable; },
                0.125, 64);
            failure(fail, "restitution", method, "|e_real - e| > 1e-3", r.dtMechanical, f);
        }

    // Thermal: one particle convecting to a fixed fluid temperature.
    {
        ThermalCase c;
        const double lim = thermalLimit(c);
        for (const char* integ : {"explicit", "exponential"})
        {
            for (double q : grid(0.125, 1024)) row(map, "thermal", integ, thermalRun(c, q, integ), lim);
            failure(fail, "thermal", integ, "grows",
                    lim, failureRatio([&](double q) { return !thermalRun(c, q, integ).stable; },
                                      0.125, 1024));
            failure(fail, "thermal", integ, "overshoots T_f",
                    lim, failureRatio([&](double q) { return thermalRun(c, q, integ).oscillates; },
                                      0.125, 1024));
        }
    }

    // Drag: 100 um glass falling from rest in air, Brown-Lawler beta at the current slip.
    {
        DragCase c;
        const double lim = dragLimit(c);
        for (const char* method : {"explicit", "exact"})
        {
            for (double q : grid(0.125, 1024)) row(map, "drag", method, dragRun(c, q, method), lim);
            failure(fail, "drag", method, "grows", lim,
                    failureRatio([&](double q) { return !dragRun(c, q, method, false).stable; },
                                 0.125, 1024));
            failure(fail, "drag", method, "overshoots v_t", lim,
                    failureRatio([&](double q) { return dragRun(c, q, method, false).oscillates; },
                                 0.03125, 1024));
        }
        std::printf("  (drag: terminal speed %.4g m/s, Re_p %.3g, m/beta %.4g s)\n", terminalSpeed(c),
                    terminalSpeed(c) * c.d / c.nuF, lim);
    }
    // Coupling: a dense layer's collective motion under the fluid's response frozen over the
    // coupling step (end, mean) or applied at every DEM step (response), floating or pressed
    // against a screen; against the solver's printed limit frozenResponseLimit(m/beta, alpha).
    for (const bool screen : {false, true})
        for (const char* scheme : {"end", "mean", "response"})
        {
            CouplingCase c;
            c.scheme = scheme;
            c.screen = screen;
            if (screen && c.scheme == "response") continue;    // contacts bind the DEM step first
            if (screen)         // DEM steps at the contact limit: a smaller layer, fewer steps
            {
                c.nx = 4;
                c.layers = 3;
                c.steps = 40;
            }
            const std::string method = std::string(scheme) + (screen ? " pressed" : " floating");
            const double lim = couplingLimit(c);
            for (double q : grid(0.125, screen ? 16 : 8)) row(map, "coupling", method, couplingSample(c, q), lim);
            failure(fail, "coupling", method, "collective motion grows", lim,
                    failureRatio([&](double q) { return !couplingSample(c, q).stable; }, 0.125,
                                 screen ? 16 : 8));
            if (!screen)
            {
                std::printf("  (coupling %s: d ln beta/d ln slip = %.3g)\n", method.c_str(),
                            couplingSlipExponent(c));
                failure(fail, "coupling", method, "predicted: linear model with slip exponent", lim,
                        couplingModelRatio(c));
            }
        }
    std::fclose(map);
    std::fclose(fail);
    std::printf("wrote %s and %s (inf: no failure in the range scanned)\n", mapName.c_str(),
                failName.c_str());
    return 0;
}
