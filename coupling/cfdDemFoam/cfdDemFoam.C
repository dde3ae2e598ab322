/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Application
    cfdDemFoam

Description
    Unresolved CFD-DEM solver: transient incompressible air (PIMPLE,
    volume-averaged equations of "model A" / set II of Zhou et al. 2010,
    k-epsilon or any turbulence model of OpenFOAM's library) and the
    project's LIGGGHTS for the particles, in one MPI job, exchanging drag and
    void fraction in memory once per CFD step (see cfdDemCoupling.H).

    Each CFD step: exchange at the old time (particles and air), advance
    LIGGGHTS by the whole number of DEM steps in the CFD step, then solve the
    air with the new void fraction and the linearised drag source. The
    coupling mode (constant/couplingProperties) may make the air ignore the
    particles (oneWay) or freeze it (frozenAir: U, p read, never solved).

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "liggghtsEngine.H"
#include "cfdDemCoupling.H"
#include "couplingLog.H"
#include "couplingProfile.H"
#include "Tuple2.H"
#include "particleTracks.H"
#include "demCheckpoint.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Coupled CFD-DEM solver (OpenFOAM air + in-process LIGGGHTS particles)"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "createDEM.H"
    #include "createCoupling.H"
    #include "createCheckpoint.H"

    Info<< "\nStarting time loop\n" << endl;

    scalar CoNum = 0;
    point CoLocation = Zero;
    if (solveAir)
    {
        #include "couplingCourantNo.H"
    }

    // The function objects of a step run in runTime.run() at the top of the
    // next one: their time and the write are charged to the next step.
    while (runTime.run())
    {
        profile.enter(couplingProfile::part::cfdOther);
        #include "beginCheckpointStep.H"

        #include "setCouplingDeltaT.H"

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "couplingStep.H"

        if (solveAir)
        {
            #include "couplingCourantNo.H"
            #include "checkCourant.H"

            while (pimple.loop())
            {
                profile.enter(couplingProfile::part::UEqn);
                #include "UEqn.H"

                profile.enter(couplingProfile::part::pEqn);
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }

                if (pimple.turbCorr())
                {
                    profile.enter(couplingProfile::part::turbulence);
                    laminarTransport.correct();
                    turbulence->correct();
                }
            }
            profile.enter(couplingProfile::part::cfdOther);
            profile.addMeshIterations(mesh);
        }

        #include "checkState.H"

        profile.enter(couplingProfile::part::write);
        runTime.write();
        checkpoint.write(CoNum, nDemSteps);
        runTime.printExecutionTime(Info);
    }
    profile.endStep();

    log.writeSummary(coupling, profile, dem->nGlobal());
    #include "stopAtCheckpoint.H"

    // The DEM input's closing commands (e.g. renaming its .part outputs),
    // only after a clean end of the run.
    if (couplingProperties.found("demFinalInput"))
    {
        dem->file(couplingProperties.get<fileName>("demFinalInput").expand());
    }

    // LIGGGHTS must go before argList finalises MPI.
    dem.reset(nullptr);

    Info<< "End\n" << endl;
    return 0;
}


// ************************************************************************* //
