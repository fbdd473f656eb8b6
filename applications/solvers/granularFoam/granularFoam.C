/*---------------------------------------------------------------------------*\
    granularRheology: the generalized mu(I) rheology of Roy, Luding &
    Weinhart, New J. Phys. 19 (2017) 043014, in OpenFOAM.
-------------------------------------------------------------------------------
Application
    granularFoam

Description
    Transient (pseudo-transient for quasi-static flows) solver for an
    incompressible granular continuum of constant bulk density rho_bulk
    under gravity, with a run-time selected viscosity model (the
    generalizedMuI model of this project, or any stock viscosityModel):

        div(U) = 0
        ddt(U) + div(phi U) - div(nu (grad U + grad U^T))
            = - grad(p_rgh) + S_U

    p_rgh = p/rho_bulk - g.h is the kinematic pressure without its
    hydrostatic part (h measured from hRef, constant/hRef: put hRef at the
    free surface so that p_rgh = 0 there gives p = 0); with a constant
    density gravity enters only through p_rgh. The absolute pressure

        p = rho_bulk (p_rgh + g.h)   [Pa]

    is rebuilt after every pressure corrector, written with the results and
    read by the rheology (pressure p; pressureKind dynamic;). Along-slope
    gravity of a periodic layer (not a potential on a periodic mesh) is an
    fvOption (vectorSemiImplicitSource on U).

    PIMPLE: per outer corrector the momentum equation (viscous Laplacian
    implicit, transpose part explicit), the pressure correctors, then the
    viscosity is updated from the new U and p (the model may relax it in
    log space, nuRelaxation). For quasi-static flows use large time steps,
    3 outer correctors and U relaxed (relaxationFactors { equations
    { "U.*" 0.5; } }); see tutorials/README.md.

    Closed domains: pRefCell/pRefValue (PIMPLE dictionary) fix p [Pa].

    rho_bulk: from generalizedMuICoeffs (rhoBulk or solidFraction
    rho_particle) when the model is generalizedMuI, else the top-level entry
    rhoBulk of constant/transportProperties.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "viscosityModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "generalizedMuI.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient solver for an incompressible granular continuum with a"
        " pressure-dependent viscosity (generalized mu(I) rheology)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            // The nonlinear viscosity from the new U and p
            viscosity->correct();
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
