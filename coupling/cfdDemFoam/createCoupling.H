// The coupling, and the air equations' view of the particles.

// Where the time goes, per part of each step (couplingLog writes it)
couplingProfile profile;

cfdDemCoupling coupling
(
    mesh,
    couplingProperties,
    *dem,
    voidFraction,
    rho.value(),
    (rho*nu).value(),
    profile
);

// The void fraction of the particles present at the start, so that
// d(alpha)/dt of the first step does not see them appear from nothing.
coupling.exchange(U);
voidFraction.oldTime() == voidFraction;

const bool solveAir = coupling.mode() != cfdDemCoupling::couplingMode::frozenAir;

// The fluid fraction in the air equations: the void fraction when the air
// feels the particles, 1 otherwise.
volScalarField unitFraction
(
    IOobject("unitFraction", runTime.timeName(), mesh),
    mesh,
    dimensionedScalar("one", dimless, 1),
    zeroGradientFvPatchScalarField::typeName
);
volScalarField& alphac = coupling.twoWay() ? voidFraction : unitFraction;
surfaceScalarField alphacf("alphacf", fvc::interpolate(alphac));
surfaceScalarField alphaPhi("alphaPhi", alphacf*phi);

autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>> turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alphac,
        U,
        alphaPhi,
        phi,
        laminarTransport
    )
);
turbulence->validate();

couplingLog log(mesh);
