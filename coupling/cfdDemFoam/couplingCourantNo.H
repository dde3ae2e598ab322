// Courant number of the air flux (as OpenFOAM's CourantNo.H, into the solver's
// CoNum so that setCouplingDeltaT.H can use it), and the centre of the cell
// that sets it (CoLocation).
{
    const scalarField sumPhi
    (
        fvc::surfaceSum(mag(phi))().primitiveField()
    );
    const scalarField& V = mesh.V().field();
    Tuple2<scalar, point> CoMax(-1, Zero);
    forAll(sumPhi, celli)
    {
        const scalar Co = 0.5*sumPhi[celli]/V[celli]*runTime.deltaTValue();
        if (Co > CoMax.first())
        {
            CoMax = Tuple2<scalar, point>(Co, mesh.C()[celli]);
        }
    }
    reduce(CoMax, maxFirstOp<scalar>());
    CoNum = max(CoMax.first(), 0);
    CoLocation = CoMax.second();
    const scalar meanCoNum =
        0.5*(gSum(sumPhi)/gSum(V))*runTime.deltaTValue();
    Info<< "Courant Number mean: " << meanCoNum << " max: " << CoNum
        << " at " << CoLocation << endl;
}
