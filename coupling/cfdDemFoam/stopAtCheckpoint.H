// Stopped by a signal before the end time: the last step was written as a
// checkpoint. The DEM's closing commands are for a finished run only.
if (checkpoint.stoppedEarly())
{
    Info<< "Stopped at t = " << runTime.timeName() << " s (end time "
        << runTime.endTime().value() << " s not reached) after writing a"
        << " checkpoint; ./Allrun resumes from it." << nl << endl;
    // the DEM's output files keep their .part names (fix collision/events)
    dem->command("variable runIncomplete equal 1");
    dem.reset(nullptr);
    demCheckpoint::exitStopped();
}
