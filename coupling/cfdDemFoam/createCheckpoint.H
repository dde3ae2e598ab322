// Checkpoints and the resume from one (demCheckpoint.H). A resumed run's
// first step continues the one before the checkpoint:
// - the smoothing model's initial guesses (read by demCheckpoint);
// - its void fraction and the one before (the old time levels of
//   d(alpha)/dt; the exchange in createCoupling.H computed the next one);
// - the turbulence fields exactly as they were written, cells and patches:
//   the model's construction may re-evaluate patches (the inletOutlet ones
//   before they know the flux: OpenFOAM keeps no valueFraction in the
//   files), and nut follows from k and epsilon;
// - the cached gradients.
// (The old time levels of the backward scheme come with the fields: reading
// U_0 gives U an old and an old-old level.)
demCheckpoint checkpoint(runTime, *dem, coupling.smoothing(), couplingProperties);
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

    for (const word& name : wordList{"k", "epsilon", "omega", "nuTilda", "nut"})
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
            field == volScalarField(io, mesh);
        }
    }

    // The cached gradients (fvSolution cache) as the run held them: computed
    // from the fields as written. The first matrix of U updates the inlet's
    // values (superficialVelocityInlet, from the new void fraction) without
    // making the cached grad(U) out of date, so the run goes on with the
    // gradient of the values before; one computed only then would differ.
    if (mesh.cache("grad(U)"))
    {
        fvc::grad(U);
    }
    if (mesh.cache("grad(p)"))
    {
        fvc::grad(p);
    }
}
