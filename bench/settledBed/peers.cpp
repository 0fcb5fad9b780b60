#include "peers.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace settledBed {

Peer liggghts() { return {"LIGGGHTS", "liggghts", "in.liggghts"}; }
Peer lammps() { return {"LAMMPS", "lmp", "in.lammps"}; }

bool onPath(const std::string& program)
{
    return std::system(("command -v " + program + " > /dev/null 2>&1").c_str()) == 0;
}

namespace {

std::string num(double v)
{
    char b[64];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

std::string readText(const std::string& file)
{
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file);
    std::stringstream t;
    t << in.rdbuf();
    return t.str();
}

// Replace the one occurrence of `from` (more or none: the input changed, stop).
void replaceOnce(std::string& text, const std::string& from, const std::string& to,
                 const std::string& file)
{
    const auto at = text.find(from);
    if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
        throw std::runtime_error(file + ": expected exactly one '" + from + "' to adapt");
    text.replace(at, from.size(), to);
}

// Replace the one line whose first word is `command` by `line`.
void replaceCommand(std::string& text, const std::string& command, const std::string& line,
                    const std::string& file)
{
    std::istringstream in(text);
    std::string out, l;
    int hits = 0;
    while (std::getline(in, l))
    {
        std::istringstream w(l);
        std::string first;
        w >> first;
        if (first == command) { l = line; ++hits; }
        out += l + "\n";
    }
    if (hits != 1) throw std::runtime_error(file + ": expected exactly one '" + command + "' line");
    text = out;
}

// The data file both peers read (atom_style granular / sphere: id type diameter density x y z).
void writeData(const std::string& file, const Scene& s)
{
    std::ofstream d(file);
    d.precision(17);
    d << "settledBed: " << s.spheres.size() << " spheres\n\n" << s.spheres.size()
      << " atoms\n1 atom types\n\n0 " << s.Lx << " xlo xhi\n0 " << s.Ly << " ylo yhi\n0 " << s.Lz
      << " zlo zhi\n\nAtoms\n\n";
    const double rho = material().rho;
    for (std::size_t k = 0; k < s.spheres.size(); ++k)
        d << k + 1 << " 1 " << 2 * s.spheres[k].r << " " << rho << " " << s.spheres[k].x.x << " "
          << s.spheres[k].x.y << " " << s.spheres[k].x.z << "\n";
    if (!d) throw std::runtime_error("cannot write " + file);
}

// The input for scene s: the box along x and z, and the step.
std::string adapt(const Peer& peer, std::string t, const Scene& s, const std::string& file)
{
    replaceCommand(t, "timestep", "timestep\t" + num(s.dt), file);
    if (peer.program == "lmp")
    {
        // the box widened by 1 mm beyond the walls (in.lammps)
        replaceOnce(t, "x final -0.001 0.031", "x final -0.001 " + num(s.Lx + 0.001), file);
        replaceOnce(t, "z final -0.001 0.2", "z final -0.001 " + num(s.Lz), file);
        replaceOnce(t, "xplane 0.0 0.03", "xplane 0.0 " + num(s.Lx), file);
    }
    else
        replaceOnce(t, "xplane 0.03", "xplane " + num(s.Lx), file);
    return t;
}

std::vector<std::string> words(const std::string& line)
{
    std::istringstream is(line);
    std::vector<std::string> w;
    for (std::string x; is >> x;) w.push_back(x);
    return w;
}

// Loop time of the timed run (the last "Loop time" for `steps` steps) and the contacts per
// sphere on the first and last thermo rows before it (columns Atoms and *ncontact*).
void readLog(const std::string& file, long steps, PeerRun& r)
{
    std::ifstream lg(file);
    std::vector<std::string> header, first, last;
    std::string line;
    bool inBlock = false;
    while (std::getline(lg, line))
    {
        const auto w = words(line);
        if (line.rfind("Loop time of", 0) == 0)
        {
            inBlock = false;
            if (w.size() > 8 && std::atol(w[8].c_str()) == steps)
            {
                r.loopSeconds = std::atof(w[3].c_str());
                long atoms = 0;
                int nc = -1, na = -1;
                for (std::size_t c = 0; c < header.size(); ++c)
                {
                    if (header[c].find("ncontact") != std::string::npos) nc = int(c);
                    if (header[c] == "Atoms") na = int(c);
                }
                if (nc >= 0 && na >= 0 && first.size() == header.size() && last.size() == header.size())
                {
                    atoms = std::atol(first[na].c_str());
                    r.contactsStart = std::atof(first[nc].c_str()) / double(atoms);
                    r.contactsEnd = std::atof(last[nc].c_str()) / double(atoms);
                }
            }
            continue;
        }
        if (!w.empty() && w[0] == "Step") { header = w; first.clear(); last.clear(); inBlock = true; continue; }
        if (inBlock && !w.empty() && w.size() == header.size())
        {
            if (first.empty()) first = w;
            last = w;
        }
    }
}

} // namespace

PeerRun runPeer(const Peer& peer, const Scene& s, bool asGiven, const std::string& dataDir,
                long steps)
{
    PeerRun r;
    char tmpl[] = "/tmp/settledBedXXXXXX";
    if (!mkdtemp(tmpl)) return r;
    r.folder = tmpl;
    const std::string data = r.folder + "/settledBed.data", src = dataDir + "/" + peer.input;
    std::string in = src;
    if (asGiven)
    {
        if (symlink((dataDir + "/settledBed.data").c_str(), data.c_str()) != 0) return r;
    }
    else
    {
        writeData(data, s);
        in = r.folder + "/" + peer.input;
        std::ofstream(in) << adapt(peer, readText(src), s, src);
    }
    const std::string log = r.folder + "/log.txt", screen = r.folder + "/screen.txt";
    const std::string n = std::to_string(steps);
    const pid_t pid = fork();
    if (pid == 0)
    {
        if (chdir(r.folder.c_str()) != 0) _exit(127);
        const int fd = open(screen.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(fd, 1);
        dup2(fd, 2);
        execlp(peer.program.c_str(), peer.program.c_str(), "-in", in.c_str(), "-var", "steps",
               n.c_str(), "-log", log.c_str(), (char*)nullptr);
        _exit(127);
    }
    int status = 0;
    rusage u{};
    wait4(pid, &status, 0, &u);
    r.peakMB = u.ru_maxrss / 1024.0;    // Linux: kilobytes
    r.cpuSeconds = u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec
                 + 1e-6 * u.ru_stime.tv_usec;
    readLog(log, steps, r);
    r.ok = r.loopSeconds > 0;
    if (!r.ok) std::cerr << peer.name << " failed, see " << screen << " and " << log << "\n";
    else std::filesystem::remove_all(r.folder);     // kept only when the peer failed
    return r;
}

} // namespace settledBed
