#include "bedReport.H"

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
    scalar in = 0;
    forAll(T.boundaryField(), patchi)
    {
        const fvPatchScalarField& Tp = T.boundaryField()[patchi];
        if (Tp.coupled()) continue;
        const scalarField& phip = alphaPhi.boundaryField()[patchi];
        const scalarField& Dp = alphaDT.boundaryField()[patchi];
        const scalarField& magSf = mesh_.magSf().boundaryField()[patchi];
        in += sum(-phip*Tp + Dp*Tp.snGrad()*magSf);
    }
    energyIn_ += rhoCp_*returnReduce(in, sumOp<scalar>())*dt;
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
    const scalar scale = max(mag(dFluid) + mag(dParticles), mag(energyIn_) + mag(wall));
    relativeResidual = scale > VSMALL ? residual/scale : 0;

    if (os_.valid())
    {
        os_()
            << mesh_.time().value() << ' ' << s.Tmean << ' ' << s.Tmin << ' ' << s.Tmax << ' '
            << s.porosity << ' ' << s.h << ' ' << s.Re << ' ' << Qconv << ' ' << Qwall << ' '
            << energyIn_ << ' ' << dFluid << ' ' << dParticles << ' ' << residual << ' '
            << relativeResidual << endl;
    }
}
