#include "registeredCloud.H"
#include "vectorConversion.H"

#include "extrapolatedCalculatedFvPatchFields.H"

#include <cmath>

namespace Foam
{
    defineTypeNameAndDebug(registeredCloud, 0);
}


Foam::registeredCloud::registeredCloud
(
    const word& cloudName,
    const volScalarField& alpha,
    const volVectorField& U,
    const thermalDEM::System& sys,
    const std::vector<long>& cell
)
:
    cloud(alpha.mesh(), cloudName),
    alpha_(alpha),
    U_(U),
    sys_(sys),
    cell_(cell)
{
    // the particles are written by cloudIO; this registry holds nothing to write
    writeOpt() = IOobject::NO_WRITE;
}


Foam::label Foam::registeredCloud::nParcels() const
{
    return label(sys_.view().nOwned);
}


void Foam::registeredCloud::writeObjects(objectRegistry& obr) const
{
    const auto& P = sys_.view();
    const label n = nParcels();
    auto& x = createIOField<point>("position", n, obr);
    auto& U = createIOField<vector>("U", n, obr);
    auto& omega = createIOField<vector>("omega", n, obr);
    auto& d = createIOField<scalar>("d", n, obr);
    auto& T = createIOField<scalar>("T", n, obr);
    auto& id = createIOField<label>("id", n, obr);
    auto& kind = createIOField<label>("kind", n, obr);
    for (label i = 0; i < n; ++i)
    {
        x[i] = toVector(P.x[i]);
        U[i] = toVector(P.v[i]);
        omega[i] = toVector(P.omega[i]);
        d[i] = 2*P.radius[i];
        T[i] = P.T[i];
        id[i] = label(P.gid[i]);
        kind[i] = P.kind[i];
    }
}


Foam::scalar Foam::registeredCloud::massInSystem() const
{
    const auto& P = sys_.view();
    scalar m = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i) m += P.mass[i];
    return m;
}


Foam::vector Foam::registeredCloud::linearMomentumOfSystem() const
{
    const auto& P = sys_.view();
    vector p = Zero;
    for (std::size_t i = 0; i < P.nOwned; ++i) p += P.mass[i]*toVector(P.v[i]);
    return p;
}


Foam::scalar Foam::registeredCloud::linearKineticEnergyOfSystem() const
{
    const auto& P = sys_.view();
    scalar e = 0;
    for (std::size_t i = 0; i < P.nOwned; ++i) e += 0.5*P.mass[i]*magSqr(toVector(P.v[i]));
    return e;
}


Foam::scalar Foam::registeredCloud::Dij(const label i, const label j) const
{
    // sum d^i / sum d^j over all particles (D10: mean, D32: Sauter diameter)
    const auto& P = sys_.view();
    scalar si = 0, sj = 0;
    for (std::size_t k = 0; k < P.nOwned; ++k)
    {
        const scalar dk = 2*P.radius[k];
        si += std::pow(dk, i);
        sj += std::pow(dk, j);
    }
    reduce(si, sumOp<scalar>());
    reduce(sj, sumOp<scalar>());
    return si/max(sj, VSMALL);
}


Foam::scalar Foam::registeredCloud::Dmax() const
{
    const auto& P = sys_.view();
    scalar d = 0;
    for (std::size_t k = 0; k < P.nOwned; ++k) d = max(d, 2*P.radius[k]);
    return returnReduce(d, maxOp<scalar>());
}


Foam::tmp<Foam::volScalarField> Foam::registeredCloud::cellField
(
    const word& name,
    const dimensionSet& dims
) const
{
    const fvMesh& mesh = alpha_.mesh();
    return tmp<volScalarField>::New
    (
        IOobject
        (
            this->name() + ":" + name, mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        mesh,
        dimensionedScalar(dims, Zero),
        extrapolatedCalculatedFvPatchScalarField::typeName
    );
}


const Foam::tmp<Foam::volScalarField> Foam::registeredCloud::vDotSweep() const
{
    // volume swept per second: sum pi r^2 |v - U| / V [1/s]
    tmp<volScalarField> tf = cellField("vDotSweep", dimless/dimTime);
    scalarField& f = tf.ref().primitiveFieldRef();
    const auto& P = sys_.view();
    for (std::size_t k = 0; k < P.nOwned && k < cell_.size(); ++k)
    {
        const long c = cell_[k];
        if (c < 0) continue;
        const scalar r = P.radius[k];
        f[c] += constant::mathematical::pi*r*r*mag(toVector(P.v[k]) - U_[c]);
    }
    f /= alpha_.mesh().V();
    tf.ref().correctBoundaryConditions();
    return tf;
}


const Foam::tmp<Foam::volScalarField> Foam::registeredCloud::theta() const
{
    tmp<volScalarField> tf = cellField("theta", dimless);
    tf.ref() == 1 - alpha_;
    return tf;
}


const Foam::tmp<Foam::volScalarField> Foam::registeredCloud::alpha() const
{
    // KinematicCloud's alpha is its particle volume fraction, as theta
    return theta();
}


const Foam::tmp<Foam::volScalarField> Foam::registeredCloud::rhoEff() const
{
    // particle mass per cell volume [kg/m3]
    tmp<volScalarField> tf = cellField("rhoEff", dimDensity);
    scalarField& f = tf.ref().primitiveFieldRef();
    const auto& P = sys_.view();
    for (std::size_t k = 0; k < P.nOwned && k < cell_.size(); ++k)
    {
        if (cell_[k] >= 0) f[cell_[k]] += P.mass[k];
    }
    f /= alpha_.mesh().V();
    tf.ref().correctBoundaryConditions();
    return tf;
}
