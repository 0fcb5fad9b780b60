#include "thermalDEM/dem/pairTable.hpp"

#include "thermalDEM/common/error.hpp"

namespace thermalDEM {

namespace {
PairKernel kernelOf(const PairCoefficients& c, ConductionCorrection correction)
{
    return {KernelCoefficients::from(c),
            c.lambdaH * conductanceCorrection(correction, c.Estar, c.EstarReal), c.e};
}
}

void PairTable::build(const MaterialTable& mats, const std::vector<PlaneWall>& planes,
                      const std::vector<TriangleWall>& meshes, ConductionCorrection correction,
                      bool rollingFriction)
{
    nm_ = mats.size();
    pair_.resize(nm_ * nm_);
    for (int a = 0; a < nm_; ++a)
        for (int b = 0; b < nm_; ++b) pair_[a * nm_ + b] = kernelOf(mats.pair(a, b), correction);
    fields_ = Fields();
    for (const auto& q : pair_)
    {
        fields_.Estar.push_back(q.k.Estar);
        fields_.Gstar.push_back(q.k.Gstar);
        fields_.dampRatio.push_back(q.k.dampRatio);
        fields_.tanRatio.push_back(q.k.tanRatio);
        fields_.mu.push_back(q.k.mu);
        fields_.muRoll.push_back(q.k.muRoll);
        fields_.rollDamping.push_back(q.k.rollDamping);
        fields_.lambda.push_back(q.lambda);
    }
    auto walls = [&](std::vector<PairKernel>& out, const auto& list)
    {
        out.clear();
        for (const auto& w : list)
        {
            if (w.material < 0 || w.material >= nm_)
                throw InputError("wall " + w.name, "material", str(w.material), "a material index");
            for (int a = 0; a < nm_; ++a)
                out.push_back(kernelOf(mats.wallPair(a, w.material, w.rigid), correction));
        }
    };
    walls(plane_, planes);
    walls(mesh_, meshes);
    anyRolling_ = false;
    if (rollingFriction)
    {
        for (const auto* list : {&pair_, &plane_, &mesh_})
            for (const auto& k : *list) anyRolling_ |= k.k.muRoll > 0;
    }
}

} // namespace thermalDEM
