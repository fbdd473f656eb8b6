/*---------------------------------------------------------------------------*\
Application
    shearBandProfile

Description
    Writes the swirl profile of an axisymmetric (wedge) case as a table of
    CELL values, one row per cell, for the shear-band analysis of the
    split-bottom cell (Roy, Luding & Weinhart 2017, Sec. 6.1):

        r  z  u_phi  omega  [p]  [other fields...]

    with r = sqrt(x^2 + y^2) about the axis (0 0 1) through the origin,
    u_phi = U . e_phi, and omega = u_phi / (2 pi r Omega) (Omega in rev/s, as
    in the paper's omega(r)). Cell values are used on purpose: in a one-cell
    wedge the point-interpolated swirl is lost.

    The table has the column layout `demCore bandfit` reads, so the same erf
    fit omega = A + B erf((r - R_c)/W) runs on DEM and continuum fields.

    With -torque '(patch ...)' it also writes the torque about the axis that
    each driving boundary exerts on the material, from the viscous stress
        tau = rho_bulk nu twoSymm(grad U)
    at the faces (grad U on a patch: cell tangential derivatives with the
    face-normal derivative snGrad, as fvc::grad gives; nu: the field the
    viscosity model writes): T = sum_f (x_f x (tau_f . S_f)) . e_z. The
    pressure gives no torque about the axis. The angular momentum carried
    out through the other open patches (the free top) is written too, as
    rows outflow:<patch>, and "balance" = total - outflow, which vanishes
    in a steady state. The wedge's value is scaled to
    the full cell by 2 pi / (wedge angle), the angle measured between the
    two wedge patches. rho_bulk: -rhoBulk, else generalizedMuICoeffs of
    constant/transportProperties (rhoBulk, or solidFraction rho_particle).

Usage
    shearBandProfile -Omega 0.01 [-fields '(I mu Bo)'] [-time ..] [-latestTime]
        [-torque '(outerWall bottomRotating)' [-rhoBulk 1200]]

    Output: postProcessing/shearBandProfile/<time>/cells.csv (and torque.csv)

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "timeSelector.H"
#include "wedgePolyPatch.H"
#include "wedgeFvPatch.H"
#include "emptyFvPatch.H"

#include "flowAnalysis.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// Opening angle of the axisymmetric wedge [rad], from its two wedge patches
static scalar wedgeOpeningAngle(const fvMesh& mesh)
{
    DynamicList<vector> normals;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<wedgePolyPatch>(pp))
        {
            normals.append(refCast<const wedgePolyPatch>(pp).n());
        }
    }
    if (normals.size() != 2)
    {
        FatalErrorInFunction
            << "-torque needs an axisymmetric wedge mesh with two wedge"
            << " patches; found " << normals.size() << exit(FatalError);
    }
    // outward normals of the two planes: the opening is pi minus their angle
    return constant::mathematical::pi
         - Foam::acos(max(-1.0, min(1.0, normals[0] & normals[1])));
}

static scalar bulkDensity(const Time& runTime, const argList& args)
{
    scalar rhoBulk = 0;
    if (args.readIfPresent("rhoBulk", rhoBulk))
    {
        return rhoBulk;
    }
    IOdictionary transportProperties
    (
        IOobject
        (
            "transportProperties", runTime.constant(), runTime,
            IOobject::MUST_READ, IOobject::NO_WRITE
        )
    );
    const dictionary& coeffs =
        transportProperties.subDict("generalizedMuICoeffs");
    if (coeffs.readIfPresent("rhoBulk", rhoBulk))
    {
        return rhoBulk;
    }
    return coeffs.get<scalar>("solidFraction")*coeffs.get<scalar>("rho_particle");
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Write r, z, u_phi, omega = u_phi/(2 pi r Omega) and chosen fields of"
        " every cell (cell values) to postProcessing/shearBandProfile/<time>/"
        "cells.csv"
    );
    timeSelector::addOptions();
    argList::addOption
    (
        "Omega", "scalar", "rotation rate of the driving walls [rev/s]"
    );
    argList::addOption
    (
        "torque", "wordList",
        "patches whose torque about the axis to write (needs the nu field)"
    );
    argList::addOption
    (
        "rhoBulk", "scalar",
        "bulk density [kg/m^3] of the torque (default: transportProperties)"
    );
    argList::addOption
    (
        "fields", "wordList",
        "further volScalarFields to write where present (default: p)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    if (!args.found("Omega"))
    {
        FatalErrorInFunction
            << "option -Omega (rotation rate [rev/s], > 0) is required"
            << exit(FatalError);
    }
    const scalar Omega = args.get<scalar>("Omega");
    if (Omega <= 0)
    {
        FatalErrorInFunction
            << "-Omega " << Omega << " is out of range: allowed Omega > 0"
            << exit(FatalError);
    }
    wordList fieldNames({"p"});
    args.readIfPresent("fields", fieldNames);
    wordList torquePatches;
    args.readIfPresent("torque", torquePatches);

    instantList timeDirs = timeSelector::select0(runTime, args);

    #include "createMesh.H"

    forAll(timeDirs, timei)
    {
        runTime.setTime(timeDirs[timei], timei);
        Info<< "Time = " << runTime.timeName() << endl;
        mesh.readUpdate();

        volVectorField U
        (
            IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ),
            mesh
        );

        PtrList<volScalarField> fields;
        DynamicList<word> present;
        for (const word& name : fieldNames)
        {
            IOobject io(name, runTime.timeName(), mesh, IOobject::MUST_READ);
            if (io.typeHeaderOk<volScalarField>(true))
            {
                fields.append(new volScalarField(io, mesh));
                present.append(name);
            }
            else
            {
                Info<< "    field " << name << " not found at time "
                    << runTime.timeName() << ": column left out" << endl;
            }
        }

        const fileName dir
        (
            runTime.globalPath()/"postProcessing"/"shearBandProfile"
           /runTime.timeName()
        );
        mkDir(dir);
        OFstream os(dir/"cells.csv");
        os.precision(10);

        os  << "r,z,u_phi,omega";
        for (const word& name : present)
        {
            os  << ',' << name;
        }
        os  << nl;

        const vectorField& C = mesh.C();
        forAll(C, celli)
        {
            const scalar x = C[celli].x();
            const scalar y = C[celli].y();
            const scalar r = Foam::sqrt(x*x + y*y);
            const vector ePhi(-y/r, x/r, 0);
            const scalar uPhi = U[celli] & ePhi;
            os  << r << ',' << C[celli].z() << ',' << uPhi << ','
                << granular::rheology::normalisedAngularVelocity(uPhi/r, Omega);
            forAll(fields, fieldi)
            {
                os  << ',' << fields[fieldi][celli];
            }
            os  << nl;
        }
        Info<< "    wrote " << os.name() << endl;

        if (torquePatches.size())
        {
            const scalar rhoBulk = bulkDensity(runTime, args);
            const scalar toFullCell =
                constant::mathematical::twoPi/wedgeOpeningAngle(mesh);
            volScalarField nu
            (
                IOobject("nu", runTime.timeName(), mesh, IOobject::MUST_READ),
                mesh
            );
            const volTensorField gradU(fvc::grad(U));

            OFstream ts(dir/"torque.csv");
            ts.precision(10);
            ts  << "patch,torqueWedge,torqueFullCell" << nl;
            scalar total = 0;
            for (const word& name : torquePatches)
            {
                const label patchi = mesh.boundaryMesh().findPatchID(name);
                if (patchi < 0)
                {
                    FatalErrorInFunction
                        << "-torque: no patch '" << name << "'; patches are "
                        << mesh.boundaryMesh().names() << exit(FatalError);
                }
                const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
                const vectorField& Sf = mesh.Sf().boundaryField()[patchi];
                const tensorField& gradUp = gradU.boundaryField()[patchi];
                const scalarField& nup = nu.boundaryField()[patchi];
                scalar T = 0;
                forAll(Cf, facei)
                {
                    const vector force =
                        rhoBulk*nup[facei]*(twoSymm(gradUp[facei]) & Sf[facei]);
                    T += (Cf[facei] ^ force).z();
                }
                reduce(T, sumOp<scalar>());
                total += T;
                ts  << name << ',' << T << ',' << T*toFullCell << nl;
                Info<< "    torque on " << name << ": " << T*toFullCell
                    << " N m (full cell)" << endl;
            }
            ts  << "total," << total << ',' << total*toFullCell << nl;

            // The angular momentum the material carries out through the
            // other open patches (the free top: its fixed pressure lets the
            // pressure equation pass a flux phi there, a slip velocity
            // notwithstanding; the centrifugal secondary flow leaves near
            // the outer wall and comes back near the inner one):
            //     L_out = sum_f rho_bulk phi_f (x_f x U_f) . e_z
            // In a steady state the wall torques balance it, not zero:
            //     balance = total - L_out
            // (issue 16: 6 of the 7 % imbalance of the quick cell at
            // 1 rev/s; 1e-5 of the driving torque at 0.1 rev/s)
            // phi as the solver wrote it; a solver that writes none (the
            // steady swirl solve of granularSwirlFoam: no meridional flow)
            // gets the face flux of U, zero there to round-off
            IOobject phiHeader
            (
                "phi", runTime.timeName(), mesh, IOobject::MUST_READ
            );
            const bool havePhi = phiHeader.typeHeaderOk<surfaceScalarField>(true);
            if (!havePhi)
            {
                Info<< "    no phi at time " << runTime.timeName()
                    << ": the outflow from the face flux of U" << endl;
            }
            const surfaceScalarField phi
            (
                havePhi
              ? surfaceScalarField(phiHeader, mesh)
              : surfaceScalarField("phi", fvc::flux(U))
            );
            scalar outflow = 0;
            forAll(mesh.boundary(), patchi)
            {
                const fvPatch& p = mesh.boundary()[patchi];
                if
                (
                    p.coupled() || isA<wedgeFvPatch>(p) || isA<emptyFvPatch>(p)
                 || torquePatches.found(p.name())
                )
                {
                    continue;
                }
                const scalarField& phip = phi.boundaryField()[patchi];
                const vectorField& Up = U.boundaryField()[patchi];
                const vectorField& Cf = mesh.Cf().boundaryField()[patchi];
                scalar L = 0;
                forAll(phip, facei)
                {
                    L += rhoBulk*phip[facei]*(Cf[facei] ^ Up[facei]).z();
                }
                reduce(L, sumOp<scalar>());
                outflow += L;
                ts  << "outflow:" << p.name() << ',' << L << ','
                    << L*toFullCell << nl;
                Info<< "    angular momentum out through " << p.name()
                    << ": " << L*toFullCell << " N m (full cell)" << endl;
            }
            ts  << "balance," << total - outflow << ','
                << (total - outflow)*toFullCell << nl;
            Info<< "    wrote " << ts.name() << endl;
        }
    }

    Info<< "End\n" << endl;
    return 0;
}
