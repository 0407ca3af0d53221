/*---------------------------------------------------------------------------*\
Application
    ofVersionCheck

Description
    Proves that the headers prepared in the build tree match Debian's
    libopenfoam: the API and the label/scalar sizes the headers were compiled
    with must equal the library's own, then a Time and an fvMesh are built
    from the case and a templated finite-volume operator is evaluated.

    Prints the version, the mesh size, the sum of the cell volumes and the
    largest deviation of the Gauss-linear gradient of the field x from (1 0 0),
    which is exact for a linear field (tests/probe driver: run_probe.py).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "foamVersion.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

void checkHeadersMatchLibrary()
{
    // OPENFOAM and the type sizes come from the headers, foamVersion from libOpenFOAM.
    const unsigned libraryLabelBytes =
        foamVersion::labelByteSize(foamVersion::buildArch);
    const unsigned libraryScalarBytes =
        foamVersion::scalarByteSize(foamVersion::buildArch);

    Info<< "api headers " << OPENFOAM << " library " << foamVersion::api
        << " patch " << foamVersion::patch.c_str()
        << " version \"" << foamVersion::version.c_str() << "\"" << nl
        << "labelBytes headers " << sizeof(label)
        << " library " << libraryLabelBytes << nl
        << "scalarBytes headers " << sizeof(scalar)
        << " library " << libraryScalarBytes << nl;

    if
    (
        foamVersion::api != OPENFOAM
     || libraryLabelBytes != sizeof(label)
     || libraryScalarBytes != sizeof(scalar)
    )
    {
        FatalErrorInFunction
            << "Headers (api " << OPENFOAM << ", label " << sizeof(label)
            << " B, scalar " << sizeof(scalar) << " B) do not match libOpenFOAM"
            << " (api " << foamVersion::api << ", buildArch "
            << foamVersion::buildArch.c_str() << ")" << exit(FatalError);
    }
}


int main(int argc, char *argv[])
{
    argList::addNote("Check OpenFOAM headers against Debian's libopenfoam");
    argList::noParallel();

    #include "setRootCase.H"

    checkHeadersMatchLibrary();

    #include "createTime.H"
    #include "createMesh.H"

    Info<< "cells " << mesh.nCells() << nl
        << "faces " << mesh.nFaces() << nl
        << "points " << mesh.nPoints() << nl
        << "volume " << setprecision(17) << gSum(mesh.V()) << nl;

    // The boundary values of C() are the face centres, so x is linear everywhere.
    volScalarField x("x", mesh.C().component(vector::X));
    const volVectorField gradX(fvc::grad(x));
    const scalar gradError = gMax(mag(gradX.primitiveField() - vector(1, 0, 0)));

    Info<< "gradError " << gradError << nl << nl << "End" << nl;

    return 0;
}


// ************************************************************************* //
