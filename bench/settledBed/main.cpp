// settledBed benchmark: the scene of bench/settledBed/data (the project's DEM throughput scene),
// run with libthermalDEM on one core, then (if `liggghts` is on PATH) with LIGGGHTS on the same
// number of steps. Only the steps are timed, for both codes (LIGGGHTS: its "Loop time" line).
//
//   settledBed [--steps N] [--particles N] [--data DIR] [--no-liggghts] [--no-sort]
#include "thermalDEM/dem/system.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

using namespace thermalDEM;

namespace {

struct Options
{
    long steps = 10000;
    long particles = 0;         // 0: the scene as given (20,000)
    std::string data = THERMALDEM_BENCH_DATA;
    bool liggghts = true;
    bool sort = true;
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
        else if (a == "--data") o.data = next();
        else if (a == "--no-liggghts") o.liggghts = false;
        else if (a == "--no-sort") o.sort = false;
        else
        {
            std::cerr << "usage: settledBed [--steps N] [--particles N] [--data DIR] "
                         "[--no-liggghts] [--no-sort]\n";
            std::exit(a == "--help" || a == "-h" ? 0 : 2);
        }
    }
    return o;
}

struct Sphere { Vec3 x; double r; };

std::vector<Sphere> load(const std::string& file)
{
    std::ifstream in(file);
    if (!in) { std::cerr << "cannot read " << file << "\n"; std::exit(1); }
    std::vector<Sphere> s;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream is(line);
        long id;
        Sphere p;
        is >> id >> p.x.x >> p.x.y >> p.x.z >> p.r;
        if (is) s.push_back(p);
    }
    return s;
}

// Same packing at another size. Fewer spheres: the lowest n of the bed (the top is open, so
// the rest stays as it settled, only less loaded). More: the bed tiled k times along x, the
// box k times as long, cut at x = L if n is not a multiple. Returns the box length along x.
double resize(std::vector<Sphere>& s, long n, double Lx)
{
    const long base = long(s.size());
    if (n <= 0 || n == base) return Lx;
    if (n < base)
    {
        std::sort(s.begin(), s.end(), [](const Sphere& a, const Sphere& b) { return a.x.z < b.x.z; });
        s.resize(std::size_t(n));
        return Lx;
    }
    const long tiles = (n + base - 1) / base;
    std::vector<Sphere> t;
    for (long k = 0; k < tiles; ++k)
        for (const auto& p : s) t.push_back({{p.x.x + k * Lx, p.x.y, p.x.z}, p.r});
    const double L = Lx * double(n) / double(base);
    s.clear();
    if (n % base == 0)
    {
        s = t;      // whole tiles: the spheres that touched x = 0 / 0.03 now touch their copies
        return L;
    }
    // keep spheres that do not touch the new wall (an overlap of even 1 % of the radius would
    // be ~1e4 g of push on this soft material and blow the bed up)
    for (const auto& p : t) if (p.x.x + p.r <= L * (1 + 1e-12)) s.push_back(p);
    return L;
}

double peakMB(int who)
{
    rusage u{};
    getrusage(who, &u);
    return u.ru_maxrss / 1024.0;     // Linux: kilobytes
}

// Runs LIGGGHTS on the scene, returns its loop seconds for the timed run (0: failed).
// For the scene as given it reads the copied files; for a resized scene (--particles) it
// writes the same spheres and box into a data file and input of its own.
double runLiggghts(const Options& o, const std::vector<Sphere>& s, double Lx, double& peak,
                   double& cpu)
{
    char tmpl[] = "/tmp/settledBedXXXXXX";
    if (!mkdtemp(tmpl)) return 0;
    const std::string dir = tmpl;
    const std::string dataLink = dir + "/settledBed.data";
    std::string in = o.data + "/in.liggghts";
    if (o.particles <= 0)
    {
        if (symlink((o.data + "/settledBed.data").c_str(), dataLink.c_str()) != 0) return 0;
    }
    else
    {
        std::ofstream d(dataLink);
        d.precision(10);
        d << "LIGGGHTS data file: settled bed of " << s.size() << " spheres (tiled)\n\n"
          << s.size() << " atoms\n1 atom types\n\n0 " << Lx << " xlo xhi\n0 0.03 ylo yhi\n"
          << "0 0.2 zlo zhi\n\nAtoms\n\n";
        for (std::size_t k = 0; k < s.size(); ++k)
            d << k + 1 << " 1 " << 2 * s[k].r << " 2700 " << s[k].x.x << " " << s[k].x.y << " "
              << s[k].x.z << "\n";
        std::ifstream src(in);
        std::stringstream text;
        text << src.rdbuf();
        std::string t = text.str();
        const std::string from = "xplane 0.03", to = "xplane " + std::to_string(Lx);
        const auto at = t.find(from);
        if (at == std::string::npos) return 0;
        t.replace(at, from.size(), to);
        in = dir + "/in.liggghts";
        std::ofstream(in) << t;
    }
    const std::string log = dir + "/log.liggghts";
    const std::string screen = dir + "/screen.txt", steps = std::to_string(o.steps);
    const pid_t pid = fork();
    if (pid == 0)
    {
        if (chdir(dir.c_str()) != 0) _exit(127);
        const int fd = open(screen.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        execlp("liggghts", "liggghts", "-in", in.c_str(), "-var", "steps", steps.c_str(),
               "-log", log.c_str(), (char*)nullptr);
        _exit(127);
    }
    int status = 0;
    rusage u{};
    wait4(pid, &status, 0, &u);
    peak = u.ru_maxrss / 1024.0;
    cpu = u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
    // The last "Loop time of S on P procs for N steps" line is the timed run.
    std::ifstream lg(log);
    std::string line;
    double seconds = 0;
    while (std::getline(lg, line))
    {
        if (line.rfind("Loop time of", 0) == 0)
        {
            std::istringstream is(line.substr(13));
            double s;
            std::string on;
            long procs;
            std::string w1, w2;
            long n;
            if (is >> s >> on >> procs >> w1 >> w2 >> n && n == o.steps) seconds = s;
        }
    }
    if (seconds == 0) std::cerr << "LIGGGHTS failed, see " << screen << " and " << log << "\n";
    return seconds;
}

} // namespace

int main(int argc, char** argv)
{
    const Options o = parse(argc, argv);
    std::vector<Sphere> s = load(o.data + "/particles.txt");
    const double Lx = resize(s, o.particles, 0.03);

    // Scene: bench/settledBed/data (in.liggghts describes it for LIGGGHTS)
    Material m;
    m.name = "bed";
    m.E = 6.9e7;
    m.nu = 0.35;
    m.rho = 2700;
    m.e = 0.9;
    m.mu = 0.4;
    m.muRoll = 0;
    m.lambda = 237;
    m.cp = 900;
    MaterialTable mats;
    mats.add(m);
    DEMSettings set;
    set.dt = 5e-6;
    set.gravity = {0, 0, -9.81};
    set.skin = 0.3e-3;
    set.conduction = true;
    set.rollingFriction = false;
    // A settled bed: nothing arrives faster than ~0.1 m/s (the free-fall estimate over the bed
    // height, 1.3 m/s, would ask for dt < 3.4e-6 s by the t_c/20 rule).
    set.maxImpactSpeed = 0.1;
    set.log = [](const std::string& t) { std::cout << t; };
    System sys(mats, set);
    for (const auto& p : s)
    {
        ParticleInit q;
        q.x = p.x;
        q.radius = p.r;
        q.T = p.x.x > 0.015 ? 400 : 300;
        sys.addParticle(q);
    }
    auto plane = [&](const char* name, Vec3 pt, Vec3 n)
    {
        PlaneWall w;
        w.name = name;
        w.point = pt;
        w.normal = n;
        sys.addWall(w);
    };
    plane("zmin", {0, 0, 0}, {0, 0, 1});
    plane("xmin", {0, 0, 0}, {1, 0, 0});
    plane("xmax", {Lx, 0, 0}, {-1, 0, 0});
    plane("ymin", {0, 0, 0}, {0, 1, 0});
    plane("ymax", {0, 0.03, 0}, {0, -1, 0});
    sys.initialise();
    if (o.sort) sys.sortSpatially();
    const auto e0 = sys.energy();

    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    sys.run(o.steps);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const auto e1 = sys.energy();
    const double n = double(sys.view().nOwned);
    const double rate = n * o.steps / sec;

    std::printf("particles: %ld, steps: %ld, wall time of the steps: %.3f s (cpu %.3f s), "
                "neighbour builds: %ld\n", long(n), o.steps, sec, cpu, sys.neighbours().builds);
    std::printf("cost per particle-step: %.1f ns (wall)\n", 1e9 * sec / (double(sys.view().nOwned) * o.steps));
    long touching = 0;
    touching = sys.neighbours().touching();
    std::printf("neighbour-list pairs: %zu, touching: %ld\n", sys.neighbours().j.size(), touching);
    std::printf("kinetic energy: %.4e J -> %.4e J; heat sum m c T: %.10e J -> %.10e J\n",
                e0.kinetic, e1.kinetic, e0.heat, e1.heat);
    std::printf("thermalDEM particle-steps/s: %.4g\n", rate);
    std::printf("thermalDEM peak memory MB: %.1f\n", peakMB(RUSAGE_SELF));
    std::fflush(stdout);

    if (!o.liggghts) return 0;
    if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
    {
        std::printf("liggghts not on PATH: no comparison\n");
        return 0;
    }
    double peak = 0, lcpu = 0;
    const double ls = runLiggghts(o, s, Lx, peak, lcpu);
    if (ls <= 0) return 1;
    const double lrate = n * o.steps / ls;
    std::printf("LIGGGHTS loop time: %.3f s\n", ls);
    std::printf("LIGGGHTS particle-steps/s: %.4g\n", lrate);
    std::printf("LIGGGHTS peak memory MB: %.1f\n", peak);
    std::printf("ratio: %.3g\n", rate / lrate);
    // On a loaded machine wall times mostly measure the scheduler; CPU seconds are a second
    // opinion. LIGGGHTS' include its start-up and the untimed run 0 (about 1 s), which
    // favours thermalDEM: read this ratio as an upper estimate for short runs.
    std::printf("cpu seconds: thermalDEM steps %.3f, LIGGGHTS whole process %.3f, cpu ratio: %.3g\n",
                cpu, lcpu, lcpu / cpu);
    return 0;
}
