#include "wallNusseltTemperatureFvPatchScalarField.H"
#include "addToRunTimeSelectionTable.H"
#include "fvPatchFieldMapper.H"
#include "volFields.H"
#include "IOdictionary.H"
#include "../../turbulentPrandtl.H"

#include "thermalDEM/common/error.hpp"
#include "thermalDEM/exchange/wallConvection.hpp"

#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Defaults of the optional coefficients (the seed's values)
constexpr Foam::scalar defaultD = 0.051;
constexpr Foam::scalar defaultA = 1.56;
constexpr Foam::scalar defaultC = 0.33;

// Read an optional scalar, logging the default when it is used
Foam::scalar readOrDefault
(
    const Foam::dictionary& dict,
    const Foam::word& key,
    const Foam::scalar deflt,
    const Foam::string& who
)
{
    if (dict.found(key))
    {
        return dict.get<Foam::scalar>(key);
    }
    Foam::Info<< "wallNusseltTemperature: " << who.c_str() << ": " << key
        << " not given, using the default " << deflt << Foam::endl;
    return deflt;
}

// A positive property of transportProperties, plain number or with dimensions
Foam::scalar readProperty
(
    const Foam::dictionary& tp,
    const Foam::word& key,
    const Foam::dimensionSet& dims
)
{
    const Foam::scalar v = Foam::dimensionedScalar(key, dims, tp).value();
    if (!(v > 0) || !std::isfinite(v))
    {
        FatalIOErrorInFunction(tp)
            << "wallNusseltTemperature needs " << key << " > 0 in " << tp.name()
            << ", got " << key << " " << v << Foam::nl
            << Foam::exit(Foam::FatalIOError);
    }
    return v;
}

std::string fmt(const double v)
{
    std::ostringstream os;
    os.precision(12);
    os << v;
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::wallNusseltTemperatureFvPatchScalarField::checkCoeffs
(
    const dictionary& dict
) const
{
    auto bad = [&](const char* key, const scalar v, const char* valid)
    {
        FatalIOErrorInFunction(dict)
            << "wallNusseltTemperature on patch " << patch().name() << " of field "
            << internalField().name() << ": " << key << " " << v
            << " is not valid; expected " << valid << nl
            << exit(FatalIOError);
    };
    if (!(D_ > 0) || !std::isfinite(D_)) bad("D", D_, "the column diameter > 0 [m]");
    if (!(a_ > 0) || !std::isfinite(a_)) bad("a", a_, "a > 0");
    if (!(b_ > 0) || !std::isfinite(b_)) bad("b", b_, "b > 0 (0.53 seed, 0.42 alternative)");
    if (!(c_ >= 0) || !std::isfinite(c_)) bad("c", c_, "c >= 0");
    if (!std::isfinite(Twall_)) bad("Twall", Twall_, "a finite wall temperature [K]");
    if (dict.found("Uref") && (!(Uref_ >= 0) || !std::isfinite(Uref_)))
    {
        bad("Uref", Uref_, "Uref >= 0 [m/s]");
    }
}


Foam::scalar
Foam::wallNusseltTemperatureFvPatchScalarField::referenceVelocity() const
{
    if (Uref_ >= 0)
    {
        return Uref_;
    }
    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const volVectorField& U = db().lookupObject<volVectorField>(UName_);
    const scalarField& V = mesh.V().field();
    vector sumAlphaUV(Zero);
    if (db().foundObject<volScalarField>(alphaName_))
    {
        const volScalarField& alpha = db().lookupObject<volScalarField>(alphaName_);
        sumAlphaUV = gSum(alpha.primitiveField()*U.primitiveField()*V);
    }
    else
    {
        sumAlphaUV = gSum(U.primitiveField()*V);
    }
    return mag(sumAlphaUV)/gSum(V);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::wallNusseltTemperatureFvPatchScalarField::wallNusseltTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    Twall_(0),
    D_(defaultD),
    a_(defaultA),
    b_(0.53),
    c_(defaultC),
    Uref_(-1),
    UName_("U"),
    alphaName_("alpha"),
    h_(0),
    ReD_(0),
    Nu_(0),
    logged_(false)
{
    refValue() = 0;
    refGrad() = 0;
    valueFraction() = 0;
}


Foam::wallNusseltTemperatureFvPatchScalarField::wallNusseltTemperatureFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF),
    Twall_(dict.get<scalar>("Twall")),
    D_(0),
    a_(0),
    b_(0),
    c_(0),
    Uref_(dict.getOrDefault<scalar>("Uref", -1)),
    UName_(dict.getOrDefault<word>("U", "U")),
    alphaName_(dict.getOrDefault<word>("alpha", "alpha")),
    h_(0),
    ReD_(0),
    Nu_(0),
    logged_(false)
{
    const string who("patch " + p.name() + " of " + iF.name());
    if (!dict.found("b"))
    {
        FatalIOErrorInFunction(dict)
            << "wallNusseltTemperature on " << who.c_str()
            << ": keyword b (the exponent of Re_D in Nu_w = a Re_D^b Pr^c) is required" << nl
            << "    0.53 as the seed paper prints it, 0.42 as a transcription of the same "
            << "paper (Laguerre et al. 2006) gives it;" << nl
            << "    which one a case uses must be written in its dictionary." << nl
            << exit(FatalIOError);
    }
    b_ = dict.get<scalar>("b");
    D_ = readOrDefault(dict, "D", defaultD, who);
    a_ = readOrDefault(dict, "a", defaultA, who);
    c_ = readOrDefault(dict, "c", defaultC, who);
    checkCoeffs(dict);

    refValue() = Twall_;
    refGrad() = 0;
    valueFraction() = 0;

    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(refValue());
    }

    Info<< "wallNusseltTemperature: " << who.c_str() << ": Twall " << Twall_ << ", D " << D_
        << ", Nu_w = " << a_ << " Re_D^" << b_ << " Pr^" << c_ << ", Uref "
        << (Uref_ >= 0 ? fmt(Uref_) + " m/s (given)"
                       : "|mean of " + alphaName_ + "*" + UName_ + "| (column)").c_str()
        << endl;
}


Foam::wallNusseltTemperatureFvPatchScalarField::wallNusseltTemperatureFvPatchScalarField
(
    const wallNusseltTemperatureFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    Twall_(ptf.Twall_),
    D_(ptf.D_),
    a_(ptf.a_),
    b_(ptf.b_),
    c_(ptf.c_),
    Uref_(ptf.Uref_),
    UName_(ptf.UName_),
    alphaName_(ptf.alphaName_),
    h_(ptf.h_),
    ReD_(ptf.ReD_),
    Nu_(ptf.Nu_),
    logged_(ptf.logged_)
{}


Foam::wallNusseltTemperatureFvPatchScalarField::wallNusseltTemperatureFvPatchScalarField
(
    const wallNusseltTemperatureFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    Twall_(ptf.Twall_),
    D_(ptf.D_),
    a_(ptf.a_),
    b_(ptf.b_),
    c_(ptf.c_),
    Uref_(ptf.Uref_),
    UName_(ptf.UName_),
    alphaName_(ptf.alphaName_),
    h_(ptf.h_),
    ReD_(ptf.ReD_),
    Nu_(ptf.Nu_),
    logged_(ptf.logged_)
{}


Foam::wallNusseltTemperatureFvPatchScalarField::wallNusseltTemperatureFvPatchScalarField
(
    const wallNusseltTemperatureFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    Twall_(ptf.Twall_),
    D_(ptf.D_),
    a_(ptf.a_),
    b_(ptf.b_),
    c_(ptf.c_),
    Uref_(ptf.Uref_),
    UName_(ptf.UName_),
    alphaName_(ptf.alphaName_),
    h_(ptf.h_),
    ReD_(ptf.ReD_),
    Nu_(ptf.Nu_),
    logged_(ptf.logged_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::wallNusseltTemperatureFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    if (!db().foundObject<IOdictionary>("transportProperties"))
    {
        FatalErrorInFunction
            << "wallNusseltTemperature on patch " << patch().name() << " of field "
            << internalField().name() << ": no registered transportProperties dictionary"
            << " (constant/transportProperties: nu, rho, Cp, kappa) to take the fluid's"
            << " properties from" << nl << exit(FatalError);
    }
    const IOdictionary& tp = db().lookupObject<IOdictionary>("transportProperties");
    const scalar nu = readProperty(tp, "nu", dimViscosity);
    const scalar rho = readProperty(tp, "rho", dimDensity);
    const scalar Cp = readProperty(tp, "Cp", dimSpecificHeatCapacity);
    const scalar kappa = readProperty(tp, "kappa", dimPower/dimLength/dimTemperature);
    const scalar Prt = turbulentPrandtl(tp);
    const scalar Pr = nu*rho*Cp/kappa;

    const scalar U = referenceVelocity();
    thermalDEM::exchange::WallNusseltCoeffs coeffs;
    coeffs.a = a_;
    coeffs.b = b_;
    coeffs.c = c_;
    try
    {
        h_ = thermalDEM::exchange::wallHeatTransferCoefficient
        (
            rho, U, D_, rho*nu, kappa, Pr, coeffs
        );
    }
    catch (const thermalDEM::InputError& err)
    {
        FatalErrorInFunction
            << "wallNusseltTemperature on patch " << patch().name() << " of field "
            << internalField().name() << ": " << err.what() << nl << exit(FatalError);
    }
    ReD_ = U*D_/nu;
    Nu_ = h_*D_/kappa;

    // The conductivity of the energy equation at the wall faces (TEqn.H)
    const label patchi = patch().index();
    scalarField kappaEff(patch().size(), kappa);
    if (db().foundObject<volScalarField>("nut"))
    {
        const volScalarField& nut = db().lookupObject<volScalarField>("nut");
        kappaEff += rho*Cp*nut.boundaryField()[patchi]/Prt;
    }
    if (db().foundObject<volScalarField>(alphaName_))
    {
        const volScalarField& alpha = db().lookupObject<volScalarField>(alphaName_);
        kappaEff *= alpha.boundaryField()[patchi];
    }

    refValue() = Twall_;
    refGrad() = 0;
    valueFraction() = h_/(h_ + kappaEff*patch().deltaCoeffs());

    if (!logged_)
    {
        logged_ = true;
        Info<< "wallNusseltTemperature: patch " << patch().name() << " of "
            << internalField().name() << ": Uref " << fmt(U).c_str() << " m/s, Re_D "
            << fmt(ReD_).c_str() << ", Pr " << fmt(Pr).c_str() << ", Nu_w "
            << fmt(Nu_).c_str() << ", h_w " << fmt(h_).c_str() << " W/m2/K" << endl;
    }

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::wallNusseltTemperatureFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("Twall", Twall_);
    os.writeEntry("D", D_);
    os.writeEntry("a", a_);
    os.writeEntry("b", b_);
    os.writeEntry("c", c_);
    if (Uref_ >= 0)
    {
        os.writeEntry("Uref", Uref_);
    }
    os.writeEntryIfDifferent<word>("U", "U", UName_);
    os.writeEntryIfDifferent<word>("alpha", "alpha", alphaName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        wallNusseltTemperatureFvPatchScalarField
    );
}

// ************************************************************************* //
