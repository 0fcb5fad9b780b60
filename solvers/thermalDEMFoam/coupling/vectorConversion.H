/*---------------------------------------------------------------------------*\
    Conversions between OpenFOAM's vector and the library's Vec3 (and the
    exchange kernels' plain arrays): the one place where the two meet, so that
    the rest of the coupling never spells out components.
\*---------------------------------------------------------------------------*/
#ifndef vectorConversion_H
#define vectorConversion_H

#include "vector.H"

#include "thermalDEM/common/vec3.hpp"
#include "thermalDEM/exchange/cellVoidFraction.hpp"

namespace Foam
{

inline thermalDEM::Vec3 toVec3(const vector& v) { return {v.x(), v.y(), v.z()}; }

inline vector toVector(const thermalDEM::Vec3& v) { return vector(v.x, v.y, v.z); }

} // namespace Foam

#endif
