/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "cfdDemCoupling.H"
#include "interpolationCellPoint.H"
#include "fvc.H"
#include "PstreamBuffers.H"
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


namespace
{

// The particles one rank sends to another, or hosts itself.
struct particleBatch
{
    Foam::labelList id;
    Foam::pointField x;
    Foam::vectorField v;
    Foam::scalarField d;
    Foam::scalarField m;

    Foam::label size() const { return id.size(); }

    void resize(Foam::label n)
    {
        id.setSize(n); x.setSize(n); v.setSize(n); d.setSize(n); m.setSize(n);
    }
};

// What a host returns for each particle it found in its cells.
struct dragBatch
{
    Foam::labelList slot;           // index in the batch the origin sent
    Foam::scalarField K;
    Foam::vectorField uf;
    Foam::vectorField fExplicit;

    Foam::label size() const { return slot.size(); }
};

Foam::Ostream& operator<<(Foam::Ostream& os, const particleBatch& b)
{
    return os << b.id << b.x << b.v << b.d << b.m;
}

Foam::Istream& operator>>(Foam::Istream& is, particleBatch& b)
{
    return is >> b.id >> b.x >> b.v >> b.d >> b.m;
}

Foam::Ostream& operator<<(Foam::Ostream& os, const dragBatch& b)
{
    return os << b.slot << b.K << b.uf << b.fExplicit;
}

Foam::Istream& operator>>(Foam::Istream& is, dragBatch& b)
{
    return is >> b.slot >> b.K >> b.uf >> b.fExplicit;
}


// Send batches[proci] to every other rank, receive theirs; batches[myProc]
// stays local. Returns the received batches by source rank.
template<class Batch>
Foam::List<Batch> exchangeBatches(const Foam::List<Batch>& batches)
{
    using namespace Foam;

    List<Batch> received(Pstream::nProcs());
    received[Pstream::myProcNo()] = batches[Pstream::myProcNo()];
    if (!Pstream::parRun())
    {
        return received;
    }

    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    forAll(batches, proci)
    {
        if (proci != Pstream::myProcNo() && batches[proci].size())
        {
            UOPstream os(proci, bufs);
            os << batches[proci];
        }
    }
    labelList recvSizes;
    bufs.finishedSends(recvSizes);
    forAll(received, proci)
    {
        if (proci != Pstream::myProcNo() && recvSizes[proci])
        {
            UIPstream is(proci, bufs);
            is >> received[proci];
        }
    }
    return received;
}

} // End anonymous namespace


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
    g_(couplingProperties.get<vector>("gravity")),
    pressureGradientForce_
    (
        couplingProperties.get<bool>("pressureGradientForce")
    ),
    minVoidFraction_(couplingProperties.get<scalar>("minVoidFraction")),
    drag_(dragModel::New(couplingProperties.subDict("drag"), rho, mu)),
    smoothing_
    (
        smoothingModel::New(couplingProperties.subDict("smoothing"), mesh)
    ),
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
    procBoxes_(Pstream::nProcs()),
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
    if (pressureGradientForce_ && drag_->includesPressureGradient())
    {
        FatalIOErrorInFunction(dict_)
            << "pressureGradientForce is on, but drag model "
            << dict_.subDict("drag").get<word>("type")
            << " already contains the pressure-gradient force:"
            << " set pressureGradientForce off" << exit(FatalIOError);
    }
    if (!dem_.hasCouplingFix())
    {
        FatalIOErrorInFunction(dict_)
            << "the DEM input defines no 'fix ... cfd/inprocess': the particles"
            << " cannot receive the drag" << exit(FatalIOError);
    }

    if (mesh.nPoints())
    {
        treeBoundBox bb(mesh.points());
        bb.inflate(1e-6);
        procBoxes_[Pstream::myProcNo()] = bb;
    }
    Pstream::gatherList(procBoxes_);
    Pstream::scatterList(procBoxes_);

    // Start tracking the old time level: continuity needs d(alpha)/dt.
    voidFraction_.oldTime();

    Info<< "Coupling: " << couplingModeNames[mode_]
        << ", pressure-gradient force " << (pressureGradientForce_ ? "on" : "off")
        << ", minVoidFraction " << minVoidFraction_
        << ", smoothing length " << smoothing_->length() << " m"
        << ", particle drag "
        << (dem_.explicitDrag() ? "explicit" : "semi-implicit") << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::cfdDemCoupling::locate(const label id, const point& x)
{
    const auto hint = cellHint_.cfind(id);
    if (hint.found() && mesh_.pointInCell(x, *hint))
    {
        return *hint;
    }
    return mesh_.findCell(x);
}


void Foam::cfdDemCoupling::exchange
(
    const volVectorField& U,
    const volScalarField& p
)
{
    typedef couplingProfile::solve solve;
    const label nProcs = Pstream::nProcs();
    const scalarField& V = mesh_.V();
    const scalar pi = constant::mathematical::pi;

    typedef couplingProfile::part part;
    const couplingProfile::section exchangeSection(profile_, part::locate);

    // 1. Route the owned particles to the ranks whose sub-mesh may hold them

    const shotcrete::localParticles P = dem_.particles();
    const label nLocal = label(P.size());

    for (label i = 0; i < nLocal; ++i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            if (!std::isfinite(P.x[3*i + c]) || !std::isfinite(P.v[3*i + c]))
            {
                FatalErrorInFunction
                    << "particle " << P.id[i] << " has a non-finite position"
                    << " or velocity at t = " << mesh_.time().timeName()
                    << " s; stopping before anything is written for this time"
                    << exit(FatalError);
            }
        }
    }

    scalar maxDiameter = 0;
    for (const double r : P.radius)
    {
        maxDiameter = max(maxDiameter, 2*r);
    }
    profile_.enter(part::communication);
    reduce(maxDiameter, maxOp<scalar>());
    profile_.enter(part::locate);
    if (maxDiameter > checkedDiameter_)
    {
        checkParticleSizes(maxDiameter);
        checkedDiameter_ = maxDiameter;
    }

    List<DynamicList<label>> sendIndex(nProcs);
    for (label i = 0; i < nLocal; ++i)
    {
        const point x(P.x[3*i], P.x[3*i + 1], P.x[3*i + 2]);
        forAll(procBoxes_, proci)
        {
            if (procBoxes_[proci].contains(x))
            {
                sendIndex[proci].append(i);
            }
        }
    }

    List<particleBatch> outgoing(nProcs);
    forAll(outgoing, proci)
    {
        const DynamicList<label>& idx = sendIndex[proci];
        particleBatch& b = outgoing[proci];
        b.resize(idx.size());
        forAll(idx, k)
        {
            const label i = idx[k];
            b.id[k] = P.id[i];
            b.x[k] = point(P.x[3*i], P.x[3*i + 1], P.x[3*i + 2]);
            b.v[k] = vector(P.v[3*i], P.v[3*i + 1], P.v[3*i + 2]);
            b.d[k] = 2*P.radius[i];
            b.m[k] = P.mass[i];
        }
    }
    profile_.enter(part::communication);
    const List<particleBatch> hosted(exchangeBatches(outgoing));
    profile_.enter(part::locate);

    // Locate each hosted particle in this rank's cells
    List<labelList> hostCell(nProcs);
    Map<label> newHint;
    forAll(hosted, proci)
    {
        const particleBatch& b = hosted[proci];
        hostCell[proci].setSize(b.id.size());
        forAll(b.id, k)
        {
            const label celli = locate(b.id[k], b.x[k]);
            hostCell[proci][k] = celli;
            if (celli >= 0)
            {
                newHint.set(b.id[k], celli);
            }
        }
    }
    cellHint_.transfer(newHint);

    profile_.enter(part::communication);

    // Nothing in the air yet (e.g. before the first particles enter): skip the
    // spreading and the interpolation, which cost a few passes over the mesh.
    if (!returnReduce(cellHint_.size(), sumOp<label>()))
    {
        setParticleFree(nLocal);
        return;
    }

    // 2. Void fraction from the solid volume in each cell, spread

    profile_.enter(part::voidFraction);

    volScalarField solidFraction
    (
        IOobject("solidFraction", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    forAll(hosted, proci)
    {
        const particleBatch& b = hosted[proci];
        forAll(b.id, k)
        {
            const label celli = hostCell[proci][k];
            if (celli >= 0)
            {
                solidFraction[celli] += pi*pow3(b.d[k])/6.0/V[celli];
            }
        }
    }
    profile_.enter(part::smoothing);
    profile_.addIterations(solve::smoothing, smoothing_->smooth(solidFraction));
    profile_.enter(part::voidFraction);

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
    profile_.enter(part::communication);
    report_.nAlphaBoundCells = returnReduce(nClipped, sumOp<label>());
    report_.minVoidFraction = gMin(alpha);
    nAlphaBoundHits_ += report_.nAlphaBoundCells;

    // 3. Drag of each hosted particle, and its reaction on the air

    profile_.enter(part::drag);

    const interpolationCellPoint<vector> UInterp(U);
    const volVectorField gradP(rho_*fvc::grad(p));    // p is kinematic

    volScalarField KslRaw
    (
        IOobject("KslRaw", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedScalar("zero", dimless/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    );
    volVectorField forceRaw
    (
        IOobject("forceRaw", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector("zero", dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    );

    vector sumDrag(Zero);
    scalar sumMagDrag = 0;
    scalar minTau = GREAT;
    List<dragBatch> replies(nProcs);
    forAll(hosted, proci)
    {
        const particleBatch& b = hosted[proci];
        DynamicList<label> slot;
        DynamicList<scalar> Ks;
        DynamicList<vector> ufs, fEs;
        forAll(b.id, k)
        {
            const label celli = hostCell[proci][k];
            if (celli < 0)
            {
                continue;
            }
            const scalar Vp = pi*pow3(b.d[k])/6.0;
            const vector uf(UInterp.interpolate(b.x[k], celli));
            const vector slip(uf - b.v[k]);
            const scalar K = drag_->K(b.d[k], alpha[celli], mag(slip));
            const vector F(K*slip);
            const vector fExplicit
            (
                pressureGradientForce_
              ? vector(-Vp*gradP[celli] - rho_*Vp*g_)
              : vector(Zero)
            );

            KslRaw[celli] += K/(rho_*V[celli]);
            forceRaw[celli] += F/V[celli];
            sumDrag += F;
            sumMagDrag += mag(F);
            if (K > 0)
            {
                minTau = min(minTau, b.m[k]/K);
            }

            slot.append(k);
            Ks.append(K);
            ufs.append(uf);
            fEs.append(fExplicit);
        }
        replies[proci].slot.transfer(slot);
        replies[proci].K.transfer(Ks);
        replies[proci].uf.transfer(ufs);
        replies[proci].fExplicit.transfer(fEs);
    }
    profile_.enter(part::communication);
    const List<dragBatch> answers(exchangeBatches(replies));
    profile_.enter(part::drag);

    // Back on the rank that owns each particle: hand the data to LIGGGHTS
    std::vector<double> K(nLocal, 0.0), uf(3*nLocal, 0.0), fE(3*nLocal, 0.0);
    boolList found(nLocal, false);
    forAll(answers, proci)
    {
        const dragBatch& a = answers[proci];
        const DynamicList<label>& idx = sendIndex[proci];
        forAll(a.slot, k)
        {
            const label i = idx[a.slot[k]];
            if (found[i])
            {
                continue;   // point on a face shared by two ranks: use one
            }
            found[i] = true;
            K[i] = a.K[k];
            for (direction c = 0; c < 3; ++c)
            {
                uf[3*i + c] = a.uf[k][c];
                fE[3*i + c] = a.fExplicit[k][c];
            }
        }
    }
    dem_.setCouplingData(K, uf, fE);

    // 4. Spread the reaction and linearise it for the fluid equation

    profile_.enter(part::smoothing);
    profile_.addIterations(solve::smoothing, smoothing_->smooth(forceRaw));
    profile_.enter(part::drag);
    dragForceDensity_.primitiveFieldRef() = forceRaw.primitiveField();
    dragForceDensity_.correctBoundaryConditions();
    if (twoWay())
    {
        profile_.enter(part::smoothing);
        profile_.addIterations(solve::smoothing, smoothing_->smooth(KslRaw));
        profile_.enter(part::drag);
        Ksl_.primitiveFieldRef() = KslRaw.primitiveField();
        dragSource_.primitiveFieldRef() =
            Ksl_.primitiveField()*U.primitiveField()
          - dragForceDensity_.primitiveField()/rho_;
    }
    Ksl_.correctBoundaryConditions();
    dragSource_.correctBoundaryConditions();

    // 5. Bookkeeping

    profile_.enter(part::communication);

    report_.nParticles = returnReduce(nLocal, sumOp<label>());
    report_.nOutsideFluid =
        returnReduce(label(std::count(found.begin(), found.end(), false)), sumOp<label>());
    report_.minRelaxationTime = returnReduce(minTau, minOp<scalar>());
    report_.particleDrag = returnReduce(sumDrag, sumOp<vector>());
    report_.fluidDrag = gSum(dragForceDensity_.primitiveField()*V);
    const scalar scale = returnReduce(sumMagDrag, sumOp<scalar>());
    report_.momentumError =
        scale > 0 ? mag(report_.particleDrag - report_.fluidDrag)/scale : 0;
    maxMomentumError_ = max(maxMomentumError_, report_.momentumError);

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


void Foam::cfdDemCoupling::checkParticleSizes(const scalar maxDiameter) const
{
    const scalar hMin = gMin(cbrt(mesh_.V().field()));
    const scalar L = smoothing_->length();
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
