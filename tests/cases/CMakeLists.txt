# Case-level tests: run the solver on small cases and check physical numbers.
if(NOT THERMALDEM_SOLVER)
    return()
endif()

# thermalDEM_add_case_test(name PROCS n COMMAND script args...)
function(thermalDEM_add_case_test name)
    cmake_parse_arguments(T "" "PROCS" "COMMAND" ${ARGN})
    if(NOT T_PROCS)
        set(T_PROCS 1)
    endif()
    add_test(NAME ${name} COMMAND ${T_COMMAND})
    set_tests_properties(${name} PROPERTIES PROCESSORS ${T_PROCS} TIMEOUT 1200
        ENVIRONMENT "THERMALDEM_BUILD=${PROJECT_BINARY_DIR}")
endfunction()

set(cases ${CMAKE_CURRENT_SOURCE_DIR})
set(work ${CMAKE_CURRENT_BINARY_DIR})
thermalDEM_add_case_test(pimpleEquivalence.serial
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/cavity/pimpleEquivalence serial ${work}/pimpleEquivalence.serial)
thermalDEM_add_case_test(pimpleEquivalence.kEpsilon
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/cavity/pimpleEquivalence kEpsilon ${work}/pimpleEquivalence.kEpsilon)
thermalDEM_add_case_test(pimpleEquivalence.parallel PROCS 2
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/cavity/pimpleEquivalence parallel ${work}/pimpleEquivalence.parallel)

# runCase.sh copies tests/cases/<case>, meshes it, runs thermalDEMFoam and the case's check.py
foreach(case settlingParticle twoKinds ergunBed heatingBed fillAndSettle)
    thermalDEM_add_case_test(${case} COMMAND ${cases}/runCase.sh ${case} ${work}/${case})
endforeach()

# fluid-wall heat transfer boundary condition (runs its variants itself)
thermalDEM_add_case_test(wallHeatTransfer
    COMMAND ${cases}/wallHeatTransfer/run.sh ${work}/wallHeatTransfer)

# particles carried out through an open outlet (escapePatches): count, mass, energy balance
thermalDEM_add_case_test(escapingBed
    COMMAND ${cases}/escapingBed/run.sh ${work}/escapingBed serial)
thermalDEM_add_case_test(escapingBed.parallel PROCS 2
    COMMAND ${cases}/escapingBed/run.sh ${work}/escapingBed.parallel parallel)
thermalDEM_add_case_test(escapingBed.restart
    COMMAND ${cases}/escapingBed/run.sh ${work}/escapingBed.restart restart)
thermalDEM_add_case_test(escapingBed.refused
    COMMAND ${cases}/escapingBed/run.sh ${work}/escapingBed.refused refused)

# particles that enter during the run (injection {}): count in minus out, what they bring
# in, the energy balance; the same particles on 1 and 2 ranks; restart bit for bit
thermalDEM_add_case_test(injectingBed
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed serial)
thermalDEM_add_case_test(injectingBed.parallel PROCS 2
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed.parallel parallel)
thermalDEM_add_case_test(injectingBed.restart
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed.restart restart)
thermalDEM_add_case_test(injectingBed.restartEmptyAuto
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed.restartEmptyAuto restartEmptyAuto)
thermalDEM_add_case_test(injectingBed.restartAutoParallel PROCS 2
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed.restartAutoParallel restartAutoParallel)
thermalDEM_add_case_test(injectingBed.restartParallel PROCS 2
    COMMAND ${cases}/injectingBed/run.sh ${work}/injectingBed.restartParallel restartParallel)

# the bed statistics as a function object: writeControl, timeStart, none, -postProcess
thermalDEM_add_case_test(bedFunctionObject
    COMMAND ${cases}/bedFunctionObject/run.sh ${work}/bedFunctionObject)

# OpenFOAM's cloudInfo and vtkCloud function objects on the cloud, serial and on 2 ranks
thermalDEM_add_case_test(cloudFunctionObjects
    COMMAND ${cases}/cloudFunctionObjects/run.sh ${work}/cloudFunctionObjects)
thermalDEM_add_case_test(cloudFunctionObjects.parallel PROCS 2
    COMMAND ${cases}/cloudFunctionObjects/run.sh ${work}/cloudFunctionObjects.parallel parallel)

# bad input: each variant must stop with a message naming what is wrong (badInput.sh)
foreach(variant misspeltKeyword unknownDragModel unknownDragCoefficient unusedModelCoeffs
        unknownParticleVoidFraction badRestitution demStepAboveLimit cfdStepNotMultiple
        bothDEMStepKeywords subStepsAboveLimit couplingStepAboveLimit
        particleOutsideMesh missingWallEntry porosityBelowFloor
        # values the set-up divides by or the laws refuse
        particleDiameterZero materialDensityZero materialCpZero dragChiNegative revRadiusZero
        fluidCpZero fluidNuNegative fluidRhoNegative fluidKappaZero fluidKappaNegative
        # strict dictionaries: an unknown keyword names the nearest valid one
        misspeltOptionalKeyword misspeltConduction misspeltAlphaMin misspeltMaterialKeyword
        misspeltParticlesKeyword misspeltFillKeyword misspeltWallKeyword
        # once silently accepted
        emptyProperties headerlessProperties wallEntryNoPatch fillNumberNegative emptyPositions
        particleTemperatureZero wallTemperatureNegative inletTemperatureNegative alphaAtStart
        initialOverlap fillTooDense diameterInMillimetres
        # an error of the library during the run: the state is written
        libraryErrorInRun
        # plausibility before the first step: a particle inside a triangle wall, absurd
        # temperatures; a Courant number above maxCo is warned about
        particleInsideTriangleWall particleTemperatureAbsurd inletTemperatureAbsurd
        wallTemperatureAbsurd courantAboveMaxCo
        # restarts: every list as long as the positions, nothing re-created from constant/
        restartTEmpty restartTShort restartIdShort restartOmegaShort restartQShort
        restartWithoutCloud restartWithoutCloudOrMarker restartWithoutExactPositions restartOtherKinds
        restartWithoutContactHistory restartUnfinishedWrite restartAlphaOutOfRange
        restartWithoutPositions
        # injection {}: every bad entry stops before the first step
        injectionUnknownKind injectionUnknownPatch injectionWallPatch injectionRateZero
        injectionEndBeforeStart injectionMissingRate injectionUnknownType
        injectionMisspeltKeyword injectionTimeBeforeStart injectionPointOutsideMesh
        kindWithoutPositions injectionIntoFrozenBed
        # kinds: a name given twice, a kind with two sources, the coefficients of a law not
        # chosen, a kind added at a restart with a fill of its own
        duplicateMaterial fillAndPositionsFile tableWithNormalCoeffs restartAddedKindWithFill
        # warned only, the run goes on: a temperature below 200 K, Celsius meant; an
        # injection that starts after endTime
        particleTemperatureCelsius injectionAfterEnd)
    thermalDEM_add_case_test(badInput.${variant}
        COMMAND ${cases}/badInput.sh ${variant} ${work}/badInput.${variant})
endforeach()
# a full disk while writing (a small tmpfs; skipped where mount is not permitted)
thermalDEM_add_case_test(badInput.diskFull
    COMMAND ${cases}/badInput.sh diskFull ${work}/badInput.diskFull)
set_tests_properties(badInput.diskFull PROPERTIES SKIP_RETURN_CODE 77)
# ... on 2 ranks: one processor's cloud missing stops every rank (no hang); a particle
# outside the mesh named by its id; a restart field missing on one rank; a sub-dictionary's
# error naming the file
foreach(variant restartOneRankCloudMissing particleOutsideMeshParallel
        restartOneRankAlphaMissing subDictionaryErrorParallel libraryErrorInRunParallel
        duplicateMaterialParallel)
    thermalDEM_add_case_test(badInput.${variant} PROCS 2
        COMMAND ${cases}/badInput.sh ${variant} ${work}/badInput.${variant})
endforeach()

# steps chosen for the user (demDeltaT auto, demSubSteps, adjustTimeStep): the chosen steps
# and the limits that bound them, and bit for bit the run with those steps given by hand
foreach(variant auto subSteps adjust adjustSubSteps courant)
    thermalDEM_add_case_test(demSteps.${variant}
        COMMAND ${cases}/demSteps.sh ${variant} ${work}/demSteps.${variant})
endforeach()
thermalDEM_add_case_test(demSteps.autoParallel PROCS 2
    COMMAND ${cases}/demSteps.sh autoParallel ${work}/demSteps.autoParallel)

# restart (startFrom latestTime) equals the uninterrupted run bit for bit
thermalDEM_add_case_test(restart COMMAND ${cases}/restart.sh ${work}/restart)
# ... with two kinds of particle, their sizes drawn from two laws, falling (so that the
# fluid fraction changes in the first step after the restart), serial and on 2 ranks
thermalDEM_add_case_test(restart.kinds
    COMMAND ${cases}/restart.sh ${work}/restart.kinds serial binaryFill)
thermalDEM_add_case_test(restart.kinds.parallel PROCS 2
    COMMAND ${cases}/restart.sh ${work}/restart.kinds.parallel parallel binaryFill)
# the fill of those two kinds as placed: counts, no overlap, the sizes' laws
thermalDEM_add_case_test(binaryFill COMMAND ${cases}/binaryFill/run.sh ${work}/binaryFill)
thermalDEM_add_case_test(binaryFill.parallel PROCS 2
    COMMAND ${cases}/binaryFill/run.sh ${work}/binaryFill.parallel parallel)
# ... and decomposed on 2 ranks, restarted from the processor directories
thermalDEM_add_case_test(restart.parallel PROCS 2
    COMMAND ${cases}/restart.sh ${work}/restart.parallel parallel)
# ... and with one rank holding no particle (no positions file of its own)
thermalDEM_add_case_test(restart.emptyRank PROCS 2
    COMMAND ${cases}/restartEmptyRank.sh ${work}/restart.emptyRank)

# SIGTERM and SIGINT write the state reached and stop; the run continues from it
foreach(sig TERM INT)
    thermalDEM_add_case_test(stopSignal.${sig} COMMAND ${cases}/stopSignal.sh ${sig} ${work}/stopSignal.${sig})
endforeach()

# verification tutorials, run in a scratch copy
foreach(tutorial singleParticleHeating packedBedSchumann contactConduction)
    thermalDEM_add_case_test(tutorial.${tutorial}
        COMMAND ${PROJECT_SOURCE_DIR}/tutorials/${tutorial}/Allrun ${work}/tutorial.${tutorial})
endforeach()

# a tutorial copied out of the project and written in binary: its Allrun, Allclean and
# check.py there; foamio's binary reader against foamFormatConvert's ascii
thermalDEM_add_case_test(tutorial.contactConduction.copiedBinary
    COMMAND ${cases}/copiedBinaryCase.sh ${work}/tutorial.contactConduction.copiedBinary)

# particles decomposed with the mesh: serial == 2 ranks (x) == 4 ranks (2 x 2,
# oversubscribed) on a DEM-dominated bed after 1000 DEM steps; heatingBed 1 vs 2 ranks
thermalDEM_add_case_test(parallelBed.dem2 PROCS 2
    COMMAND ${cases}/parallelBed.sh dem 2 ${work}/parallelBed.dem2)
thermalDEM_add_case_test(parallelBed.dem4 PROCS 2
    COMMAND ${cases}/parallelBed.sh dem 4 ${work}/parallelBed.dem4)
thermalDEM_add_case_test(parallelBed.heating PROCS 2
    COMMAND ${cases}/parallelBed.sh heating ${work}/parallelBed.heating)
thermalDEM_add_case_test(parallelBed.fill PROCS 2
    COMMAND ${cases}/parallelBed.sh fill ${work}/parallelBed.fill)

# the binary bed's first 0.2 s: energy and particle-count balances of two kinds
thermalDEM_add_case_test(tutorial.binaryBedHeating.short
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/binaryBedHeating/Allrun.short ${work}/tutorial.binaryBedHeating.short)

# the flagship's short variant (1.5 s of heating, in the tutorial's own run.short folder)
thermalDEM_add_case_test(tutorial.liquidFluidizedBedHeating.short
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/liquidFluidizedBedHeating/Allrun.short)
# ... and on 2 ranks against it: check.py on the decomposed run, compare.py's curves
thermalDEM_add_case_test(tutorial.liquidFluidizedBedHeating.parallel PROCS 2
    COMMAND ${PROJECT_SOURCE_DIR}/tutorials/liquidFluidizedBedHeating/Allrun.parallel)
set_tests_properties(tutorial.liquidFluidizedBedHeating.short PROPERTIES FIXTURES_SETUP lfbShort)
set_tests_properties(tutorial.liquidFluidizedBedHeating.parallel PROPERTIES
    FIXTURES_REQUIRED lfbShort)
