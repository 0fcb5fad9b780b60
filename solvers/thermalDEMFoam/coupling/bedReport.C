#include "bedReport.H"
#include "wallFvPatch.H"

namespace Foam
{
    defineTypeNameAndDebug(bedReport, 0);
}

const Foam::word Foam::bedReport::objectName("thermalDEMBedReport");


Foam::bedReport::bedReport(const fvMesh& mesh, scalar rhoCp)
:
    regIOobject
    (
        IOobject
        (
            objectName, mesh.time().timeName(), mesh, IOobject::NO_READ,
            IOobject::NO_WRITE, true
        )
    ),
    mesh_(mesh),
    rhoCp_(rhoCp)
{}


Foam::scalar Foam::bedReport::fluidEnergy
(
    const volScalarField& alpha,
    const volScalarField& T
) const
{
    return rhoCp_*gSum(mesh_.V()*alpha.primitiveField()*T.primitiveField());
}


void Foam::bedReport::addBoundaryFluxes
(
    const surfaceScalarField& alphaPhi,
    const surfaceScalarField& alphaDT,
    const volScalarField& T,
    scalar dt
)
{
    scalar in = 0, walls = 0;
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        if (Tp.coupled()) continue;
        const scalarField& phip = alphaPhi.boundaryField()[patchi];
        const scalarField& Dp = alphaDT.boundaryField()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        const scalar patchIn = sum(-phip*Tp + Dp*Tp.snGrad()*magSf);
        in += patchIn;
        if (isA<wallFvPatch>(mesh_.boundary()[patchi])) walls += mag(patchIn);
    }
    energyIn_ += rhoCp_*returnReduce(in, sumOp<scalar>())*dt;
    wallConvection_ += rhoCp_*returnReduce(walls, sumOp<scalar>())*dt;
}


void Foam::bedReport::update(const thermalDEMCloud& cloud, const volScalarField* T)
{
    const auto s = cloud.statistics();
    const scalar Ef = T ? fluidEnergy(cloud.alpha(), *T) : 0;
    if (!started_)
    {
        // the state before the first step: stored energies at the start time
        started_ = true;
        fluid0_ = Ef;
        particles0_ = s.storedHeat;
        wallHeat0_ = s.wallHeat;
        lastRowTime_ = mesh_.time().value();
        return;
    }
    rowValues& r = now_;
    r.time = mesh_.time().value();
    r.Tmean = s.Tmean;
    r.Tmin = s.Tmin;
    r.Tmax = s.Tmax;
    r.porosity = s.porosity;
    r.h = s.h;
    r.Re = s.Re;
    r.conv = cloud.heatToParticles();
    r.wall = s.wallHeat - wallHeat0_;
    r.dFluid = Ef - fluid0_;
    r.dParticles = s.storedHeat - particles0_;
    const auto out = cloud.escaped();
    r.nParticles = cloud.nGlobalParticles();
    r.nEscaped = out.n;
    r.escapedMass = out.mass;
    r.escapedHeat = out.heat;
    const auto in = cloud.injected();
    r.nInjected = in.n;
    r.injectedMass = in.mass;
    r.injectedHeat = in.heat;
    r.escapedMomentum = out.momentum;
    r.injectedMomentum = in.momentum;
    r.residual =
        (energyIn_ + r.wall - r.escapedHeat + r.injectedHeat) - (r.dFluid + r.dParticles);
    scale_ = max
    (
        scale_,
        max
        (
            mag(r.dFluid) + mag(r.dParticles),
            mag(energyIn_) + mag(r.wall) + r.escapedHeat + r.injectedHeat
        )
    );
    relativeResidual = scale_ > VSMALL ? r.residual/scale_ : 0;
    hasRow_ = true;
}


void Foam::bedReport::writeHeader(Ostream& os) const
{
    os  << "# thermalDEM bed statistics, SI units (T in K); Q_conv and Q_wallCond are"
        << " averaged since the row before (or the start)" << nl
        << "# time Tp_mean Tp_min Tp_max porosity h_mean Re_mean"
        << " Q_conv[W] Q_wallCond[W] E_in[J] E_fluid[J] E_particles[J]"
        << " residual[J] relResidual N_particles N_escaped M_escaped[kg] E_escaped[J]"
        << " N_injected M_injected[kg] E_injected[J]"
        << " Px_escaped[kg.m/s] Py_escaped[kg.m/s] Pz_escaped[kg.m/s] Px_injected[kg.m/s]"
        << " Py_injected[kg.m/s] Pz_injected[kg.m/s]"
        << nl
        << "# start: E_fluid " << fluid0_ << " E_particles " << particles0_ << nl;
}


void Foam::bedReport::writeRow(Ostream& os) const
{
    const rowValues& r = now_;
    const scalar span = r.time - lastRowTime_;
    const scalar Qconv = span > 0 ? (r.conv - lastRowConv_)/span : 0;
    const scalar Qwall = span > 0 ? (r.wall - lastRowWall_)/span : 0;
    lastRowTime_ = r.time;
    lastRowConv_ = r.conv;
    lastRowWall_ = r.wall;
    os  << r.time << ' ' << r.Tmean << ' ' << r.Tmin << ' ' << r.Tmax << ' '
        << r.porosity << ' ' << r.h << ' ' << r.Re << ' ' << Qconv << ' ' << Qwall << ' '
        << energyIn_ << ' ' << r.dFluid << ' ' << r.dParticles << ' ' << r.residual << ' '
        << relativeResidual << ' ' << r.nParticles << ' ' << r.nEscaped << ' ' << r.escapedMass
        << ' ' << r.escapedHeat << ' ' << r.nInjected << ' ' << r.injectedMass << ' '
        << r.injectedHeat;
    for (const vector& P : {r.escapedMomentum, r.injectedMomentum})
    {
        os << ' ' << P.x() << ' ' << P.y() << ' ' << P.z();
    }
    os << endl;
}


void Foam::bedReport::printBudget(const thermalDEMCloud& cloud, Ostream& os)
{
    if (!cloud.active()) return;
    const auto b = cloud.budget();
    struct row { const char* name; scalar heat; const char* advice; };
    const row rows[] =
    {
        {"particle-fluid convection", b.convection, nullptr},
        {"particle-particle conduction", b.conduction,
         b.conductionOn ? "conduction no (thermalDEMProperties) saves its share of the DEM"
                          " phase" : nullptr},
        {"particle-wall conduction", b.wallConduction,
         "thermal adiabatic on the walls in thermalDEMProperties"},
        {"fluid-wall convection", wallConvection_,
         "zeroGradient T on the wall patches"}
    };
    scalar total = 0;
    for (const row& r : rows) total += r.heat;
    os  << nl << "thermalDEM: heat carried by each mechanism (model no more than the scene"
        << " needs)" << nl
        << "    mechanism                      heat [J]      share" << nl;
    for (const row& r : rows)
    {
        char line[120];
        snprintf(line, sizeof line, "    %-28s %12.5g  %7s %%", r.name, r.heat,
                 phaseClock::percent(total > 0 ? 100*r.heat/total : 0.0).c_str());
        os << line << nl;
    }
    const phaseClock& clock = cloud.clock();
    scalar seconds = 0;
    for (int p = 0; p < phaseClock::nPhases; ++p) seconds += clock.seconds(phaseClock::phase(p));
    if (seconds > 0)
    {
        char line[200];
        snprintf(line, sizeof line,
            "    run time: exchange coefficients (convection, drag) %s %%, DEM (contacts,"
            " conduction, walls) %s %%, fluid solve (with fluid-wall convection) %s %%",
            phaseClock::percent(100*clock.seconds(phaseClock::exchange)/seconds).c_str(),
            phaseClock::percent(100*clock.seconds(phaseClock::DEM)/seconds).c_str(),
            phaseClock::percent(100*clock.seconds(phaseClock::fluid)/seconds).c_str());
        os << line << nl;
    }
    for (const row& r : rows)
    {
        if (r.advice && total > 0 && r.heat > 0 && r.heat < 0.01*total)
        {
            os  << "    advice: " << r.name << " carries under 1 % of the heat ("
                << phaseClock::percent(100*r.heat/total).c_str() << " %): " << r.advice << nl;
        }
    }
    os << endl;
}
