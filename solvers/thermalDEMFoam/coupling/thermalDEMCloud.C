#include "thermalDEMCloud.H"
#include "IFstream.H"
#include "cloudIO.H"
#include "demWalls.H"
#include "particleSources.H"
#include "parallel/ranks.H"

#include "wallFvPatch.H"


namespace
{

// A field of the cloud at the current time, computed (not read), written when it means
// something for this run.
Foam::IOobject fieldIO(const Foam::fvMesh& mesh, const Foam::word& name, bool write)
{
    return Foam::IOobject
    (
        name, mesh.time().timeName(), mesh, Foam::IOobject::NO_READ,
        write ? Foam::IOobject::AUTO_WRITE : Foam::IOobject::NO_WRITE
    );
}


// Fluid fraction on the boundary: zeroGradient on walls (the bed touches them); 1 on inlets
// and outlets, which lie outside the bed, so that a velocity given there is the superficial
// velocity (alphaPhi = phi). Constraint patches (processor, empty) take their own type.
Foam::wordList alphaPatchTypes(const Foam::fvMesh& mesh)
{
    Foam::wordList types(mesh.boundary().size());
    forAll(types, patchi)
    {
        types[patchi] =
            Foam::isA<Foam::wallFvPatch>(mesh.boundary()[patchi])
          ? Foam::zeroGradientFvPatchScalarField::typeName
          : Foam::fixedValueFvPatchScalarField::typeName;
    }
    return types;
}


// Is there a constant/thermalDEMProperties? A file of that name that is not a dictionary
// with its FoamFile header (empty, truncated) stops the run: the DEM is not silently off.
bool hasProperties(const Foam::fvMesh& mesh)
{
    Foam::IOobject io
    (
        "thermalDEMProperties", mesh.time().constant(), mesh, Foam::IOobject::MUST_READ
    );
    if (io.typeHeaderOk<Foam::IOdictionary>(true)) return true;
    const Foam::fileName f = mesh.time().globalPath()/mesh.time().constant()/io.name();
    if (Foam::isFile(f))
    {
        FatalErrorInFunction
            << f.c_str() << " exists but is not a dictionary with a FoamFile header"
            << " (an empty or truncated file?)" << Foam::nl
            << "    Give it its header and entries, or remove it to solve the fluid alone"
            << Foam::nl << Foam::exit(Foam::FatalError);
    }
    return false;
}


// The file's name on the dictionary and its sub-dictionaries ("<file>.particles"), which
// errors print: in parallel the master reads the file and sends it to the other ranks, whose
// sub-dictionaries are then named after the stream ("IOstream.particles")
void nameAfterFile(Foam::dictionary& dict, const Foam::fileName& name)
{
    dict.name() = name;
    for (Foam::entry& e : dict)
    {
        if (e.isDict()) nameAfterFile(e.dict(), Foam::fileName(name + "." + e.keyword()));
    }
}


// A keyword given twice in the file (two kinds, materials, walls or injections of one name)
// stops the run: OpenFOAM's reading merges the two sub-dictionaries, or keeps the last value,
// silently. The file is read again (on the master, which reads it) with duplicates an error.
void refuseDuplicateKeywords(const Foam::IOdictionary& dict)
{
    using namespace Foam;
    if (!Pstream::master()) return;
    // the file the dictionary was read from: the case's own, or (a decomposed case) the
    // undecomposed case's constant/, which the ranks share
    fileName file = dict.localFilePath(dict.type());
    if (file.empty()) file = dict.globalFilePath(dict.type());
    IFstream is(file);
    if (!is.good()) return;
    IOobject header(dict);
    header.readHeader(is);
    const entry::inputMode mode = entry::globalInputMode;
    entry::globalInputMode = entry::inputMode::ERROR;
    const bool throwing = FatalIOError.throwExceptions(true);
    string duplicate;
    try
    {
        dictionary check;
        check.name() = is.name();
        check.read(is);
    }
    catch (const Foam::IOerror& e)
    {
        duplicate = e.message() + " (line " + Foam::name(e.ioStartLineNumber()) + " of "
            + e.ioFileName() + ")";
    }
    FatalIOError.throwExceptions(throwing);
    entry::globalInputMode = mode;
    if (!duplicate.empty())
    {
        FatalIOErrorInFunction(dict)
            << duplicate.c_str() << nl
            << "    Two entries of one name in " << dict.name() << " would be merged (or the last"
            << " kept) silently: give each its own name. To override an included default on"
            << " purpose, put #inputMode merge before the override" << nl << exit(FatalIOError);
    }
}

} // namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::thermalDEMCloud::thermalDEMCloud
(
    const volVectorField& U,
    const volScalarField& p,
    const volScalarField* T,
    const fluidProperties& fluid,
    const uniformDimensionedVectorField& g
)
:
    mesh_(U.mesh()),
    U_(U),
    pKinematic_(p),
    T_(T),
    fluid_(fluid),
    g_(g.value()),
    active_(hasProperties(mesh_)),
    alpha_
    (
        fieldIO(mesh_, "alpha", active_), mesh_, dimensionedScalar("one", dimless, 1),
        alphaPatchTypes(U.mesh())
    ),
    Kd_
    (
        fieldIO(mesh_, "dragCoefficient", active_), mesh_,
        dimensionedScalar(dimDensity/dimTime, Zero), zeroGradientFvPatchScalarField::typeName
    ),
    Fd_
    (
        fieldIO(mesh_, "dragSource", active_), mesh_,
        dimensionedVector(dimForce/dimVolume, Zero), zeroGradientFvPatchVectorField::typeName
    ),
    KT_
    (
        fieldIO(mesh_, "heatExchangeCoefficient", active_ && T_), mesh_,
        dimensionedScalar(dimPower/dimVolume/dimTemperature, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    KTTp_
    (
        fieldIO(mesh_, "particleHeatSource", active_ && T_), mesh_,
        dimensionedScalar(dimPower/dimVolume, Zero), zeroGradientFvPatchScalarField::typeName
    )
{
    if (!active_)
    {
        Info<< "thermalDEM: no constant/thermalDEMProperties, no particles:"
            << " the fluid is solved alone (alpha = 1)" << nl << endl;
        return;
    }

    dict_.reset
    (
        new IOdictionary
        (
            IOobject
            (
                "thermalDEMProperties", mesh_.time().constant(), mesh_,
                IOobject::MUST_READ, IOobject::NO_WRITE
            )
        )
    );
    refuseDuplicateKeywords(dict_());
    nameAfterFile(dict_(), mesh_.time().globalPath()/mesh_.time().constant()/dict_->name());
    // Every input error the library finds while the cloud is set up (a model coefficient out
    // of range, a particle or material value it cannot take) stops here, naming the file
    try
    {
        locator_.reset(new particleLocator(mesh_));
        escape_.reset(new particleEscape(mesh_, dict_(), *locator_));
        settings_ = readCloudSettings(dict_(), g_);
        couplingLimit_.reset
        (
            new couplingLimit(settings_.collectiveResponse, settings_.allowUnstableCoupling)
        );
        steps_.reset(new stepChoice(settings_.demStep));
        adjustTimeStep_ = mesh_.time().controlDict().getOrDefault<bool>("adjustTimeStep", false);
        buildSystem();
        registered_.reset
        (
            new registeredCloud(settings_.cloudName, alpha_, U_, *sys_, values_.cell)
        );
        setStepLimit();
        // with adjustTimeStep the solver chooses the first step (chooseDeltaT)
        if (!adjustTimeStep_) checkSubSteps(mesh_.time().deltaTValue());
        if (stop_.requested()) return;

        // Initial state: void fraction and coefficients for the first step
        locate();
        if (stop_.requested()) return;
        voidFraction();
        if (stop_.requested()) return;

        // The coupling limit of the initial state: a step above it is refused before the
        // first step, and an adjustable step is capped from the first (the coefficients computed
        // here are computed again by the first step's prepare()); computed for a frozen bed
        // too, so that the exchange laws' checks of their inputs come before the first step
        const auto& P = sys_->view();
        const scalar dt = mesh_.time().deltaTValue();
        exchange_->coefficients(P, sys_->coupling(), cellMap_->atParticles(U_, P.nOwned), values_, dt);
        if (!settings_.frozen)
        {
            couplingLimit_->assess(P, values_.eps);
            if (!adjustTimeStep_) couplingLimit_->check(dt, sys_->settings().dt, stop_, dict_());
            if (stop_.requested()) return;
        }

        // A restart continues the coupling where it stopped: the fluid fraction the last step
        // used (the old time of the next) and the drag impulses it deposited
        if (cloudIO::readIfPresent(alpha_)) restartChecks::requireFluidFraction(alpha_);
        cloudIO::readIfPresent(Fd_);
        // The old time must exist before the first step: created only there, by prepare()'s
        // oldTime(), it is left marked with the start's time index, and the void fraction's
        // correctBoundaryConditions() then stores the new alpha as the old one: after a
        // restart d(alpha)/dt of the first step was 0 (not bit for bit), and particles
        // injected in the first step displaced no fluid
        alpha_.oldTime();
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(dict_()) << err.what() << nl << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Set-up  * * * * * * * * * * * * * * * * * //

void Foam::thermalDEMCloud::buildSystem()
{
    const dictionary& d = dict_();
    thermalDEM::DEMSettings s = settings_.dem;
    s.log = [](const std::string& line) { Info<< "thermalDEM: " << line.c_str() << nl; };
    // ghosts follow their owners every sub-step (nothing to do on one rank); the ranks
    // rebuild their lists at the same sub-steps
    s.afterDrift = [this](bool rebuildHere)
    {
        fault_.check(mesh_.time().value());
        return halo_->refresh(rebuildHere);
    };

    // An estimated impact speed (maxImpactSpeed 0) is the estimate of the run's start, kept
    // over restarts: estimated again from the particles of a later time it would differ, and
    // with it the DEM step of demDeltaT auto (a restart would not continue the run exactly)
    if (!(s.maxImpactSpeed > 0))
    {
        const scalar v = cloudIO::writtenImpactSpeed(mesh_, settings_.cloudName);
        if (v > 0)
        {
            s.keptImpactSpeed = v;
            Info<< "thermalDEM: maxImpactSpeed 0 (estimated): " << v << " m/s on the master,"
                << " the impact speed of the run that wrote t = " << mesh_.time().timeName()
                << ", kept (raised by a faster injection, if any)" << nl;
        }
    }

    try
    {
        sys_.reset(new thermalDEM::System(settings_.materials, s));
        const auto& own = settings_.particleVoidFraction;
        halo_.reset(new halo(mesh_, *sys_, g_, own.REV ? own.radius : 0, clock_));
        migration_.reset(new migration(mesh_, *sys_, *halo_, *locator_, clock_));
        cellMap_.reset(new particleCellMap(mesh_, *locator_, *halo_, settings_.mapping, own));
        exchange_.reset(new fluidParticleExchange(fluid_, settings_.exchange, g_, T_ != nullptr));

        addDEMWalls(mesh_, d, *sys_);
        kinds_ = readParticleKinds(d, *sys_);
        injection_.reset
        (
            new particleInjection
            (
                mesh_, d, kinds_, *sys_, *locator_,
                cloudIO::writtenInjection(mesh_, settings_.cloudName)
            )
        );
        const wordList injected = injectedKinds(d);
        if (settings_.frozen && injection_->any())
        {
            FatalIOErrorInFunction(d.subDict("injection"))
                << "injection is given but particles {} has frozen yes: a frozen bed does not"
                << " move, so injected particles would hang where they enter" << nl
                << "    Remove injection, or set frozen no" << nl << exit(FatalIOError);
        }
        const autoPtr<cloudIO::restartState> restart =
            addParticles(mesh_, kinds_, injected, settings_.cloudName, *locator_, *sys_);
        // the stability report and the skin cover the sizes that may be injected
        forAll(kinds_, k)
        {
            if (!injected.found(kinds_[k].name)) continue;
            sys_->expectParticles
            (
                kinds_[k].material, 0.5*kinds_[k].size.smallest(), 0.5*kinds_[k].size.largest(),
                injection_->impactSpeed(k, g_)
            );
        }
        injection_->setUp();
        // the ghost layer is as wide as the largest particle of any kind needs, injected too
        halo_->setUp(0.5*largestDiameter(kinds_));
        migration_->setUp();
        halo_->exchange();
        sys_->initialise();
        if (restart.valid())
        {
            cloudIO::restore(restart(), *sys_);
            halo_->syncRestartHistory();
        }
    }
    catch (const std::exception& err)
    {
        FatalIOErrorInFunction(d) << err.what() << nl << exit(FatalIOError);
    }

    const auto& P = sys_->view();
    values_.cell.assign(P.size(), -1);
    Info<< "thermalDEM: " << nGlobalParticles() << " particles (all ranks), "
        << label(sys_->planes().size()) << " plane walls, " << label(sys_->meshes().size())
        << " triangle-mesh walls" << nl << endl;
}


void Foam::thermalDEMCloud::setStepLimit()
{
    // the same limit on every rank: the smallest, named by the rank that has it
    const thermalDEM::StabilityReport& r = sys_->stability();
    const scalar limit = returnReduce(scalar(r.dtLimit), minOp<scalar>());
    static const wordList bounds({"contact", "Rayleigh", "thermal"});
    label which = r.dtLimit == limit ? bounds.find(word(r.bound)) : bounds.size();
    if (which < 0) which = bounds.size();
    reduce(which, minOp<label>());
    steps_->setLimit(limit, which < bounds.size() ? bounds[which] : word("none"));
}


void Foam::thermalDEMCloud::checkSubSteps(scalar dt)
{
    const chosenSteps c = steps_->forDeltaT(dt, cfdBound_);
    if (c.n == 0)
    {
        const scalar demDt = c.dem;
        stop_.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "the CFD deltaT " << dt << " is not a whole multiple of demDeltaT "
                << demDt << " (ratio " << dt/demDt << ")" << nl
                << "    Set system/controlDict deltaT to n*demDeltaT, or adjustTimeStep yes"
                << " (the step is then rounded to whole DEM steps), or demSubSteps. ";
        }, &dict_());
        return;
    }
    nSubSteps_ = c.n;
    if (c.dem != sys_->settings().dt)
    {
        // each rank checks its own particles; a refusal on any stops every rank
        std::string what;
        try
        {
            sys_->setTimeStep(c.dem);
        }
        catch (const std::exception& err)
        {
            what = std::string(": ") + err.what();
        }
        if (returnReduce(!what.empty(), orOp<bool>()))
        {
            if (what.empty()) what = " by the stability advisor of another rank";
            stop_.request(FUNCTION_NAME, [=](Ostream& os)
            {
                os  << "the DEM step " << c.dem << " = CFD step " << dt << " / " << c.n
                    << " is refused" << what.c_str() << nl
                    << "    Use more demSubSteps, a smaller deltaT or maxDeltaT. ";
            }, &dict_());
            return;
        }
    }
    steps_->log(c, Info);
}


Foam::scalar Foam::thermalDEMCloud::chooseDeltaT(scalar courant, scalar maxDeltaT)
{
    const chosenSteps c = steps_->adjust(courant, maxDeltaT, maxCouplingDeltaT());
    cfdBound_ = c.cfdBound;
    return c.cfd;
}


Foam::scalar Foam::thermalDEMCloud::maxCouplingDeltaT() const
{
    return couplingLimit_ ? couplingLimit_->maxDeltaT() : GREAT;
}


// * * * * * * * * * * * * * * Coupling phases  * * * * * * * * * * * * * * //

void Foam::thermalDEMCloud::inject(scalar dt)
{
    if (!injection_->any()) return;
    clock_.start(phaseClock::locate);
    const particleInjection::broughtIn in = injection_->run(values_, mesh_.time().value(), dt);
    clock_.stop();
    if (in.n)
    {
        migration_->added(in.n);
        clock_.start(phaseClock::DEM);
        halo_->exchange();
        clock_.stop();
    }
}


void Foam::thermalDEMCloud::locate()
{
    clock_.start(phaseClock::locate);
    const particleLocator::outside out = locator_->locate(sys_->view(), values_.cell);
    clock_.stop();

    // collective: every rank writes its state and stops together (a rank stopping alone
    // would leave the others waiting in the next exchange)
    const label nOutsideAll = returnReduce(out.n, sumOp<label>());
    if (nOutsideAll)
    {
        const word t = mesh_.time().timeName();
        const std::string ids = out.firstIds + ranks::onThisRank();
        stop_.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << nOutsideAll << " particles are outside the mesh at t = " << t
                << " (first ids:" << ids.c_str() << ")." << nl
                << "    If they may leave through an open boundary, name it in"
                << " thermalDEMProperties: escapePatches (<patch>);" << nl << "    ";
        });
    }
}


void Foam::thermalDEMCloud::voidFraction()
{
    clock_.start(phaseClock::voidFraction);
    const particleCellMap::lowest low = cellMap_->voidFraction
    (
        sys_->view(), values_.cell, settings_.alphaMin, alpha_, values_.eps
    );
    clock_.stop();

    const scalar lowest = returnReduce(low.alpha, minOp<scalar>());   // collective
    if (lowest < settings_.alphaMin)
    {
        const point at = low.cell >= 0 ? mesh_.C()[low.cell] : point::zero;
        const scalar alphaMin = settings_.alphaMin;
        const word t = mesh_.time().timeName();
        const std::string remedy = settings_.mappingName == "divided"
          ? "Use larger cells (cells several particle diameters wide), or a lower alphaMin"
            " if the packing is real. "
          : "Use larger cells or cellVoidFraction divided. ";
        stop_.request(FUNCTION_NAME, [=](Ostream& os)
        {
            os  << "fluid fraction " << lowest << " (on this rank " << low.alpha << " in cell "
                << low.cell << " at " << at << ") is below alphaMin " << alphaMin
                << " (constant/thermalDEMProperties) at t = " << t << nl
                << "    " << remedy.c_str();
        });
    }
}


void Foam::thermalDEMCloud::exchangeCoefficients(scalar dt)
{
    const auto& P = sys_->view();
    clock_.start(phaseClock::exchange);
    const std::vector<vector> Uf = cellMap_->atParticles(U_, P.nOwned);
    exchange_->coefficients(P, sys_->coupling(), Uf, values_, dt);
    clock_.stop();

    clock_.start(phaseClock::deposit);
    exchange_->depositCoefficients(*cellMap_, P, values_.G, U_, Kd_, Fd_, KT_, KTTp_);
    clock_.stop();
}


void Foam::thermalDEMCloud::interpolate(scalar dt)
{
    clock_.start(phaseClock::interpolate);
    const std::size_t n = sys_->view().nOwned;
    const volVectorField gradp(fvc::grad(pKinematic_));
    const std::vector<vector> Uf = cellMap_->atParticles(U_, n);
    const std::vector<vector> gradpf = cellMap_->atParticles(gradp, n);
    const std::vector<scalar> Tf =
        T_ ? cellMap_->atParticles(*T_, n) : std::vector<scalar>(n, 0);
    exchange_->particleLoads
    (
        sys_->view(), sys_->coupling(), Uf, gradpf, Tf, values_.G, dt, report_.heatToParticles()
    );
    clock_.stop();
}


std::vector<thermalDEM::Vec3> Foam::thermalDEMCloud::moveParticles(scalar dt)
{
    clock_.start(phaseClock::DEM);
    if (!settings_.frozen)
    {
        if (settings_.collectiveResponse)
        {
            // the fluid follows each cell's collective motion at every DEM step
            const std::size_t n = sys_->view().nOwned;
            std::vector<long> group(values_.cell.begin(), values_.cell.begin() + n);
            std::vector<double> r(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                r[i] = (1 - values_.eps[i])/values_.eps[i];
            }
            sys_->beginCollectiveResponse(std::move(group), std::move(r));
        }
        sys_->run(nSubSteps_);
        sys_->endCollectiveResponse();
    }
    else
    {
        sys_->holdStep(dt);
    }
    std::vector<thermalDEM::Vec3> impulse = sys_->takeFluidExchange().impulse;
    clock_.stop();
    report_.addStep(*sys_, dt);
    return impulse;
}


template<class Phase>
void Foam::thermalDEMCloud::guarded(const char* phase, Phase&& run)
{
    try
    {
        run();
    }
    catch (const std::exception& err)
    {
        const std::string what = err.what();
        const word t = mesh_.time().timeName();
        if (Pstream::parRun())
        {
            FatalErrorIn(phase)
                << "the library stopped the step to t = " << t << " on rank "
                << Pstream::myProcNo() << ": " << what.c_str() << nl
                << "    The ranks cannot write together after an error on one of them"
                << " (the others wait in an exchange): the last written time holds the state."
                << nl << exit(FatalError);
        }
        stop_.request(phase, [=](Ostream& os)
        {
            os  << "the library stopped the step to t = " << t << ": " << what.c_str() << nl
                << "    The particles are written as the error left them. ";
        });
    }
}


void Foam::thermalDEMCloud::prepare(scalar dt)
{
    if (!active_) return;
    guarded("thermalDEMCloud::prepare", [&]() { prepareStep(dt); });
}


void Foam::thermalDEMCloud::evolve(scalar dt)
{
    if (!active_) return;
    guarded("thermalDEMCloud::evolve", [&]() { evolveStep(dt); });
}


void Foam::thermalDEMCloud::prepareStep(scalar dt)
{
    // keep the fluid fraction of the last step as the old time of this one (d(alpha)/dt)
    alpha_.oldTime();
    inject(dt);
    locate();
    if (stop_.requested()) return;
    voidFraction();
    if (stop_.requested()) return;
    exchangeCoefficients(dt);
    if (!settings_.frozen)
    {
        couplingLimit_->assess(sys_->view(), values_.eps);
        couplingLimit_->check(dt, sys_->settings().dt, stop_, dict_());
    }
}


void Foam::thermalDEMCloud::evolveStep(scalar dt)
{
    checkSubSteps(dt);
    if (stop_.requested()) return;

    interpolate(dt);
    const std::vector<thermalDEM::Vec3> impulse = moveParticles(dt);

    clock_.start(phaseClock::deposit);
    fluidParticleExchange::depositImpulses(*cellMap_, impulse, sys_->view().nOwned, dt, Fd_);
    clock_.stop();

    // the particles that left through an escape patch are taken out; those that left this
    // rank's cells move to their new one; the ghost layer follows (both do nothing on one
    // rank); a frozen bed does not move
    if (!settings_.frozen && escape_->any())
    {
        const particleEscape::carriedOut out = escape_->run(*sys_, values_);
        migration_->removed(out.n);
        if (out.n)
        {
            Info<< "thermalDEM: " << out.n << " particle(s) left through escapePatches at t = "
                << mesh_.time().timeName() << " (" << escape_->total().n << " in all, "
                << nGlobalParticles() << " left)" << nl;
        }
    }
    if (!settings_.frozen)
    {
        clock_.start(phaseClock::DEM);
        migration_->run(values_, stop_);
        if (!stop_.requested()) halo_->exchange();
        clock_.stop();
        if (stop_.requested()) return;
    }
    report_.warnRadiation(*sys_, T_, mesh_.time());
}


void Foam::thermalDEMCloud::writeParticles() const
{
    if (!active_) return;
    cloudIO::writeParticles
    (
        mesh_, settings_.cloudName, kindNames(kinds_), injection_->state(), *sys_, values_.cell
    );
}


// ************************************************************************* //
