// Momentum: viscous Laplacian implicit, transpose part explicit (as the
// stock laminar Stokes model: div(nu dev2(grad U^T)))
const volScalarField nu(viscosity->nu());

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  - fvm::laplacian(nu, U)
  - fvc::div(nu*dev2(T(fvc::grad(U))))
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    solve(UEqn == -fvc::grad(p_rgh));

    fvOptions.correct(U);
}
