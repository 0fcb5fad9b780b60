/*---------------------------------------------------------------------------*\
Class
    Foam::wallNusseltTemperatureFvPatchScalarField

Group
    thermalDEMFoam boundary conditions

Description
    Fluid-to-wall convection of the column, for the fluid temperature T of thermalDEMFoam:

        -kappaEff dT/dn = h_w (T - Twall)      (n: outward normal; heat from fluid to wall)

    with the seed's wall Nusselt number (after Laguerre, Amara & Flick 2006), from
    libthermalDEM (thermalDEM::exchange::wallHeatTransferCoefficient):

        Nu_w = a Re_D^b Pr^c,   Re_D = Uref D / nu,   Pr = nu rho Cp / kappa,
        h_w  = Nu_w kappa / D.

    A mixed condition: refValue = Twall, refGradient = 0,
        valueFraction = h_w / (h_w + kappaEff deltaCoeffs),
    so the heat flux through a face is  q = (Twall - T_cell) / (1/h_w + 1/(kappaEff deltaCoeffs)):
    h_w in series with the conduction across the half cell next to the wall, which tends to
    h_w (Twall - T_cell) as the mesh is refined.

    kappaEff is the wall-face conductivity the solver's energy equation uses there (TEqn.H:
    rho Cp alphaf (kappa/(rho Cp) + nut/Prt)), so that the flux the equation sees is the one
    above: kappaEff = alpha_w (kappa + rho Cp nut_w/Prt), with alpha_w the boundary value of the
    registered fluid fraction "alpha" (1 if there is none) and nut_w that of the registered
    "nut" (0 if there is none; Prt from transportProperties, 0.85 by default).

    Reference velocity of Re_D (the correlation's u_f, the column's mean superficial velocity):
    - keyword Uref [m/s], if given: that value;
    - otherwise the magnitude of the volume-weighted mean of alpha U over the whole mesh,
          Uref = | sum_cells alpha U V | / sum_cells V,
      (U is the interstitial velocity, alpha U the superficial one). For a straight column
      of constant cross-section this is, by continuity, the superficial velocity Q/A_cross
      whatever the axis direction; recirculation does not inflate it (|U| would), it costs one
      pass over the cells per time step, and it is the same on every processor. It is a
      column-global number, not a local one: a freeboard or inlet section inside the mesh
      enters the mean. Give Uref explicitly when that is not what is wanted.
    Uref = 0 gives Nu_w = 0, an adiabatic wall (the correlation has no natural-convection
    limit).

    Fluid properties are read, at every evaluation, from the registered dictionary
    "transportProperties" (constant/transportProperties, which the solver's
    singlePhaseTransportModel registers): nu [m2/s], rho [kg/m3], Cp [J/kg/K], kappa [W/m/K],
    plain numbers or with dimensions; optional Prt.

Usage
    \table
        Property  | Description                                   | Required | Default
        Twall     | wall temperature [K]                           | yes      |
        b         | exponent of Re_D (0.53 seed, 0.42 alternative) | yes      |
        D         | column hydraulic diameter [m]                  | no       | 0.051
        a         | prefactor                                      | no       | 1.56
        c         | exponent of Pr                                 | no       | 0.33
        Uref      | reference (superficial) velocity [m/s]         | no       | mean of alpha U
        U         | name of the velocity field                     | no       | U
        alpha     | name of the fluid fraction field               | no       | alpha
        value     | initial face values                            | no       | Twall
    \endtable

    Example:
    \verbatim
    walls
    {
        type    wallNusseltTemperature;
        Twall   298.15;
        D       0.051;
        a       1.56;
        b       0.53;
        c       0.33;
        value   uniform 298.15;
    }
    \endverbatim

    b is required on purpose: the seed prints 0.53, a transcription of the same paper gives
    0.42, and which one a case uses must be visible in its dictionary.
    Defaults that are used are logged once, at construction.

SourceFiles
    wallNusseltTemperatureFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef wallNusseltTemperatureFvPatchScalarField_H
#define wallNusseltTemperatureFvPatchScalarField_H

#include "mixedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class wallNusseltTemperatureFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private data

        //- Wall temperature [K]
        scalar Twall_;

        //- Column hydraulic diameter [m]
        scalar D_;

        //- Nu_w = a Re_D^b Pr^c
        scalar a_;
        scalar b_;
        scalar c_;

        //- Reference velocity [m/s]; < 0: computed from alpha U
        scalar Uref_;

        //- Names of the velocity and fluid-fraction fields
        word UName_;
        word alphaName_;

        //- The last h_w [W/m2/K], Re_D and Nu_w (for the log and for write)
        scalar h_;
        scalar ReD_;
        scalar Nu_;

        //- Has the first evaluation been logged
        bool logged_;


    // Private Member Functions

        //- Check the coefficients; FatalIOError against dict naming keyword and value
        void checkCoeffs(const dictionary& dict) const;

        //- The reference velocity of Re_D [m/s]
        scalar referenceVelocity() const;


public:

    //- Runtime type information
    TypeName("wallNusseltTemperature");


    // Constructors

        //- Construct from patch and internal field
        wallNusseltTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        wallNusseltTemperatureFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        wallNusseltTemperatureFvPatchScalarField
        (
            const wallNusseltTemperatureFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        wallNusseltTemperatureFvPatchScalarField
        (
            const wallNusseltTemperatureFvPatchScalarField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new wallNusseltTemperatureFvPatchScalarField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        wallNusseltTemperatureFvPatchScalarField
        (
            const wallNusseltTemperatureFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new wallNusseltTemperatureFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- The last wall heat transfer coefficient h_w [W/m2/K]
        scalar h() const
        {
            return h_;
        }

        //- Update the coefficients (valueFraction from h_w)
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
