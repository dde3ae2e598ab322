/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "routingModel.H"

Foam::autoPtr<Foam::routingModel> Foam::routingModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const shotcrete::liggghtsEngine& dem
)
{
    const word modelType(dict.get<word>("type"));

    Info<< "Selecting routingModel " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "routingModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(dict, mesh, dem);
}
