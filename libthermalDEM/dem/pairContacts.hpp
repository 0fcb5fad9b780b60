// Particle-particle contacts of one force pass, in three phases over chunks of the
// neighbour list: collect the touching pairs into a compact batch (checking the pairs that
// just separated), run the Hertz-Mindlin kernel and the conduction law on the batch (SIMD
// over contacts), and scatter the results to both particles of each pair.
#pragma once

#include "thermalDEM/dem/contactPass.hpp"
#include "thermalDEM/dem/energyLedger.hpp"
#include "thermalDEM/dem/neighbour.hpp"
#include "thermalDEM/dem/pairTable.hpp"
#include "thermalDEM/dem/particles.hpp"
#include "thermalDEM/dem/releaseCheck.hpp"

#include <cstdint>
#include <vector>

namespace thermalDEM {

class PairContacts
{
public:
    // Add the contact forces, torques and heat rates of all listed pairs to p.f, p.torque, p.Q.
    void compute(Particles& p, NeighbourList& nl, const PairTable& table, const ContactPass& pass,
                 ReleaseCheck& release, EnergyLedger& ledger);

    // Elastic energy stored in the pair contacts [J].
    static double elasticEnergy(const Particles& p, const NeighbourList& nl, const PairTable& table);

private:
    // Touching pairs of one chunk and the contact law's results for them (SoA, reused).
    struct Batch
    {
        static constexpr std::size_t chunk = 2048;     // list entries per batch
        std::size_t n = 0;
        std::vector<std::uint32_t> i, e, k;        // owner, list entry, partner
        std::vector<std::uint32_t> pairType;       // matA * nMat + matB (several materials)
        std::vector<std::uint32_t> released;
        std::vector<std::uint8_t> touch;
        std::vector<double> fx, fy, fz, tx, ty, tz, mx, my, mz, q, h, damp, slip;
        void resize(std::size_t m);
    };
    Batch batch_;

    void collect(Particles& p, NeighbourList& nl, const PairTable& table, ReleaseCheck& release,
                 std::size_t e0, std::size_t e1);
    template<bool Uniform, bool Rolling, bool Budget, bool Advance>
    void kernel(Particles& p, NeighbourList& nl, const PairTable& table, const ContactPass& pass);
    void scatter(Particles& p, const ContactPass& pass, EnergyLedger& ledger);
};

} // namespace thermalDEM
