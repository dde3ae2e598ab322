// A stop request (SIGTERM, SIGUSR1) makes this step the last one; a resumed
// run's first coupling interval follows the Courant number of the step before
// its checkpoint.
if (runTime.timeIndex() == runTime.startTimeIndex())
{
    CoNum = checkpoint.courantNumber(CoNum);
}
checkpoint.beginStep();
