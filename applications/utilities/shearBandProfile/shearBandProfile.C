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

Usage
    shearBandProfile -Omega 0.01 [-fields '(I mu Bo)'] [-time ..] [-latestTime]

    Output: postProcessing/shearBandProfile/<time>/cells.csv

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "OFstream.H"
#include "timeSelector.H"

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
                << uPhi/(constant::mathematical::twoPi*r*Omega);
            forAll(fields, fieldi)
            {
                os  << ',' << fields[fieldi][celli];
            }
            os  << nl;
        }
        Info<< "    wrote " << os.name() << endl;
    }

    Info<< "End\n" << endl;
    return 0;
}
