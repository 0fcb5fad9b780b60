// The peers of the settledBed benchmark, LIGGGHTS and LAMMPS: each runs its own input of the
// scene (data/in.liggghts, data/in.lammps) in a scratch folder, on a data file of the scene's
// spheres (per-atom diameter and density), as a child process whose peak memory and CPU time
// are taken by wait4.
#pragma once

#include "scene.hpp"

#include <string>

namespace settledBed {

struct Peer
{
    std::string name;       // LIGGGHTS, LAMMPS
    std::string program;    // liggghts, lmp
    std::string input;      // in.liggghts, in.lammps (in the data folder)
};
Peer liggghts();
Peer lammps();

struct PeerRun
{
    bool ok = false;
    double loopSeconds = 0;     // the "Loop time of S on P procs for N steps" of the timed run
    double peakMB = 0;          // peak resident set of the process
    double cpuSeconds = 0;      // user + system of the whole process (start-up included)
    double contactsStart = -1, contactsEnd = -1;    // sphere-sphere contacts per sphere
    std::string folder;         // scratch folder (log, screen output), removed after success
};

bool onPath(const std::string& program);

// The peer on scene s for `steps` steps. asGiven: the data folder's settledBed.data is the
// scene (no file written); else a data file is written and the input adapted to the box and
// step of s (the edits fail loudly if the input no longer has the lines they change).
PeerRun runPeer(const Peer& peer, const Scene& s, bool asGiven, const std::string& dataDir,
                long steps);

} // namespace settledBed
