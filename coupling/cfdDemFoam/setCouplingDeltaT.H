// Adjustable coupling interval: the largest whole number of DEM steps that keeps
// the Courant number below maxCo (growth limited to 20 % per step as in
// OpenFOAM's setDeltaT.H, but at least one more DEM step when the Courant
// number allows it, or a 1-step interval could never grow), at most maxDeltaT.
// Uses CoNum of the last solved step.
//
// The step is set without Time's own adjustment (which spreads the time to the
// next write over equal steps that are not whole DEM steps, so that LIGGGHTS
// would fall behind the air); instead the interval lands on the next write
// time (adjustableRunTime) and on endTime in whole DEM steps, splitting the
// last stretch in two when it is shorter than two intervals.
if (adjustTimeStep)
{
    const scalar maxDeltaTFact = maxCo/(CoNum + SMALL);
    const scalar deltaTFact = min(min(maxDeltaTFact, 1.0 + 0.1*maxDeltaTFact), 1.2);
    const scalar wanted = min(deltaTFact*runTime.deltaTValue(), maxDeltaT);
    label n = max(label(1), label(std::floor(wanted/demDeltaT*(1 + 1e-12))));
    if
    (
        n <= nDemSteps
     && CoNum*(nDemSteps + 1) < maxCo*nDemSteps
     && (nDemSteps + 1)*demDeltaT <= maxDeltaT*(1 + 1e-12)
    )
    {
        n = nDemSteps + 1;
    }

    const scalar t = runTime.value();
    scalar target = runTime.endTime().value();
    if (runTime.controlDict().get<word>("writeControl") == "adjustableRunTime")
    {
        const scalar t0 = runTime.startTime().value();
        const scalar interval = runTime.controlDict().get<scalar>("writeInterval");
        target = min
        (
            target,
            t0 + (std::floor((t - t0)/interval + 1e-9) + 1)*interval
        );
    }
    const label remaining = std::lround((target - t)/demDeltaT);
    if (remaining >= 1 && remaining <= n)
    {
        n = remaining;
    }
    else if (remaining > n && remaining < 2*n)
    {
        n = (remaining + 1)/2;
    }

    nDemSteps = n;
    runTime.setDeltaT(nDemSteps*demDeltaT, false);
    Info<< "deltaT = " << runTime.deltaTValue() << " (" << nDemSteps
        << " DEM steps)" << endl;
}
