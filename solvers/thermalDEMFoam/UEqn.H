// UEqn.H: momentum predictor of the volume-averaged fluid (model A, see README)
//     d(alpha U)/dt + div(alphaPhi U) - div(alpha nuEff grad U ...)
//         = -alpha grad p + (Fd - Kd U)/rho
// Reads:  U, p, alpha, alphaPhi, rhoF, turbulence, fvOptions, pimple,
//         cloud.Kd() (implicit drag coefficient), cloud.Fd() (explicit drag)
// Makes:  tUEqn (the momentum matrix, used by pEqn.H); solves for U if momentumPredictor

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  + turbulence->divDevRhoReff(U)
 ==
    cloud.Fd()/rhoF - fvm::Sp(cloud.Kd()/rhoF, U)
  + fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -alpha*fvc::grad(p));

    fvOptions.correct(U);
}
