// settledBed benchmark: the scene of bench/settledBed/data (the project's DEM throughput scene),
// or a polydisperse bed of the same box, material and solid volume (--sizes A:B, settled once
// and cached), run with libthermalDEM on one core, then with LIGGGHTS and LAMMPS (each if on
// PATH) from the same positions for the same number of steps. Only the steps are timed (the
// peers: their "Loop time" line). bench/README.md says what it prints.
//
//   settledBed [--steps N] [--particles N] [--sizes A:B] [--data DIR] [--cache DIR]
//              [--no-liggghts] [--no-lammps] [--no-sort]
#include "bed.hpp"
#include "peers.hpp"
#include "scene.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <stdexcept>
#include <string>

using namespace thermalDEM;
using namespace settledBed;

namespace {

struct Options
{
    long steps = 10000;
    long particles = 0;         // 0: the scene's 20,000
    std::string sizes;          // empty: the scene's bed; A:B: a polydisperse bed
    std::string data = THERMALDEM_BENCH_DATA;
    std::string cache = THERMALDEM_BENCH_CACHE;
    bool liggghts = true, lammps = true, sort = true;
};

Options parse(int argc, char** argv)
{
    Options o;
    for (int k = 1; k < argc; ++k)
    {
        const std::string a = argv[k];
        auto next = [&]() -> std::string
        {
            if (k + 1 >= argc) { std::cerr << a << " needs a value\n"; std::exit(2); }
            return argv[++k];
        };
        if (a == "--steps") o.steps = std::stol(next());
        else if (a == "--particles") o.particles = std::stol(next());
        else if (a == "--sizes") o.sizes = next();
        else if (a == "--data") o.data = next();
        else if (a == "--cache") o.cache = next();
        else if (a == "--no-liggghts") o.liggghts = false;
        else if (a == "--no-lammps") o.lammps = false;
        else if (a == "--no-sort") o.sort = false;
        else
        {
            std::cerr << "usage: settledBed [--steps N] [--particles N] [--sizes A:B] [--data DIR] "
                         "[--cache DIR] [--no-liggghts] [--no-lammps] [--no-sort]\n";
            std::exit(a == "--help" || a == "-h" ? 0 : 2);
        }
    }
    return o;
}

double peakMB()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss / 1024.0;     // Linux: kilobytes
}

Scene makeScene(const Options& o)
{
    Scene s;
    if (!o.sizes.empty())
        s = polydisperse(parseSizes(o.sizes), o.particles > 0 ? o.particles : 20000, o.cache);
    else
    {
        s.spheres = load(o.data + "/particles.txt");
        s.Lx = resize(s.spheres, o.particles, 0.03);
    }
    // the peers' box holds every sphere (LAMMPS' fixed boundaries lose those outside)
    for (const auto& p : s.spheres) s.Lz = std::max(s.Lz, p.x.z + 2 * p.r);
    return s;
}

void report(const BedCheck& c, const Scene& s)
{
    std::printf("bed: %zu spheres, d %.4g to %.4g mm, box %.4g x %.4g m, solid volume %.4e m3, "
                "top %.1f mm, dt %.4g s\n", s.spheres.size(), 1e3 * c.dMin, 1e3 * c.dMax, s.Lx,
                s.Ly, c.solidVolume, 1e3 * c.top, s.dt);
    std::printf("bed check: largest overlap %.3f %% of the smaller radius (walls %.3f %% of the "
                "radius), sphere-sphere contacts per sphere %.3f\n",
                100 * c.pairOverlap, 100 * c.wallOverlap, c.contactsPerSphere);
}

// One peer beside thermalDEM's rate: its lines, or why it did not run. False if it failed.
bool peer(const Peer& p, bool wanted, const Options& o, const Scene& s, double rate, double cpu,
          const char* ratioLabel)
{
    if (!wanted) return true;
    if (!onPath(p.program))
    {
        std::printf("%s: %s not on PATH, not run\n", p.name.c_str(), p.program.c_str());
        return true;
    }
    const bool asGiven = o.sizes.empty() && o.particles <= 0;
    const PeerRun r = runPeer(p, s, asGiven, o.data, o.steps);
    if (!r.ok) return false;
    const double n = double(s.spheres.size()), prate = n * o.steps / r.loopSeconds;
    const char* who = p.name.c_str();
    std::printf("%s loop time: %.3f s\n", who, r.loopSeconds);
    if (r.contactsStart >= 0)
        std::printf("%s contacts per sphere: %.3f at the start, %.3f at the end\n", who,
                    r.contactsStart, r.contactsEnd);
    std::printf("%s particle-steps/s: %.4g\n", who, prate);
    std::printf("%s peak memory MB: %.1f\n", who, r.peakMB);
    std::printf("%s %.3g\n", ratioLabel, rate / prate);
    // On a loaded machine wall times mostly measure the scheduler; CPU seconds are a second
    // opinion. The peer's include its start-up and any untimed run (about 1 s), which favours
    // thermalDEM: read this ratio as an upper estimate for short runs.
    std::printf("cpu seconds: thermalDEM steps %.3f, %s whole process %.3f, cpu ratio: %.3g\n",
                cpu, who, r.cpuSeconds, r.cpuSeconds / cpu);
    std::fflush(stdout);
    return true;
}

// Sphere-sphere contacts per owned sphere: listed pairs closer than r_i + r_j (the peers'
// compute contact/atom counts the same; the contact history counts only after a force pass).
double contactsPerSphere(const System& sys)
{
    const Particles& p = sys.view();
    const NeighbourList& nl = sys.neighbours();
    long c = 0;
    for (std::size_t i = 0; i < p.nOwned; ++i)
        for (std::uint32_t e = nl.start[i]; e < nl.start[i + 1]; ++e)
        {
            const double cut = p.radius[i] + p.radius[nl.j[e]];
            c += norm2(p.x[nl.j[e]] - p.x[i]) < cut * cut;
        }
    return 2.0 * double(c) / double(p.nOwned);
}

// Seconds of one neighbour-list build of the bed as it is (the median of 5, each carrying the
// history of the one before, as a rebuild during a run does).
double neighbourBuildSeconds(const System& sys)
{
    const Particles p = sys.view();
    NeighbourList nl;
    nl.rebuild(p, sys.settings().skin, false);
    std::vector<double> t;
    for (int k = 0; k < 5; ++k)
    {
        const auto t0 = std::chrono::steady_clock::now();
        nl.rebuild(p, sys.settings().skin, false);
        t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    std::sort(t.begin(), t.end());
    return t[2];
}

} // namespace

int main(int argc, char** argv)
try
{
    const Options o = parse(argc, argv);
    const Scene s = makeScene(o);

    auto sys = makeSystem(s, settings(s.dt));
    sys->initialise();
    if (o.sort) sys->sortSpatially();
    const auto e0 = sys->energy();
    const double n = double(sys->view().nOwned);
    const double c0 = contactsPerSphere(*sys);

    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t k0 = std::clock();
    sys->run(o.steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - k0) / CLOCKS_PER_SEC;
    const auto e1 = sys->energy();
    const double rate = n * o.steps / sec;

    std::printf("particles: %ld, steps: %ld, wall time of the steps: %.3f s (cpu %.3f s), "
                "neighbour builds: %ld\n", long(n), o.steps, sec, cpu, sys->neighbours().builds);
    std::printf("cost per particle-step: %.1f ns (wall)\n", 1e9 * sec / (n * o.steps));
    const long touching = sys->neighbours().touching();
    std::printf("neighbour-list pairs: %zu, touching: %ld\n", sys->neighbours().j.size(), touching);
    std::printf("thermalDEM contacts per sphere: %.3f at the start, %.3f at the end\n", c0,
                contactsPerSphere(*sys));
    std::printf("kinetic energy: %.4e J -> %.4e J; heat sum m c T: %.10e J -> %.10e J\n",
                e0.kinetic, e1.kinetic, e0.heat, e1.heat);
    std::printf("thermalDEM particle-steps/s: %.4g\n", rate);
    std::printf("thermalDEM peak memory MB: %.1f\n", peakMB());
    // after the memory figure: the check's cells and the copy timed here are not the run's
    report(check(s), s);
    const double build = neighbourBuildSeconds(*sys);
    std::printf("neighbour-list build: %.2f ms, the cost of %.1f steps\n", 1e3 * build,
                build / (sec / double(o.steps)));
    std::fflush(stdout);

    bool ok = peer(liggghts(), o.liggghts, o, s, rate, cpu, "ratio:");
    ok = peer(lammps(), o.lammps, o, s, rate, cpu, "ratio to LAMMPS:") && ok;
    return ok ? 0 : 1;
}
catch (const std::exception& e)
{
    std::cerr << "settledBed: " << e.what() << "\n";
    return 1;
}
