// Contact coefficients of every material pair and every wall-material pair, precomputed once
// for the contact kernels: the Hertz-Mindlin coefficients, the restitution (for the release
// check) and the corrected harmonic conductivity lambda_h x correction (conduction.hpp).
#pragma once

#include "thermalDEM/dem/conduction.hpp"
#include "thermalDEM/dem/contact.hpp"
#include "thermalDEM/dem/material.hpp"
#include "thermalDEM/dem/walls.hpp"

#include <vector>

namespace thermalDEM {

struct PairKernel
{
    KernelCoefficients k;
    double lambda = 0;      // lambda_h times the conduction correction [W/(m K)]
    double e = 1;           // restitution [-]
};

class PairTable
{
public:
    void build(const MaterialTable& mats, const std::vector<PlaneWall>& planes,
               const std::vector<TriangleWall>& meshes, ConductionCorrection correction,
               bool rollingFriction);

    int materials() const { return nm_; }
    const PairKernel& pair(int a, int b) const { return pair_[a * nm_ + b]; }
    const PairKernel& pair(std::uint32_t type) const { return pair_[type]; }
    const PairKernel& plane(std::size_t wall, int mat) const { return plane_[wall * nm_ + mat]; }
    const PairKernel& mesh(std::size_t wall, int mat) const { return mesh_[wall * nm_ + mat]; }
    // Some pair or wall has rolling friction and the settings use it.
    bool anyRolling() const { return anyRolling_; }

    // The particle-pair coefficients field by field, [matA * nMat + matB]: the batched kernel
    // gathers these (field-wise gathers vectorise, gathers of structs do not).
    struct Fields { std::vector<double> Estar, Gstar, dampRatio, tanRatio, mu, muRoll, rollDamping, lambda; };
    const Fields& fields() const { return fields_; }

private:
    int nm_ = 0;
    std::vector<PairKernel> pair_, plane_, mesh_;
    Fields fields_;
    bool anyRolling_ = false;
};

} // namespace thermalDEM
