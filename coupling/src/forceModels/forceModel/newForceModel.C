/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "forceModel.H"

Foam::autoPtr<Foam::forceModel> Foam::forceModel::New
(
    const word& modelType,
    const dictionary& couplingDict,
    const fvMesh& mesh,
    const scalar rho
)
{
    Info<< "Selecting forceModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            couplingDict,
            "forceModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(couplingDict, mesh, rho);
}
