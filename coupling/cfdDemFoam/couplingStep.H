// Exchange with the particles at the old time level, then advance them by
// whole DEM steps to the new one.

coupling.exchange(U);
if (coupling.twoWay())
{
    alphacf = fvc::interpolate(alphac);
    alphaPhi = alphacf*phi;
}

profile.enter(couplingProfile::part::DEM);
dem->run(nDemSteps);
profile.enter(couplingProfile::part::cfdOther);

double demImpulse[3];
dem->takeDragImpulse(demImpulse);

if (tracks)
{
    tracks->write(runTime.value(), dem->particles());
}
