/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cfdDemCoupling.H"
#include "interpolationCellPoint.H"
#include "mathematicalConstants.H"
#include "zeroGradientFvPatchFields.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::cfdDemCoupling::couplingMode>
Foam::cfdDemCoupling::couplingModeNames
({
    { couplingMode::twoWay, "twoWay" },
    { couplingMode::oneWay, "oneWay" },
    { couplingMode::frozenAir, "frozenAir" },
});


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::cfdDemCoupling::cfdDemCoupling
(
    const fvMesh& mesh,
    const dictionary& couplingProperties,
    shotcrete::liggghtsEngine& dem,
    volScalarField& voidFraction,
    const scalar rho,
    const scalar mu,
    couplingProfile& profile
)
:
    mesh_(mesh),
    dict_(couplingProperties),
    dem_(dem),
    mode_(couplingModeNames.get("coupling", couplingProperties)),
    rho_(rho),
    minVoidFraction_(couplingProperties.get<scalar>("minVoidFraction")),
    routingModel_
    (
        routingModel::New(couplingProperties.subDict("routing"), mesh, dem)
    ),
    locateModel_
    (
        locateModel::New(couplingProperties.subDict("locate"), mesh)
    ),
    voidFractionModel_
    (
        voidFractionModel::New(couplingProperties.subDict("voidFraction"), mesh)
    ),
    smoothingModel_
    (
        smoothingModel::New(couplingProperties.subDict("smoothing"), mesh)
    ),
    dragModel_(dragModel::New(couplingProperties.subDict("drag"), rho, mu)),
    voidFraction_(voidFraction),
    Ksl_
    (
        IOobject
        (
            "Ksl",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedScalar("zero", dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    dragForceDensity_
    (
        IOobject
        (
            "dragForceDensity",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    dragSource_
    (
        IOobject("dragSource", mesh.time().timeName(), mesh),
        mesh,
        dimensionedVector("zero", dimVelocity/dimTime, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    maxMomentumError_(0),
    nAlphaBoundHits_(0),
    profile_(profile),
    checkedDiameter_(0)
{
    if (minVoidFraction_ <= 0 || minVoidFraction_ >= 1)
    {
        FatalIOErrorInFunction(dict_)
            << "minVoidFraction " << minVoidFraction_
            << " must lie in (0, 1)" << exit(FatalIOError);
    }

    const wordList forces(couplingProperties.get<wordList>("forces"));
    forceModels_.setSize(forces.size());
    forAll(forces, i)
    {
        forceModels_.set
        (
            i,
            forceModel::New(forces[i], couplingProperties, mesh, rho)
        );
        if (forceModels_[i].isPressureGradient() && dragModel_->includesPressureGradient())
        {
            FatalIOErrorInFunction(dict_)
                << "forces holds " << forces[i] << ", but drag model "
                << dict_.subDict("drag").get<word>("type")
                << " already contains the pressure-gradient force:"
                << " remove it from forces" << exit(FatalIOError);
        }
    }
    if (!dem_.hasCouplingFix())
    {
        FatalIOErrorInFunction(dict_)
            << "the DEM input defines no 'fix ... cfd/inprocess': the particles"
            << " cannot receive the drag" << exit(FatalIOError);
    }

    // Start tracking the old time level: continuity needs d(alpha)/dt.
    voidFraction_.oldTime();

    Info<< "Coupling: " << couplingModeNames[mode_]
        << ", forces " << forces
        << ", minVoidFraction " << minVoidFraction_
        << ", smoothing length " << smoothingModel_->length() << " m"
        << ", particle drag "
        << (dem_.explicitDrag() ? "explicit" : "semi-implicit") << nl << endl;
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

shotcrete::localParticles Foam::cfdDemCoupling::ownedParticles() const
{
    shotcrete::localParticles owned = dem_.particles();
    for (std::size_t i = 0; i < owned.size(); ++i)
    {
        for (std::size_t c = 0; c < 3; ++c)
        {
            if (!std::isfinite(owned.x[3*i + c]) || !std::isfinite(owned.v[3*i + c]))
            {
                FatalErrorInFunction
                    << "particle " << owned.id[i] << " has a non-finite position"
                    << " or velocity at t = " << mesh_.time().timeName()
                    << " s; stopping before anything is written for this time"
                    << exit(FatalError);
            }
        }
    }
    return owned;
}


void Foam::cfdDemCoupling::checkParticleSizes
(
    const shotcrete::localParticles& owned
)
{
    scalar maxDiameter = 0;
    for (const double r : owned.radius)
    {
        maxDiameter = max(maxDiameter, 2*r);
    }
    reduce(maxDiameter, maxOp<scalar>());
    if (maxDiameter <= checkedDiameter_)
    {
        return;
    }
    checkedDiameter_ = maxDiameter;

    const scalar hMin = gMin(cbrt(mesh_.V().field()));
    const scalar L = smoothingModel_->length();
    Info<< "Coupling: largest particle " << maxDiameter << " m, smallest cell "
        << hMin << " m (cube root of volume), smoothing length " << L
        << " m (" << L/max(maxDiameter, VSMALL) << " particle diameters)"
        << nl << endl;
    if (maxDiameter > hMin && L < maxDiameter)
    {
        FatalIOErrorInFunction(dict_)
            << "particles (d = " << maxDiameter << " m) are larger than the"
            << " smallest cells (" << hMin << " m) but the smoothing length "
            << L << " m is below one particle diameter: the void fraction"
            << " would depend on the mesh. Use smoothing { type diffusion;"
            << " smoothingLength >= " << 2*maxDiameter << "; }"
            << exit(FatalIOError);
    }
}


void Foam::cfdDemCoupling::updateVoidFraction()
{
    typedef couplingProfile::part part;

    const scalar pi = constant::mathematical::pi;
    scalarField volume(hosted_.size());
    forAll(volume, k)
    {
        volume[k] = pi*pow3(hosted_.d[k])/6;
    }

    volScalarField solidFraction
    (
        IOobject("solidFraction", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    voidFractionModel_->deposit(hosted_, volume, solidFraction.primitiveFieldRef());
    {
        const couplingProfile::section s(profile_, part::smoothing);
        profile_.addIterations
        (
            couplingProfile::solve::smoothing,
            smoothingModel_->smooth(solidFraction)
        );
    }

    label nClipped = 0;
    scalarField& alpha = voidFraction_.primitiveFieldRef();
    forAll(alpha, celli)
    {
        alpha[celli] = 1 - solidFraction[celli];
        if (alpha[celli] < minVoidFraction_)
        {
            alpha[celli] = minVoidFraction_;
            ++nClipped;
        }
    }
    voidFraction_.correctBoundaryConditions();

    const couplingProfile::section s(profile_, part::communication);
    report_.nAlphaBoundCells = returnReduce(nClipped, sumOp<label>());
    report_.minVoidFraction = gMin(alpha);
    nAlphaBoundHits_ += report_.nAlphaBoundCells;
}


Foam::particleForces Foam::cfdDemCoupling::hostForces(const volVectorField& U)
{
    const scalarField& alpha = voidFraction_.primitiveField();
    const interpolationCellPoint<vector> UInterp(U);

    particleForces forces;
    forces.setSize(hosted_.size());
    forAll(hosted_.cell, k)
    {
        const label celli = hosted_.cell[k];
        if (celli >= 0)
        {
            forces.uf[k] = UInterp.interpolate(hosted_.x[k], celli);
            forces.K[k] =
                dragModel_->K(hosted_.d[k], alpha[celli], mag(forces.uf[k] - hosted_.v[k]));
        }
    }
    forAll(forceModels_, i)
    {
        forceModels_[i].addForce(hosted_, forces.fExplicit);
    }
    return forces;
}


void Foam::cfdDemCoupling::updateMomentumSource
(
    const volVectorField& U,
    const particleForces& forces
)
{
    typedef couplingProfile::part part;

    // The drag on each located particle, and its coefficient per unit air
    // density, deposited like the particle volume
    vectorField F(hosted_.size(), Zero);
    scalarField KbyRho(hosted_.size(), 0);
    vector sumDrag(Zero);
    scalar sumMagDrag = 0;
    scalar minTau = GREAT;
    forAll(hosted_.cell, k)
    {
        if (hosted_.cell[k] < 0)
        {
            continue;
        }
        F[k] = forces.K[k]*(forces.uf[k] - hosted_.v[k]);
        KbyRho[k] = forces.K[k]/rho_;
        sumDrag += F[k];
        sumMagDrag += mag(F[k]);
        if (forces.K[k] > 0)
        {
            minTau = min(minTau, hosted_.m[k]/forces.K[k]);
        }
    }

    volVectorField forceDensity
    (
        IOobject("forceRaw", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector("zero", dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    );
    voidFractionModel_->deposit(hosted_, F, forceDensity.primitiveFieldRef());
    volScalarField Ksl
    (
        IOobject("KslRaw", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    if (twoWay())
    {
        voidFractionModel_->deposit(hosted_, KbyRho, Ksl.primitiveFieldRef());
    }
    {
        const couplingProfile::section s(profile_, part::smoothing);
        label nIter = smoothingModel_->smooth(forceDensity);
        if (twoWay())
        {
            nIter += smoothingModel_->smooth(Ksl);
        }
        profile_.addIterations(couplingProfile::solve::smoothing, nIter);
    }

    dragForceDensity_.primitiveFieldRef() = forceDensity.primitiveField();
    dragForceDensity_.correctBoundaryConditions();
    if (twoWay())
    {
        Ksl_.primitiveFieldRef() = Ksl.primitiveField();
        dragSource_.primitiveFieldRef() =
            Ksl_.primitiveField()*U.primitiveField()
          - dragForceDensity_.primitiveField()/rho_;
    }
    Ksl_.correctBoundaryConditions();
    dragSource_.correctBoundaryConditions();

    const couplingProfile::section s(profile_, part::communication);
    report_.minRelaxationTime = returnReduce(minTau, minOp<scalar>());
    report_.particleDrag = returnReduce(sumDrag, sumOp<vector>());
    report_.fluidDrag = gSum(dragForceDensity_.primitiveField()*mesh_.V());
    const scalar scale = returnReduce(sumMagDrag, sumOp<scalar>());
    report_.momentumError =
        scale > 0 ? mag(report_.particleDrag - report_.fluidDrag)/scale : 0;
    maxMomentumError_ = max(maxMomentumError_, report_.momentumError);
}


void Foam::cfdDemCoupling::setParticleFree(const label nLocal)
{
    const std::vector<double> zero(nLocal, 0.0), zero3(3*nLocal, 0.0);
    dem_.setCouplingData(zero, zero3, zero3);

    voidFraction_.primitiveFieldRef() = 1;
    voidFraction_.correctBoundaryConditions();
    Ksl_.primitiveFieldRef() = 0;
    Ksl_.correctBoundaryConditions();
    dragForceDensity_.primitiveFieldRef() = Zero;
    dragForceDensity_.correctBoundaryConditions();
    dragSource_.primitiveFieldRef() = Zero;
    dragSource_.correctBoundaryConditions();

    report_ = exchangeReport();
    report_.nParticles = returnReduce(nLocal, sumOp<label>());
    report_.nOutsideFluid = report_.nParticles;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::cfdDemCoupling::exchange(const volVectorField& U)
{
    typedef couplingProfile::part part;
    const couplingProfile::section exchangeSection(profile_, part::locate);

    const shotcrete::localParticles owned(ownedParticles());
    const label nOwned = label(owned.size());
    scalar maxSpeed = 0;
    for (label i = 0; i < nOwned; ++i)
    {
        maxSpeed = max
        (
            maxSpeed,
            std::sqrt
            (
                sqr(owned.v[3*i]) + sqr(owned.v[3*i + 1]) + sqr(owned.v[3*i + 2])
            )
        );
    }

    profile_.enter(part::communication);
    checkParticleSizes(owned);
    routingModel_->route(owned, hosted_);

    profile_.enter(part::locate);
    locateModel_->locate(hosted_);

    // Nothing in the air yet (e.g. before the first particles enter): skip
    // the spreading and the interpolation, which cost passes over the mesh.
    profile_.enter(part::communication);
    const label nLocated = returnReduce
    (
        label(std::count_if(hosted_.cell.begin(), hosted_.cell.end(), [](label c) { return c >= 0; })),
        sumOp<label>()
    );
    if (!nLocated)
    {
        setParticleFree(nOwned);
        report_.maxParticleSpeed = returnReduce(maxSpeed, maxOp<scalar>());
        return;
    }

    profile_.enter(part::voidFraction);
    updateVoidFraction();

    profile_.enter(part::drag);
    const particleForces forces(hostForces(U));

    profile_.enter(part::communication);
    particleForces ownedForces;
    ownedForces.setSize(nOwned);
    boolList found(nOwned);
    routingModel_->reply(hosted_, forces, ownedForces, found);

    profile_.enter(part::drag);
    {
        std::vector<double> K(nOwned), uf(3*nOwned), fE(3*nOwned);
        for (label i = 0; i < nOwned; ++i)
        {
            K[i] = ownedForces.K[i];
            for (direction c = 0; c < 3; ++c)
            {
                uf[3*i + c] = ownedForces.uf[i][c];
                fE[3*i + c] = ownedForces.fExplicit[i][c];
            }
        }
        dem_.setCouplingData(K, uf, fE);
    }
    updateMomentumSource(U, forces);

    profile_.enter(part::communication);
    report_.nParticles = returnReduce(nOwned, sumOp<label>());
    report_.nOutsideFluid =
        returnReduce(label(std::count(found.begin(), found.end(), false)), sumOp<label>());
    report_.maxParticleSpeed = returnReduce(maxSpeed, maxOp<scalar>());

    if (dem_.explicitDrag() && report_.minRelaxationTime < mesh_.time().deltaTValue())
    {
        FatalErrorInFunction
            << "explicit particle drag is unstable here: the smallest particle"
            << " relaxation time m/K = " << report_.minRelaxationTime
            << " s is below the coupling interval deltaT = "
            << mesh_.time().deltaTValue() << " s. Use 'drag semiImplicit' in"
            << " the DEM input's fix cfd/inprocess, or a CFD step below "
            << report_.minRelaxationTime << " s" << exit(FatalError);
    }
}


// ************************************************************************* //
