#include "bedReport.H"
#include "wallFvPatch.H"

Foam::bedReport::bedReport(const fvMesh& mesh, scalar rhoCp)
:
    mesh_(mesh),
    rhoCp_(rhoCp)
{
    if (Pstream::master())
    {
        const fileName dir =
            mesh.time().globalPath()/"postProcessing"/"thermalDEM"/mesh.time().timeName();
        mkDir(dir);
        os_.reset(new OFstream(dir/"bed.dat"));
        os_().precision(10);
        os_()
            << "# thermalDEM bed statistics, one row per coupling step, SI units (T in K)" << nl
            << "# time Tp_mean Tp_min Tp_max porosity h_mean Re_mean"
            << " Q_conv[W] Q_wallCond[W] E_in[J] E_fluid[J] E_particles[J]"
            << " residual[J] relResidual" << nl;
    }
}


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


void Foam::bedReport::write
(
    const thermalDEMCloud& cloud,
    const volScalarField* T,
    scalar dt
)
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
        if (os_.valid()) os_() << "# start: E_fluid " << Ef << " E_particles " << s.storedHeat
            << nl;
        return;
    }
    const scalar conv = cloud.heatToParticles();
    const scalar wall = s.wallHeat - wallHeat0_;
    const scalar Qconv = dt > 0 ? (conv - lastConv_)/dt : 0;
    const scalar Qwall = dt > 0 ? (wall - lastWall_)/dt : 0;
    lastConv_ = conv;
    lastWall_ = wall;

    const scalar dFluid = Ef - fluid0_;
    const scalar dParticles = s.storedHeat - particles0_;
    const scalar residual = (energyIn_ + wall) - (dFluid + dParticles);
    scale_ = max(scale_, max(mag(dFluid) + mag(dParticles), mag(energyIn_) + mag(wall)));
    relativeResidual = scale_ > VSMALL ? residual/scale_ : 0;

    if (os_.valid())
    {
        os_()
            << mesh_.time().value() << ' ' << s.Tmean << ' ' << s.Tmin << ' ' << s.Tmax << ' '
            << s.porosity << ' ' << s.h << ' ' << s.Re << ' ' << Qconv << ' ' << Qwall << ' '
            << energyIn_ << ' ' << dFluid << ' ' << dParticles << ' ' << residual << ' '
            << relativeResidual << endl;
    }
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
