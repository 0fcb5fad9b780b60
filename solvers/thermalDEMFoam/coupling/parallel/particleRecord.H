/*---------------------------------------------------------------------------*\
Namespace
    Foam::particleRecord

Description
    The one serializer of a particle between ranks, as a flat buffer of
    doubles (gids as doubles: exact below 2^53). Every message that carries
    particles uses it:

      ghost     gid x v omega radius T material             (halo, each CFD step)
      motion    x v omega T, fixed width                     (halo, each DEM sub-step)
      migrant   ghost fields, f torque Q, the coupling hooks
                fExt uFluid fluidImpulse qExt beta hS TFluid fluidHeat,
                eps h Re G, then its contact histories: pairs it lists,
                pairs its partners list, walls              (migration)
      pairs     count, then partner gid and state each      (restart history sync)

    A migrant is written with its length first, so that a reader can check
    that it took exactly what was written.
\*---------------------------------------------------------------------------*/
#ifndef particleRecord_H
#define particleRecord_H

#include "DynamicList.H"
#include "List.H"
#include "scalar.H"

#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/system.hpp"

#include "particleCouplingValues.H"

#include <vector>

namespace Foam
{
namespace particleRecord
{

struct packer
{
    DynamicList<scalar> buf;
    void put(double a) { buf.append(a); }
    void put(const thermalDEM::Vec3& v) { put(v.x); put(v.y); put(v.z); }
    void put(const thermalDEM::ContactState& s) { put(s.shear); put(s.roll); put(s.vn0); }
};

struct unpacker
{
    const List<scalar>& buf;
    label k = 0;
    bool more() const { return k < buf.size(); }
    double get() { return buf[k++]; }
    thermalDEM::Vec3 vec();
    thermalDEM::ContactState state();
};

// Ghost: what the force pass needs of a particle another rank owns
void putGhost(packer& out, const thermalDEM::ParticleInit& p);
void putGhost(packer& out, const thermalDEM::Particles& P, std::size_t i);
thermalDEM::ParticleInit getGhost(unpacker& in);

// Motion of a ghost after a drift on the wire: a System::GhostState, motionWidth doubles
constexpr int motionWidth = 10;

// Pair histories
void putPairs(packer& out, const std::vector<thermalDEM::HistoryRecord>& pairs);
void getPairs(unpacker& in, std::vector<thermalDEM::HistoryRecord>& pairs);

// Migrant: a particle changing rank, with all its state
struct migrant
{
    thermalDEM::ParticleRecord r;
    particleCouplingValues::one values;
};
// one migrant's record into rec, then appended to the message of each rank it goes to
void putMigrant
(
    packer& rec,
    const thermalDEM::ParticleRecord& r,
    const particleCouplingValues::one& values
);
void appendMigrant(packer& out, const packer& rec);
migrant getMigrant(unpacker& in);

} // namespace particleRecord
} // namespace Foam

#endif
