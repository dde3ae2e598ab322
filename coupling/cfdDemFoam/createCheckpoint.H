// Checkpoints and the resume from one (demCheckpoint.H). A resumed run's
// first step continues the one before the checkpoint:
// - its void fraction and the one before (the old time levels of
//   d(alpha)/dt; the exchange in createCoupling.H computed the next one);
// - the boundary values of the turbulence fields as they were written: the
//   model's construction bounds k and epsilon and so re-evaluates their
//   inletOutlet patches before those know the flux (OpenFOAM keeps no
//   valueFraction in the files), and nut follows from them.
demCheckpoint checkpoint(runTime, *dem, couplingProperties);
if (checkpoint.resumed())
{
    const volScalarField resumedVoidFraction
    (
        IOobject
        (
            "voidFraction", runTime.timeName(), mesh, IOobject::MUST_READ,
            IOobject::NO_WRITE, false
        ),
        mesh
    );
    IOobject before
    (
        "voidFraction_0", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE, false
    );
    voidFraction == resumedVoidFraction;
    voidFraction.oldTime() ==
    (
        before.typeHeaderOk<volScalarField>(true)
      ? volScalarField(before, mesh)
      : resumedVoidFraction
    );

    for (const word& name : {"k", "epsilon", "omega", "nuTilda", "nut"})
    {
        IOobject io
        (
            name, runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::NO_WRITE, false
        );
        if
        (
            mesh.foundObject<volScalarField>(name)
         && io.typeHeaderOk<volScalarField>(true)
        )
        {
            volScalarField& field = mesh.lookupObjectRef<volScalarField>(name);
            const volScalarField written(io, mesh);
            forAll(field.boundaryField(), patchi)
            {
                field.boundaryFieldRef()[patchi] == written.boundaryField()[patchi];
            }
        }
    }
}
