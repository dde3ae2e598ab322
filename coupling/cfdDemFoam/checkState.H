// Stop before writing if a NaN or Inf reached the fields: the last written
// time stays the last good state.
{
    const scalar magU = gMax(mag(U.primitiveField())());
    const scalar magP = gMax(mag(p.primitiveField())());
    const scalar minAlpha = gMin(voidFraction.primitiveField());
    if (!std::isfinite(magU) || !std::isfinite(magP) || !std::isfinite(minAlpha))
    {
        FatalErrorInFunction
            << "non-finite state at t = " << runTime.timeName()
            << " s: max|U| " << magU << ", max|p| " << magP
            << ", min voidFraction " << minAlpha
            << ". Nothing was written for this time; the last written time"
            << " is the last good state." << exit(FatalError);
    }

    profile.endStep();
    log.write
    (
        runTime.value(), coupling, *dem, demImpulse, nDemSteps, profile,
        CoNum, CoLocation
    );
}
